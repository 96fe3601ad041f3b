// The steps `linea demo` runs on each embedded model, as one ordered table.
#include "demo_steps.h"

#include <linea/linea.h>

#include <array>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "bspline_handle.h"
#include "info_report.h"
#include "json_file.h"
#include "point_stats.h"
#include "stopwatch.h"
#include "surface_queries.h"
#include "sweep_insertion.h"
#include "sweep_names.h"

namespace linea_cli {

void DemoContext::write_level(const std::string& file_name, int32_t level) {
  const std::filesystem::path path = out_dir / file_name;
  check(linea_surface_write_file(surface.get(), path.string().c_str(), level), path.string());
  out << "wrote " << path.string() << '\n';
  entry["files"].push_back(file_name);
  // A picture of the same level next to it: the mean-curvature map.
  const std::string picture_name = path.stem().string() + ".png";
  const std::filesystem::path picture = out_dir / picture_name;
  linea_render_options render{};
  check(linea_render_options_init(&render));
  render.width = 480;
  render.height = 360;
  render.level = level;
  render.field = LINEA_FIELD_MEAN;
  check(linea_surface_render_png(surface.get(), &render, picture.string().c_str()),
        picture.string());
  out << "wrote " << picture.string() << '\n';
  entry["files"].push_back(picture_name);
}

namespace {

void build_surface(DemoContext& c) {
  const DemoModel& m = c.model;
  linea_surface surface = nullptr;
  check(linea_surface_create(nullptr, m.positions.data(), m.positions.size() / 3,
                             m.face_sizes.data(), m.face_sizes.size(), m.face_vertices.data(),
                             m.face_vertices.size(), &surface),
        m.name);
  c.surface = SurfaceHandle(surface);
  for (const DemoCrease& crease : m.creases)
    check(linea_surface_set_edge_sharpness(c.surface.get(), crease.v0, crease.v1, crease.sharpness),
          m.name);
  c.entry["name"] = m.name;
  c.entry["description"] = m.description;
  c.entry["files"] = nlohmann::ordered_json::array();
  c.out << m.name << ": " << m.description << '\n';
}

void record_info(DemoContext& c) {
  const linea_surface_info info = surface_info(c.surface.get());
  print_info(c.out, info);
  c.entry["info"] = info_to_json(info);
  // The headline topology, also at top level so that readers need not dig.
  c.entry["euler_characteristic"] = info.euler_characteristic;
  c.entry["genus"] = info.genus;
  c.entry["boundary_loops"] = info.boundary_loop_count;
}

void write_control_mesh(DemoContext& c) {
  c.write_level(c.model.name + "_control.obj", 0);
}

void refine(DemoContext& c) {
  const Stopwatch watch;
  check(linea_surface_refine(c.surface.get(), c.refine_level), c.model.name);
  c.entry["timings_ms"]["refine"] = watch.elapsed_ms();

  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (int32_t level = 0; level <= c.refine_level; ++level) {
    const LevelCounts counts = level_counts(c.surface.get(), level);
    const std::size_t creases = level_crease_count(c.surface.get(), level);
    levels.push_back({{"level", level},
                      {"vertices", counts.vertices},
                      {"faces", counts.faces},
                      {"face_vertices", counts.face_vertices},
                      {"crease_edges", creases}});
    c.out << "  level " << level << ": " << counts.vertices << " vertices, " << counts.faces
          << " faces, " << creases << " crease edges\n";
  }
  c.entry["levels"] = levels;
}

void write_refined_mesh(DemoContext& c) {
  c.write_level(c.model.name + "_level" + std::to_string(c.refine_level) + ".obj", c.refine_level);
}

// Face centres in each face's own parameterisation: (1/3, 1/3) is the barycentre of a
// triangle; for quads and for n-gons (Bfr's quadrangulated sub-faces) it is (0.5, 0.5).
std::array<double, 2> face_centre_uv(int32_t face_size) {
  if (face_size == 3) return {1.0 / 3.0, 1.0 / 3.0};
  return {0.5, 0.5};
}

void sample_limit(DemoContext& c) {
  linea_surface s = c.surface.get();
  const LevelFaces control_faces = level_faces(s, 0);
  const std::vector<double> refined = level_positions(s, c.refine_level);

  const Stopwatch watch;
  const LimitPoints control_limit = limit_points(s, 0);
  std::vector<double> centre_positions, centre_normals;
  centre_positions.reserve(3 * control_faces.sizes.size());
  centre_normals.reserve(3 * control_faces.sizes.size());
  for (std::size_t face = 0; face < control_faces.sizes.size(); ++face) {
    const std::array<double, 2> uv = face_centre_uv(control_faces.sizes[face]);
    double position[3], normal[3];
    check(linea_surface_limit_evaluate(s, static_cast<int32_t>(face), uv[0], uv[1], position,
                                       nullptr, nullptr, normal),
          c.model.name);
    centre_positions.insert(centre_positions.end(), position, position + 3);
    centre_normals.insert(centre_normals.end(), normal, normal + 3);
  }
  const LimitPoints refined_limit = limit_points(s, c.refine_level);
  const double limit_ms = watch.elapsed_ms();

  // The densest sampling (the refined level pushed to the limit) bounds the surface best.
  BoundingBox box;
  box.add_all(refined_limit.positions);
  box.add_all(control_limit.positions);
  box.add_all(centre_positions);
  const double distance = max_pairwise_distance(refined, refined_limit.positions);

  c.entry["timings_ms"]["limit"] = limit_ms;
  c.entry["limit"] = {{"bounding_box", box.to_json()},
                      {"control_limit_points", control_limit.positions.size() / 3},
                      {"face_centre_samples", centre_positions.size() / 3},
                      {"max_refined_to_limit_distance", distance},
                      {"refined_to_limit_level", c.refine_level},
                      {"max_normal_length_error",
                       std::max(max_unit_length_error(control_limit.normals),
                                std::max(max_unit_length_error(centre_normals),
                                         max_unit_length_error(refined_limit.normals)))}};
  c.out << "  limit: bounding box diagonal " << box.diagonal()
        << ", max refined-to-limit distance at level " << c.refine_level << " " << distance << '\n';
}

// The model's vertex indices as they are now. The selections are written in the
// model's own indices, but every insertion renumbers vertices (indices stay compact:
// the removed directrix vertices' slots are reused, and some kept vertices move), so
// each edit's removed list and moved pairs are applied to the whole table.
class VertexTable {
 public:
  explicit VertexTable(std::size_t count) : current_(count) {
    std::iota(current_.begin(), current_.end(), 0);
  }
  std::vector<int32_t> map(const std::vector<int32_t>& original) const {
    std::vector<int32_t> now;
    for (int32_t v : original) {
      if (current_.at(static_cast<std::size_t>(v)) < 0)
        throw std::logic_error("vertex " + std::to_string(v) +
                               " was removed by an earlier feature");
      now.push_back(current_[static_cast<std::size_t>(v)]);
    }
    return now;
  }
  void apply(const SweepOutcome& outcome) {
    for (int32_t& v : current_)
      if (v >= 0) v = outcome.map_vertex(v);
  }

