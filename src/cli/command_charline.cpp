// `linea bspline make` (a flat or bent clamped uniform B-spline patch) and `linea charline` (a
// character line on a B-spline surface file, with an optional JSON report).
#include <linea/linea.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.h"
#include "json_file.h"
#include "bspline_handle.h"
#include "charline_report.h"
#include "charline_subdiv.h"
#include "model_files.h"
#include "model_kind.h"
#include "option_checks.h"
#include "surface_handle.h"

namespace linea_cli {

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

CLI::Validator extension_in(const std::vector<std::string>& extensions, const std::string& name) {
  return CLI::Validator(
      [extensions](std::string& value) -> std::string {
        const std::string ext = lower_extension(value);
        for (const std::string& e : extensions)
          if (ext == e) return {};
        std::string list;
        for (const std::string& e : extensions) list += (list.empty() ? "" : " ") + e;
        return "'" + value + "' does not end in one of: " + list;
      },
      name);
}

// "a,b" into two finite numbers.
bool parse_pair(const std::string& text, double& a, double& b) {
  std::istringstream in(text);
  char comma = 0;
  if (!(in >> a) || !(in >> comma) || comma != ',' || !(in >> b)) return false;
  in >> std::ws;
  return in.eof() && std::isfinite(a) && std::isfinite(b);
}

// "x,y,z;x,y,z;..." into 3 doubles per point; false on anything else.
bool parse_points(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    std::istringstream in(item);
    for (int i = 0; i < 3; ++i) {
      double x = 0.0;
      if (!(in >> x) || !std::isfinite(x)) return false;
      out.push_back(x);
      if (i < 2) {
        char comma = 0;
        if (!(in >> comma) || comma != ',') return false;
      }
    }
    in >> std::ws;
    if (!in.eof()) return false;
  }
  return !out.empty();
}

CLI::Validator points_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::vector<double> p;
        return parse_points(value, p) ? std::string()
                                      : "'" + value + "' is not \"x,y,z;x,y,z;...\" (finite numbers)";
      },
      "\"x,y,z;...\"");
}

// ---------------------------------------------------------------- bspline make

struct MakeOptions {
  int32_t degree = 3;
  std::string controls = "8,8";
  std::string extent = "1,1";
  double bend = 0.0;
  std::string output;
};

int run_make(const MakeOptions& o) {
  double nu_d = 0, nv_d = 0, width = 0, height = 0;
  parse_pair(o.controls, nu_d, nv_d);
  parse_pair(o.extent, width, height);
  const int32_t nu = static_cast<int32_t>(nu_d), nv = static_cast<int32_t>(nv_d);
  if (!(o.bend == 0.0 || (std::isfinite(o.bend) && o.bend > 0.0)))
    throw std::runtime_error("--bend: must be a radius > 0 (or 0 for a flat patch)");
  // Control point (i, j) at the Greville abscissae of the clamped uniform knots: the patch is
  // exactly [0, W] x [0, H] (linear precision).
  auto greville = [&](int32_t k, int32_t count) {
    const int32_t spans = count - o.degree;
    double sum = 0.0;
    for (int32_t a = 1; a <= o.degree; ++a) {
      const int32_t i = k + a - o.degree;
      sum += i <= 0 ? 0.0 : i >= spans ? 1.0 : static_cast<double>(i) / spans;
    }
    return sum / o.degree;
  };
  std::vector<double> points;
  points.reserve(static_cast<std::size_t>(std::max(nu, 0)) * static_cast<std::size_t>(std::max(nv, 0)) * 3);
  for (int32_t i = 0; i < nu; ++i) {
    for (int32_t j = 0; j < nv; ++j) {
      const double x = width * greville(i, nu);
      const double v = height * greville(j, nv);
      if (o.bend > 0.0)
        points.insert(points.end(), {x, o.bend * std::sin(v / o.bend), o.bend * std::cos(v / o.bend)});
      else
        points.insert(points.end(), {x, v, 0.0});
    }
  }
  BSplineHandle s;
  check(linea_bspline_create(o.degree, o.degree, nu, nv, nullptr, 0, nullptr, 0, points.data(),
                             nullptr, s.out()),
        "--controls");
  check(linea_bspline_write_file(s.get(), o.output.c_str(), 2), o.output);
  std::cout << "wrote " << o.output << '\n';
  return 0;
}

// ---------------------------------------------------------------- charline

