// `linea sweep`: inserts a rib, groove, bump or cavity into a mesh file and writes the result.
#include <cmath>
#include <linea/linea.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.h"
#include "json_file.h"
#include "model_files.h"
#include "option_checks.h"
#include "stopwatch.h"
#include "surface_handle.h"
#include "surface_queries.h"
#include "sweep_insertion.h"
#include "sweep_names.h"
#include "sweep_spec.h"
#include "sweep_text.h"

namespace linea_cli {

namespace {

// A feature the library refused: its diagnostics are on stderr; exit status 1 like
// any runtime failure (usage errors are 2).
constexpr int exit_invalid = 1;

struct SweepOptions {
  std::string input;
  std::string output;
  std::string report;
  std::string model_out;
  std::string feature_class = "rib";
  std::string directrix;
  std::string directrix_curve;
  double snap_tolerance = 0.0;  // 0: a twentieth of the curve's length
  bool directrix_closed = false;
  std::string section;
  std::string section_kind = "polyline";
  bool section_closed = false;
  std::string behaviour;  // empty: inferred from the factors given (see resolve_behaviour)
  double k = 1.0;
  double k0 = 1.0;
  double k1 = 1.0;
  std::vector<std::string> portions;
  double alpha = 1.0;
  bool no_width_scaling = false;
  bool no_height_scaling = false;
  int32_t level = -1;
  int32_t refine = 0;
  double crease = 0.0;
};

// The options whose presence matters, not only their value.
struct GivenOptions {
  CLI::Option* directrix = nullptr;
  CLI::Option* directrix_curve = nullptr;
  CLI::Option* k = nullptr;
  CLI::Option* k0 = nullptr;
  CLI::Option* k1 = nullptr;
  CLI::Option* portion = nullptr;
};

// Picks the behaviour when --behaviour is absent (--portion: mixed, --k0/--k1:
// monotone, else constant), and refuses factors the behaviour would ignore, so
// that no option is silently dropped. Runs while parsing: its errors are usage errors.
void resolve_behaviour(SweepOptions& o, const GivenOptions& given) {
  if (given.directrix->count() == 0 && given.directrix_curve->count() == 0)
    throw CLI::RequiredError("--directrix");
  const bool k = given.k->count() > 0;
  const bool k01 = given.k0->count() > 0 || given.k1->count() > 0;
  const bool portions = given.portion->count() > 0;
  if (o.behaviour.empty()) {
    if (portions && k01)
      throw CLI::ValidationError("--portion",
                                 "give either --portion (mixed) or --k0/--k1 (monotone), not both");
    o.behaviour = portions ? "mixed" : k01 ? "monotone" : "constant";
  }
  const char* const k01_name = given.k0->count() > 0 ? "--k0" : "--k1";
  if (o.behaviour == "constant") {
    if (k01)
      throw CLI::ValidationError(k01_name,
                                 "needs --behaviour monotone (the scale is constant: use --k)");
    if (portions)
      throw CLI::ValidationError("--portion",
                                 "needs --behaviour mixed (the scale is constant: use --k)");
  } else if (o.behaviour == "monotone") {
    if (k) throw CLI::ValidationError("--k", "a monotone scale takes --k0 and --k1, not --k");
    if (portions) throw CLI::ValidationError("--portion", "needs --behaviour mixed, not monotone");
  } else {  // mixed
    if (k)
      throw CLI::ValidationError("--k", "a mixed scale takes its factors from --portion, not --k");
    if (k01) throw CLI::ValidationError(k01_name, "a mixed scale takes its factors from --portion");
  }
}

// The parsers cannot fail here: the validators ran them on the same text.
SweepSpec make_spec(const SweepOptions& o) {
  SweepSpec spec;
  linea_sweep_params& p = spec.scalars;
  p.feature_class = feature_class_names().at(o.feature_class);
  spec.section_points = parse_points(o.section, 2);
  p.section_kind = section_kind_names().at(o.section_kind);
  p.section_closed = o.section_closed ? 1 : 0;
  if (!o.directrix.empty()) spec.directrix = parse_indices(o.directrix);
  if (!o.directrix_curve.empty()) {
    spec.directrix_curve = parse_points(o.directrix_curve, 2);
    double length = 0.0;
    for (std::size_t i = 3; i < spec.directrix_curve.size(); i += 3)
      length += std::hypot(spec.directrix_curve[i] - spec.directrix_curve[i - 3],
                           spec.directrix_curve[i + 1] - spec.directrix_curve[i - 2],
                           spec.directrix_curve[i + 2] - spec.directrix_curve[i - 1]);
    p.snap_tolerance = o.snap_tolerance > 0.0 ? o.snap_tolerance : length / 20.0;
  }
  p.directrix_closed = o.directrix_closed ? 1 : 0;
  p.behaviour = behaviour_names().at(o.behaviour);
  p.k = o.k;
  p.k0 = o.k0;
  p.k1 = o.k1;
  for (const std::string& text : o.portions) spec.portions.push_back(parse_portion(text));
  p.alpha = o.alpha;
  p.scale_width = o.no_width_scaling ? 0 : 1;
  p.scale_height = o.no_height_scaling ? 0 : 1;
  p.insertion_level = o.level;
  p.crease_sharpness = o.crease;
  return spec;
}

// The report's fields in a fixed order; unknown values stay null (e.g. the input
// did not load) so that readers always find every key.
nlohmann::ordered_json initial_report(const SweepOptions& o) {
  return {{"status", "error"},
          {"input", o.input},
          {"output", o.output},
          {"class", o.feature_class},
          {"behaviour", o.behaviour},
          {"diagnostics", nlohmann::ordered_json::array()},
          {"vertices_before", nullptr},
          {"vertices_after", nullptr},
          {"faces_before", nullptr},
          {"faces_after", nullptr},
          {"removed_vertices", nlohmann::ordered_json::array()},
          {"added_vertices", nlohmann::ordered_json::array()},
          {"removed_faces", nlohmann::ordered_json::array()},
          {"added_faces", nlohmann::ordered_json::array()},
          {"moved_vertices", 0},
          {"influence_faces", 0},
          {"insert_ms", nullptr},
          {"insertion_level", nullptr},
          {"directrix_embedding", nullptr},
          {"refine_level", o.refine},
          {"output_vertices", nullptr},
          {"output_faces", nullptr}};
}

// The report's word for linea_edit_summary::directrix_embedding.
const char* embedding_name(int32_t embedding) {
  switch (embedding) {
    case LINEA_DIRECTRIX_SNAPPED: return "snapped";
    case LINEA_DIRECTRIX_CUT: return "cut";
    case LINEA_DIRECTRIX_REFINED: return "refined";
    default: return "vertex_path";
  }
}

// How the stylist's directrix was laid onto edges of the insertion level, for the summary.
std::string embedding_sentence(const linea_edit_summary& s) {
  const std::string level = std::to_string(s.insertion_level);
  switch (s.directrix_embedding) {
    case LINEA_DIRECTRIX_SNAPPED: return "directrix: the curve snapped onto edges of level " + level;
    case LINEA_DIRECTRIX_CUT: return "directrix: level " + level + " cut along the curve";
    case LINEA_DIRECTRIX_REFINED: return "directrix: the curve snapped onto edges of level " + level + " (the surface refined to it)";
    default: return "directrix: the vertex path given";
  }
}

void record_edit(nlohmann::ordered_json& report, const SweepOutcome& outcome) {
  const linea_edit_summary& s = outcome.summary;
  report["vertices_before"] = s.vertices_before;
  report["vertices_after"] = s.vertices_after;
  report["faces_before"] = s.faces_before;
  report["faces_after"] = s.faces_after;
  report["removed_vertices"] = outcome.removed_vertices;
  report["added_vertices"] = outcome.added_vertices;
  report["removed_faces"] = outcome.removed_faces;
  report["added_faces"] = outcome.added_faces;
  report["moved_vertices"] = s.moved_vertex_count;
  report["influence_faces"] = s.influence_face_count;
  report["insert_ms"] = s.insert_ms;
  report["insertion_level"] = s.insertion_level;
  report["directrix_embedding"] = embedding_name(s.directrix_embedding);
}

// Everything but the report file; returns the exit status, throws on runtime failures.
int insert_and_write(const SweepOptions& o, nlohmann::ordered_json& report) {
  const SweepSpec spec = make_spec(o);
  const SurfaceHandle surface = open_surface(o.input);  // a mesh, or a model to extend
  const LevelCounts before = level_counts(surface.get(), 0);
  report["vertices_before"] = report["vertices_after"] = before.vertices;
  report["faces_before"] = report["faces_after"] = before.faces;
  std::cout << o.input << ": " << before.vertices << " vertices, " << before.faces << " faces\n";

  const SweepOutcome outcome = insert_sweep(surface.get(), spec);
  report["diagnostics"] = diagnostics_to_json(outcome.diagnostics);
  if (!outcome.inserted) {
    report["status"] = "invalid";
    print_diagnostics(std::cerr, outcome.diagnostics);
    const std::size_t n = outcome.diagnostics.size();
    std::cerr << "linea: error: the " << o.feature_class << " was not inserted (" << n
              << (n == 1 ? " check" : " checks") << " failed); " << o.output << " was not written"
              << std::endl;
    return exit_invalid;
  }
  record_edit(report, outcome);
  const linea_edit_summary& s = outcome.summary;
  // Removed vertices are the directrix's when the feature goes into the
  // control mesh; at another level the level's whole mesh replaces it.
  std::cout << o.feature_class << ": " << s.removed_vertex_count << " vertices removed, "
            << s.added_vertex_count << " added, " << s.influence_face_count
            << " influence faces replaced at level " << s.insertion_level << " (" << s.insert_ms << " ms)\n"
            << embedding_sentence(s) << "\n"
            << "control mesh: " << s.vertices_after << " vertices, " << s.faces_after << " faces\n";

  const Stopwatch watch;
  check(linea_surface_refine(surface.get(), o.refine), "--refine");
  const LevelCounts written = level_counts(surface.get(), o.refine);
  report["output_vertices"] = written.vertices;
  report["output_faces"] = written.faces;
  if (o.refine > 0)
    std::cout << "level " << o.refine << ": " << written.vertices << " vertices, " << written.faces
              << " faces (" << watch.elapsed_ms() << " ms)\n";
  check(linea_surface_write_file(surface.get(), o.output.c_str(), o.refine), o.output);
  std::cout << "wrote " << o.output << '\n';
  if (!o.model_out.empty()) {
    save_model(surface.get(), o.model_out);
    std::cout << "wrote " << o.model_out << '\n';
  }
  report["status"] = "ok";
  return 0;
}

void write_report_if_asked(const SweepOptions& o, const nlohmann::ordered_json& report) {
  if (o.report.empty()) return;
  write_json_file(o.report, report);
  std::cout << "wrote " << o.report << '\n';
}

int run_sweep(const SweepOptions& o) {
  nlohmann::ordered_json report = initial_report(o);
  try {
    const int status = insert_and_write(o, report);
    write_report_if_asked(o, report);
    return status;
  } catch (const std::exception& e) {
    report["status"] = "error";
    report["error"] = e.what();
    write_report_if_asked(o, report);
    throw;
  }
}

}  // namespace

Command register_sweep_command(CLI::App& parent) {
  auto o = std::make_shared<SweepOptions>();
  auto given = std::make_shared<GivenOptions>();
  CLI::App* app = parent.add_subcommand(
      "sweep",
      "Insert a rib, groove, bump or cavity along a path of control-mesh vertices, or a boss or "
      "pocket inside a closed outline on the surface");
  app->add_option("-i,--input", o->input, "Input mesh (.obj .ply .off), or a model file (.json) to extend")
      ->required();
  app->add_option("-o,--output", o->output, "Output mesh: .obj .ply .off or .stl")->required();
  app->add_option("--class", o->feature_class, "Feature class")
      ->required()
      ->transform(one_of(feature_class_choices()));
  given->directrix =
      app->add_option("--directrix", o->directrix,
                      "Directrix: control-mesh vertex indices (0-based), consecutive ones "
                      "sharing an edge")
          ->check(indices_text());
  given->directrix_curve =
      app->add_option("--directrix-curve", o->directrix_curve,
                      "Directrix as a curve 'x,y,z;...' near the surface, snapped onto the "
                      "edge path that stays within --snap-tolerance of it")
          ->check(points_text(2));
  app->add_option("--snap-tolerance", o->snap_tolerance,
                  "Largest distance of the snapped path from --directrix-curve "
                  "(default: a twentieth of the curve's length)");
  given->directrix->excludes(given->directrix_curve);
  app->add_flag("--closed", o->directrix_closed,
                "The directrix is closed: its last vertex joins the first");
  app->add_option("--section", o->section,
                  "Section: at least 2 points 'x,y,z;x,y,z;...', placed anywhere in space")
      ->required()
      ->check(points_text(2));
  app->add_option("--section-kind", o->section_kind,
                  "The section's points are a polyline or a cubic B-spline's control polygon")
      ->transform(one_of(section_kind_choices()))
      ->capture_default_str();
  app->add_flag("--closed-section", o->section_closed,
                "The section is a closed loop (boss, pocket)");
  app->add_option("--behaviour", o->behaviour,
                  "How the scale varies along the directrix (default: mixed with --portion, "
                  "monotone with --k0/--k1, else constant)")
      ->transform(one_of(behaviour_choices()));
  given->k = app->add_option("--k", o->k, "Constant scale factor")->capture_default_str();
  given->k0 = app->add_option("--k0", o->k0, "Monotone scale at the directrix's first vertex");
  given->k1 = app->add_option("--k1", o->k1, "Monotone scale at its last vertex");
  given->k->excludes(given->k0)->excludes(given->k1);
  given->portion =
      app->add_option("--portion", o->portions,
                      "Mixed portion START:constant:K or START:monotone:K0:K1 (START a position "
                      "on the directrix, 0-based); repeat in order along the directrix")
          ->check(portion_text());
  app->add_option("--alpha", o->alpha, "Pre-scale of the section")->capture_default_str();
  app->add_flag("--no-width-scaling", o->no_width_scaling, "The scale leaves the width alone");
  app->add_flag("--no-height-scaling", o->no_height_scaling, "The scale leaves the height alone");
  app->add_option("--level", o->level, "Insertion level (0 = the control mesh; -1 = default)")
      ->capture_default_str();
  app->add_option("--refine", o->refine,
                  "Refinement level of the output (0 = the edited control mesh)")
      ->check(non_negative_integer())
      ->capture_default_str();
  app->add_option("--crease", o->crease,
                  "Crease sharpness of the feature's boundary edges (0 = smooth)")
      ->capture_default_str();
  app->add_option("--report", o->report, "Write a JSON report (also when the feature is refused)");
  app->add_option("--model-out", o->model_out,
                  "Also write the model file (.json): the input's base mesh and history with this feature")
      ->check([](const std::string& path) -> std::string {
        return is_model_path(path) ? std::string() : "a model file ends in .json";
      });
  app->callback([o, given] { resolve_behaviour(*o, *given); });
  return Command{app, [o] { return run_sweep(*o); }};
}

}  // namespace linea_cli
