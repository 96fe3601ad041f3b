// Count-then-copy reads of a surface through the C API, returned as std::vector.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace linea_cli {

struct LevelCounts {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t face_vertices = 0;
};

struct LevelFaces {
  std::vector<int32_t> sizes;
  std::vector<int32_t> vertices;
};

struct LimitPoints {
  std::vector<double> positions;  // 3 per vertex
  std::vector<double> normals;    // 3 per vertex
};

linea_surface_info surface_info(linea_surface surface);
linea_surface_options surface_options(linea_surface surface);
LevelCounts level_counts(linea_surface surface, int32_t level);
std::size_t level_crease_count(linea_surface surface, int32_t level);
std::vector<double> level_positions(linea_surface surface, int32_t level);
LevelFaces level_faces(linea_surface surface, int32_t level);
LimitPoints limit_points(linea_surface surface, int32_t level);

}  // namespace linea_cli