struct CharlineOptions {
  std::string input;
  std::vector<std::string> targets;   // repeatable: several lines at once
  std::vector<std::string> initials;  // paired with the targets in order
  std::vector<std::string> limitings;  // repeatable: the area is inside an odd number of them
  std::string law = "arclength";
  int32_t points = 8;
  double accuracy = 0.0;  // > 0: the count follows from it (instead of --points)
  bool sliding = false;
  std::string twist;      // "A0,A1" in degrees; empty: no evolution law
  int32_t limiting_points = 30;
  std::string tangency = "none";
  double relax = 0.0;
  double adaptive = 1e-4;
  int32_t max_steps = 20;
  std::string knots = "auto";
  std::string output;
  std::string obj;
  int32_t tessellate = 32;
  std::string iges;
  std::string report;
  std::string model_out;  // the model file of the result (.json)
};

const std::map<std::string, linea_charline_law>& law_names() {
  static const std::map<std::string, linea_charline_law> names{
      {"uniform", LINEA_CHARLINE_LAW_UNIFORM},
      {"arclength", LINEA_CHARLINE_LAW_ARC_LENGTH},
      {"curvature", LINEA_CHARLINE_LAW_CURVATURE}};
  return names;
}

const std::map<std::string, linea_charline_tangency>& tangency_names() {
  static const std::map<std::string, linea_charline_tangency> names{
      {"none", LINEA_CHARLINE_TANGENCY_NONE},
      {"target", LINEA_CHARLINE_TANGENCY_TARGET},
      {"limiting", LINEA_CHARLINE_TANGENCY_LIMITING},
      {"both", LINEA_CHARLINE_TANGENCY_BOTH}};
  return names;
}

template <typename Map>
std::vector<std::string> keys(const Map& map) {
  std::vector<std::string> k;
  for (const auto& entry : map) k.push_back(entry.first);
  return k;
}

nlohmann::ordered_json initial_report() {
  return {{"status", "error"},
          {"diagnostics", nlohmann::ordered_json::array()},
          {"lines", nlohmann::ordered_json::array()},
          {"iterations", 0},
          {"knots_added", 0},
          {"free_nodes", 0},
          {"gaussian_curvature_range", nullptr},
          {"solve_ms", 0.0}};
}

// The library's message as one diagnostic: the parameter is what precedes the first ": ".
nlohmann::ordered_json failure_diagnostic(const LineaError& e) {
  const std::string message = e.what();
  const std::size_t colon = message.find(": ");
  const std::string parameter = colon == std::string::npos ? "" : message.substr(0, colon);
  return {{"code", linea_status_name(e.status())}, {"parameter", parameter}, {"message", message}};
}

