// Everything of a control mesh a later call can see, in a form that compares exactly.
#pragma once

#include <algorithm>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "core/mesh/control_mesh.h"

namespace linea::test {

// Arrays, face lists per vertex, creases by edge, corners and the
// face-vertex count. The order of a vertex's face list is not promised by
// every edit; `sorted_lists` compares the lists as sets.
struct MeshState {
  std::vector<double> positions;
  std::vector<int32_t> face_sizes, face_vertices, holes;
  std::vector<std::vector<int32_t>> vertex_faces;
  std::map<std::pair<int32_t, int32_t>, double> creases;
  std::map<int32_t, double> corners;
  std::size_t face_vertex_count = 0;
  bool operator==(const MeshState& o) const {
    return positions.size() == o.positions.size() &&
           std::memcmp(positions.data(), o.positions.data(), positions.size() * sizeof(double)) == 0 &&
           face_sizes == o.face_sizes && face_vertices == o.face_vertices && holes == o.holes &&
           vertex_faces == o.vertex_faces && creases == o.creases && corners == o.corners &&
           face_vertex_count == o.face_vertex_count;
  }
};

inline MeshState state_of(const mesh::ControlMesh& m, bool sorted_lists = true) {
  const mesh::MeshData data = m.to_mesh_data();
  MeshState s;
  s.positions = data.positions;
  s.face_sizes = data.face_sizes;
  s.face_vertices = data.face_vertices;
  s.holes = data.holes;
  for (const auto& c : data.creases) s.creases[{std::min(c.v0, c.v1), std::max(c.v0, c.v1)}] = c.sharpness;
  for (const auto& c : data.corners) s.corners[c.vertex] = c.sharpness;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    std::vector<int32_t> faces = m.vertex_faces(static_cast<int32_t>(v));
    if (sorted_lists) std::sort(faces.begin(), faces.end());
    s.vertex_faces.push_back(std::move(faces));
  }
  s.face_vertex_count = m.face_vertex_count();
  return s;
}

}  // namespace linea::test