 private:
  std::vector<int32_t> current_;  // -1 once removed
};

nlohmann::ordered_json insert_feature(DemoContext& c, const DemoFeature& feature,
                                      VertexTable& vertices) {
  linea_surface s = c.surface.get();
  const LevelCounts before = level_counts(s, 0);
  const Stopwatch watch;
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  std::size_t influence_faces = 0, added_vertices = 0;
  double insert_ms = 0.0;
  SweepSpec spec = feature.spec;
  // A boss or pocket carries its outline and curve in the spec: one insertion, no path.
  const std::vector<std::vector<int32_t>> selections =
      feature.selections.empty() ? std::vector<std::vector<int32_t>>{{}} : feature.selections;
  for (const std::vector<int32_t>& selection : selections) {
    spec.directrix = vertices.map(selection);
    const SweepOutcome outcome = insert_sweep(s, spec);
    if (!outcome.inserted) {
      const SweepDiagnostic& first = outcome.diagnostics.front();
      throw std::runtime_error(feature.name + ": " + first.parameter + ": " + first.message + " [" +
                               first.code + "]");
    }
    vertices.apply(outcome);
    influence_faces += outcome.summary.influence_face_count;
    added_vertices += outcome.summary.added_vertex_count;
    insert_ms += outcome.summary.insert_ms;
    members.push_back({{"directrix", spec.directrix},
                       {"influence_faces", outcome.summary.influence_face_count},
                       {"insert_ms", outcome.summary.insert_ms},
                       {"removed_vertices", outcome.summary.removed_vertex_count},
                       {"added_vertices", outcome.summary.added_vertex_count},
                       {"moved_vertices", outcome.summary.moved_vertex_count}});
  }
  const LevelCounts after = level_counts(s, 0);
  check(linea_surface_refine(s, c.feature_level), c.model.name);
  const LevelCounts refined = level_counts(s, c.feature_level);
  const double total_ms = watch.elapsed_ms();

  const std::string file_name = c.model.name + "_" + feature.name + ".obj";
  const linea_sweep_params& p = feature.spec.scalars;
  c.out << "  " << feature.name << ": " << selections.size() << " x "
        << feature_class_name(p.feature_class) << " (" << behaviour_name(p.behaviour) << "), "
        << influence_faces << " influence faces, " << before.vertices << " -> " << after.vertices
        << " control vertices, insertion " << insert_ms << " ms\n";
  c.write_level(file_name, c.feature_level);
  return {{"name", feature.name},
          {"class", feature_class_name(p.feature_class)},
          {"behaviour", behaviour_name(p.behaviour)},
          {"status", "ok"},
          {"pattern_size", selections.size()},
          {"influence_faces", influence_faces},
          {"added_vertices", added_vertices},
          {"insert_ms", insert_ms},
          {"vertices_before", before.vertices},
          {"vertices_after", after.vertices},
          {"faces_before", before.faces},
          {"faces_after", after.faces},
          {"level", c.feature_level},
          {"level_vertices", refined.vertices},
          {"level_faces", refined.faces},
          {"file", file_name},
          {"total_ms", total_ms},
          {"members", members}};
}

// The model's features, in order, each on top of the ones before (so the second
// result shows both); each result is refined and written.
void insert_features(DemoContext& c) {
  const Stopwatch watch;
  VertexTable vertices(c.model.positions.size() / 3);
  c.entry["features"] = nlohmann::ordered_json::array();
  nlohmann::ordered_json earlier = nlohmann::ordered_json::array();
  for (const DemoFeature& feature : c.model.features) {
    nlohmann::ordered_json entry = insert_feature(c, feature, vertices);
    entry["on_top_of"] = earlier;  // the features already in the mesh it was inserted into
    earlier.push_back(feature.name);
    c.entry["features"].push_back(std::move(entry));
  }
  c.entry["timings_ms"]["features"] = watch.elapsed_ms();
}

}  // namespace

nlohmann::ordered_json apply_demo_character_line(const DemoPatch& patch,
                                                 const std::filesystem::path& out_dir,
                                                 std::ostream& out) {
  out << patch.name << ": " << patch.description << '\n';
  BSplineHandle surface;
  check(linea_bspline_create(patch.degree, patch.degree, patch.count_u, patch.count_v, nullptr, 0,
                             nullptr, 0, patch.control_points.data(), nullptr, surface.out()),
        patch.name);
  linea_charline_params params;
  check(linea_charline_params_init(&params));
  params.target = patch.target.data();
  params.target_count = patch.target.size() / 3;
  params.limiting = patch.limiting.data();
  params.limiting_count = patch.limiting.size() / 3;
  params.target_points = patch.target_points;
  params.adaptive_epsilon = patch.adaptive_epsilon;
  params.knots_auto = patch.knots_auto ? 1 : 0;
  linea_charline_report r;
  std::memset(&r, 0, sizeof(r));
  r.struct_size = sizeof(r);
  check(linea_bspline_apply_character_line(surface.get(), &params, &r), patch.name);
  int32_t count_u = 0, count_v = 0;
  check(linea_bspline_get_counts(surface.get(), nullptr, nullptr, &count_u, &count_v), patch.name);

  nlohmann::ordered_json report = {
      {"name", patch.name},
      {"description", patch.description},
      {"status", "ok"},
      {"diagnostics", nlohmann::ordered_json::array()},
      {"lines",
       {{{"kind", "target"},
         {"max_relative_deviation", r.target_relative_deviation},
         {"constraints", r.target_constraints}},
        {{"kind", "limiting"},
         {"max_relative_deviation", r.limiting_relative_deviation},
         {"constraints", r.limiting_constraints}}}},
      {"adaptive_epsilon", patch.adaptive_epsilon},
      {"stopped", r.stop_reason == LINEA_CHARLINE_STOP_SUCCESS       ? "success"
                  : r.stop_reason == LINEA_CHARLINE_STOP_NO_PROGRESS ? "no_progress"
                                                                     : "max_steps"},
      {"iterations", r.iterations},
      {"knots_added", r.knots_added},
      {"free_nodes", r.free_nodes},
      {"controls_before", {patch.count_u, patch.count_v}},
      {"controls_after", {count_u, count_v}},
      {"gaussian_curvature_range", {r.gaussian_min, r.gaussian_max}},
      {"solve_ms", r.solve_ms},
      {"files", nlohmann::ordered_json::array()}};
  out << "  character line: target deviation " << r.target_relative_deviation
      << " (relative, aimed for " << patch.adaptive_epsilon << "), " << r.iterations
      << " iterations, " << r.knots_added << " knots added\n";

  const std::string surface_name = patch.name + ".bspline", mesh_name = patch.name + ".obj";
  const std::string picture_name = patch.name + ".png";
  for (const std::string& name : {surface_name, mesh_name}) {
    const std::filesystem::path path = out_dir / name;
    check(linea_bspline_write_file(surface.get(), path.string().c_str(), patch.tessellation),
          path.string());
    out << "wrote " << path.string() << '\n';
    report["files"].push_back(name);
  }
  linea_render_options render{};
  check(linea_render_options_init(&render));
  render.width = 480;
  render.height = 360;
  render.field = LINEA_FIELD_GAUSSIAN;
  const std::filesystem::path picture = out_dir / picture_name;
  check(linea_bspline_render_png(surface.get(), &render, patch.tessellation,
                                 picture.string().c_str()),
        picture.string());
  out << "wrote " << picture.string() << '\n';
  report["files"].push_back(picture_name);
  const std::string report_name = patch.name + "_charline.json";
  report["files"].push_back(report_name);
  write_json_file(out_dir / report_name, report);
  out << "wrote " << (out_dir / report_name).string() << '\n';
  return report;
}

const std::vector<DemoStep>& demo_steps() {
  // clang-format off
  static const std::vector<DemoStep> steps{
      {"build surface", build_surface},
      {"record info", record_info},
      {"write control mesh", write_control_mesh},
      {"refine", refine},
      {"write refined mesh", write_refined_mesh},
      {"sample limit surface", sample_limit},
      {"insert sweep features", insert_features},
  };
  // clang-format on
  return steps;
}

}  // namespace linea_cli