void apply_and_write(const CharlineOptions& o, nlohmann::ordered_json& report) {
  // Target k, and its initial line when the k-th --initial was given.
  std::vector<std::vector<double>> targets(o.targets.size()), initials(o.initials.size());
  for (std::size_t k = 0; k < o.targets.size(); ++k) parse_points(o.targets[k], targets[k]);
  for (std::size_t k = 0; k < o.initials.size(); ++k) parse_points(o.initials[k], initials[k]);
  std::vector<std::vector<double>> limitings(o.limitings.size());
  for (std::size_t k = 0; k < o.limitings.size(); ++k) parse_points(o.limitings[k], limitings[k]);
  std::vector<linea_charline_limiting> extra_limiting;
  for (std::size_t k = 1; k < limitings.size(); ++k)
    extra_limiting.push_back({limitings[k].data(), limitings[k].size() / 3});
  std::vector<linea_charline_target> extra;
  for (std::size_t k = 1; k < targets.size(); ++k) {
    linea_charline_target t{};
    t.points = targets[k].data();
    t.count = targets[k].size() / 3;
    if (k < initials.size()) {
      t.initial = initials[k].data();
      t.initial_count = initials[k].size() / 3;
    }
    extra.push_back(t);
  }

  linea_charline_params params;
  check(linea_charline_params_init(&params));
  params.target = targets[0].data();
  params.target_count = targets[0].size() / 3;
  if (!initials.empty()) {
    params.initial = initials[0].data();
    params.initial_count = initials[0].size() / 3;
  }
  params.extra_targets = extra.empty() ? nullptr : extra.data();
  params.extra_target_count = extra.size();
  params.limiting = limitings[0].data();
  params.limiting_count = limitings[0].size() / 3;
  params.extra_limiting = extra_limiting.empty() ? nullptr : extra_limiting.data();
  params.extra_limiting_count = extra_limiting.size();
  params.law = law_names().at(o.law);
  params.target_points = o.points;
  params.target_accuracy = o.accuracy;
  params.sliding = o.sliding ? 1 : 0;
  if (!o.twist.empty()) parse_pair(o.twist, params.twist_start, params.twist_end);
  params.limiting_points = o.limiting_points;
  params.tangency = tangency_names().at(o.tangency);
  params.relaxation = o.relax;
  params.adaptive_epsilon = o.adaptive;
  params.max_steps = o.max_steps;
  params.knots_auto = o.knots == "auto" ? 1 : 0;
  const ModelKind kind = model_kind(o.input);
  if (is_control_mesh_file(o.input) || kind == ModelKind::surface)
    return apply_subdiv_charline(o.input, params, {o.output, o.obj, o.tessellate, o.iges, o.model_out}, report);
  if (is_control_mesh_file(o.output))
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT, "--output: a B-spline surface is written as .bspline");
  BSplineHandle s;
  // A B-spline model file is extended: its history gets the character line.
  if (kind == ModelKind::bspline)
    check(linea_bspline_create_from_model(o.input.c_str(), s.out()), o.input);
  else
    check(linea_bspline_create_from_file(o.input.c_str(), s.out()), o.input);
  CharlineReport r(params);
  check(linea_bspline_apply_character_line(s.get(), &params, r.get()));
  r.write_json(report);

  check(linea_bspline_write_file(s.get(), o.output.c_str(), 2), o.output);
  std::cout << "wrote " << o.output << '\n';
  if (!o.obj.empty()) {
    check(linea_bspline_write_file(s.get(), o.obj.c_str(), o.tessellate), o.obj);
    std::cout << "wrote " << o.obj << '\n';
  }
  if (!o.iges.empty()) {
    check(linea_bspline_write_file(s.get(), o.iges.c_str(), 2), o.iges);
    std::cout << "wrote " << o.iges << '\n';
  }
  if (!o.model_out.empty()) {
    check(linea_bspline_save_model(s.get(), o.model_out.c_str()), o.model_out);
    std::cout << "wrote " << o.model_out << '\n';
  }
  report["status"] = "ok";
  std::cout << "target deviation " << r->target_relative_deviation << " (relative), "
            << r->iterations << " iterations, " << r->knots_added << " knots added\n";
}

int run_charline(const CharlineOptions& o) {
  nlohmann::ordered_json report = initial_report();
  try {
    apply_and_write(o, report);
  } catch (const LineaError& e) {
    // The library refused the feature: the report (if asked) says why; no surface is written.
    report["status"] = "error";
    report["diagnostics"].push_back(failure_diagnostic(e));
    if (!o.report.empty()) write_json_file(o.report, report);
    throw;
  }
  if (!o.report.empty()) {
    write_json_file(o.report, report);
    std::cout << "wrote " << o.report << '\n';
  }
  return 0;
}

}  // namespace

Command register_bspline_command(CLI::App& parent) {
  auto options = std::make_shared<MakeOptions>();
  CLI::App* app = parent.add_subcommand("bspline", "Make B-spline surface files");
  app->require_subcommand(1);
  CLI::App* make = app->add_subcommand(
      "make", "Write a clamped uniform patch over [0,W]x[0,H], flat in z = 0 or bent");
  make->add_option("--degree", options->degree, "Degree in u and v, 1..9")
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  make->add_option("--controls", options->controls, "Control points NU,NV")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            double a = 0, b = 0;
            return parse_pair(value, a, b) && a >= 2 && b >= 2 && a <= 1000 && b <= 1000 &&
                           a == std::floor(a) && b == std::floor(b)
                       ? std::string()
                       : "'" + value + "' is not NU,NV (whole numbers in 2..1000)";
          },
          "NU,NV"))
      ->capture_default_str();
  make->add_option("--extent", options->extent, "Size W,H of the patch")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            double a = 0, b = 0;
            return parse_pair(value, a, b) && a > 0 && b > 0
                       ? std::string()
                       : "'" + value + "' is not W,H (two numbers > 0)";
          },
          "W,H"))
      ->capture_default_str();
  make->add_option("--bend", options->bend,
                   "Bend radius R: (x, v, 0) goes to (x, R sin(v/R), R cos(v/R)); 0 = flat")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  make->add_option("-o,--output", options->output, "Output surface (.bspline, .igs, .obj ...)")
      ->required()
      ->check(extension_in({".bspline", ".igs", ".iges"}, "FILE"));
  return Command{app, [options] { return run_make(*options); }};
}

