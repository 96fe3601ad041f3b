// The steps `linea demo` runs on each embedded model, as one ordered table.
#include "demo_steps.h"

#include <linea/linea.h>

#include <array>

#include "info_report.h"
#include "point_stats.h"
#include "stopwatch.h"
#include "surface_queries.h"

namespace linea_cli {

void DemoContext::write_level(const std::string& file_name, int32_t level) {
  const std::filesystem::path path = out_dir / file_name;
  check(linea_surface_write_file(surface.get(), path.string().c_str(), level), path.string());
  out << "wrote " << path.string() << '\n';
  entry["files"].push_back(file_name);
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

}  // namespace

const std::vector<DemoStep>& demo_steps() {
  // clang-format off
  static const std::vector<DemoStep> steps{
      {"build surface", build_surface},
      {"record info", record_info},
      {"write control mesh", write_control_mesh},
      {"refine", refine},
      {"write refined mesh", write_refined_mesh},
      {"sample limit surface", sample_limit},
  };
  // clang-format on
  return steps;
}

}  // namespace linea_cli
