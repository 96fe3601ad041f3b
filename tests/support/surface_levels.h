// A core surface's refined level as flat arrays, for comparing it with a fresh refinement.
#pragma once

#include <vector>

#include "core/subdiv/surface.h"
#include "support/level_correspondence.h"

namespace linea::test {

inline LevelArrays level_arrays(const subdiv::Surface& s, int level) {
  LevelArrays out;
  out.positions.resize(3 * s.level_vertex_count(level));
  s.level_positions(level, out.positions.data());
  out.limit.resize(out.positions.size());
  s.limit_points(level, out.limit.data(), nullptr);
  out.face_sizes.resize(s.level_face_count(level));
  out.face_vertices.resize(s.level_face_vertex_count(level));
  s.level_faces(level, out.face_sizes.data(), out.face_vertices.data());
  std::vector<mesh::CreaseEdge> creases;
  s.level_creases(level, creases);
  for (const auto& c : creases) out.creases.emplace_back(c.v0, c.v1, c.sharpness);
  std::vector<mesh::CornerVertex> corners;
  s.level_corners(level, corners);
  for (const auto& c : corners) out.corners.emplace_back(c.vertex, c.sharpness);
  return out;
}

}  // namespace linea::test