Command register_charline_command(CLI::App& parent) {
  auto o = std::make_shared<CharlineOptions>();
  CLI::App* app = parent.add_subcommand(
      "charline", "Apply a character line to a B-spline surface (.bspline) or a Catmull-Clark control mesh (.obj)");
  app->add_option("--input", o->input,
                  "Input surface (.bspline, or an .obj control mesh), or a model file (.json) to extend")
      ->required();
  app->add_option("--target", o->targets,
                  "Target polyline \"x,y,z;x,y,z;...\"; repeat for several lines at once")
      ->required()
      ->check(points_validator());
  app->add_option("--initial", o->initials,
                  "Initial polyline on the surface (default: projected); the k-th --initial "
                  "belongs to the k-th --target")
      ->check(points_validator());
  app->add_option("--limiting", o->limitings,
                  "Closed limiting polyline \"x,y,z;...\" (the last point repeats the first); "
                  "repeat for several: the area is inside an odd number of them (a line inside "
                  "another cuts a hole)")
      ->required()
      ->check(points_validator());
  app->add_option("--law", o->law, "Distribution of the constraint points")
      ->transform(one_of(keys(law_names())))
      ->capture_default_str();
  CLI::Option* points = app->add_option("--points", o->points, "Constraint points on each target")
                            ->check(CLI::Range(2, 100000))
                            ->capture_default_str();
  app->add_option("--accuracy", o->accuracy,
                  "Instead of --points: bisect until every chord between constraint points is "
                  "within this fraction of the control net's diagonal of the target")
      ->check(CLI::PositiveNumber)
      ->excludes(points);
  app->add_flag("--sliding", o->sliding,
                "The target points slide: the surface passes through them anywhere, no fixed "
                "(u, v) is moved onto them");
  CLI::Option* twist =
      app->add_option("--twist", o->twist,
                      "Tangent-plane evolution law A0,A1: the plane turns about the target's "
                      "tangent from A0 to A1 degrees (needs --tangency target or both)")
          ->check(CLI::Validator(
              [](std::string& value) -> std::string {
                double a = 0, b = 0;
                return parse_pair(value, a, b) && std::abs(a) < 90.0 && std::abs(b) < 90.0
                           ? std::string()
                           : "'" + value + "' is not A0,A1 (two angles in degrees, in (-90, 90))";
              },
              "A0,A1"));
  app->add_option("--limiting-points", o->limiting_points, "Constraint points on each limiting line")
      ->check(CLI::Range(3, 100000))
      ->capture_default_str();
  app->add_option("--tangency", o->tangency, "Lines that also impose tangency")
      ->transform(one_of(keys(tangency_names())))
      ->capture_default_str();
  app->add_option("--relax", o->relax, "No tangency on this fraction at the target's ends")
      ->check(CLI::Range(0.0, 0.4999999))
      ->capture_default_str();
  app->add_option("--adaptive", o->adaptive, "Adaptive relative deviation aimed for (0 = off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--max-steps", o->max_steps, "Adaptive steps at most")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app->add_option("--knots", o->knots, "Insert knots when the area has too few control points")
      ->transform(one_of({"auto", "off"}))
      ->capture_default_str();
  app->add_option("-o,--output", o->output, "Output surface (.bspline; .obj for a mesh)")
      ->required()
      ->check(extension_in({".bspline", ".obj"}, "FILE"));
  app->add_option("--obj", o->obj, "Also write a tessellation (.obj)")
      ->check(extension_in({".obj"}, "FILE"));
  app->add_option("--tessellate", o->tessellate, "Samples per direction of the tessellation")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  app->add_option("--iges", o->iges, "Also write IGES (.igs)")
      ->check(extension_in({".igs", ".iges"}, "FILE"));
  app->add_option("--report", o->report, "Write a JSON report");
  app->add_option("--model-out", o->model_out,
                  "Write the model file (.json): the input's history (or the input as its base) "
                  "with this character line")
      ->check(extension_in({".json"}, "MODEL"));
  // Checked while parsing, so that these are usage errors.
  app->callback([o, twist] {
    if (o->initials.size() > o->targets.size())
      throw CLI::ValidationError(
          "--initial", std::to_string(o->initials.size()) + " initial lines for " +
                           std::to_string(o->targets.size()) +
                           " target lines: the k-th --initial belongs to the k-th --target");
    if (twist->count() > 0 && o->tangency != "target" && o->tangency != "both")
      throw CLI::ValidationError("--twist", "turns the tangent plane: needs --tangency target or both");
  });
  return Command{app, [o] { return run_charline(*o); }};
}

}  // namespace linea_cli
