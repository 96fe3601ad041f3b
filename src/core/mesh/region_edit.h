// A local replacement of faces and vertices of a control mesh, and the topology edit it reports.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::mesh {

// What to replace. Indices below the mesh's vertex count name existing
// vertices; index vertex_count() + t names new_vertices[t].
struct RegionEdit {
  std::vector<int32_t> remove_faces;
  std::vector<int32_t> remove_vertices;  // must be used by no face that remains
  std::vector<std::array<double, 3>> new_vertices;
  std::vector<std::vector<int32_t>> new_faces;
  std::vector<CreaseEdge> new_creases;  // sharpness on edges of the new faces
  std::vector<int32_t> new_holes;       // positions in new_faces of the faces tagged as holes
};

// What changed, in terms a host can apply to its own copy of the mesh.
// Indices stay compact: freed slots are reused by added elements first, and
// any left over are filled by moving the last elements down (so a kept
// element keeps its index unless it is listed in moved_*).
struct TopologyEdit {
  std::size_t vertices_before = 0, vertices_after = 0;
  std::size_t faces_before = 0, faces_after = 0;
  std::vector<int32_t> removed_vertices, removed_faces;  // indices before the edit, ascending
  std::vector<int32_t> added_vertices, added_faces;      // indices after the edit, in RegionEdit order
  std::vector<std::pair<int32_t, int32_t>> moved_vertices, moved_faces;  // kept: before -> after
};

}  // namespace linea::mesh
