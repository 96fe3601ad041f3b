// Count-then-copy reads of a surface through the C API, returned as std::vector.
#include "surface_queries.h"

#include "surface_handle.h"

namespace linea_cli {

linea_surface_info surface_info(linea_surface surface) {
  linea_surface_info info{};
  info.struct_size = sizeof(info);
  check(linea_surface_get_info(surface, &info));
  return info;
}

linea_surface_options surface_options(linea_surface surface) {
  linea_surface_options options{};
  check(linea_surface_options_init(&options));
  check(linea_surface_get_options(surface, &options));
  return options;
}

LevelCounts level_counts(linea_surface surface, int32_t level) {
  LevelCounts counts;
  check(linea_surface_level_counts(surface, level, &counts.vertices, &counts.faces,
                                   &counts.face_vertices));
  return counts;
}

std::size_t level_crease_count(linea_surface surface, int32_t level) {
  std::size_t count = 0;
  check(linea_surface_level_crease_count(surface, level, &count));
  return count;
}

std::vector<double> level_positions(linea_surface surface, int32_t level) {
  const LevelCounts counts = level_counts(surface, level);
  std::vector<double> positions(3 * counts.vertices);
  check(linea_surface_level_positions(surface, level, positions.data(), counts.vertices));
  return positions;
}

LevelFaces level_faces(linea_surface surface, int32_t level) {
  const LevelCounts counts = level_counts(surface, level);
  LevelFaces faces;
  faces.sizes.resize(counts.faces);
  faces.vertices.resize(counts.face_vertices);
  check(linea_surface_level_faces(surface, level, faces.sizes.data(), counts.faces,
                                  faces.vertices.data(), counts.face_vertices));
  return faces;
}

LimitPoints limit_points(linea_surface surface, int32_t level) {
  const LevelCounts counts = level_counts(surface, level);
  LimitPoints points;
  points.positions.resize(3 * counts.vertices);
  points.normals.resize(3 * counts.vertices);
  check(linea_surface_limit_points(surface, level, points.positions.data(), points.normals.data(),
                                   counts.vertices));
  return points;
}

}  // namespace linea_cli
