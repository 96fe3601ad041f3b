// What a region edit replaced, kept so that the edit can be reverted in place, bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/mesh/region_edit.h"

namespace linea::mesh {

// Filled by ControlMesh::replace_region on request, in O(size of the edit):
// everything the edit removed or overwrote, in the mesh's numbering before
// it. ControlMesh::revert_region takes it with the edit's report and gives
// back the mesh as it was: the same slots, loops, holes, sharpness, creases
// and the same order of every vertex's face list.
struct RegionRestore {
  std::vector<std::array<double, 3>> vertex_positions;  // of the removed vertices, ascending
  std::vector<double> vertex_sharpness;                 // of the removed vertices, ascending
  std::vector<std::vector<int32_t>> face_loops;         // of the removed faces, ascending
  std::vector<char> face_holes;                         // of the removed faces, ascending
  // The face list, before the edit, of every vertex whose list it rewrote.
  std::vector<std::pair<int32_t, std::vector<int32_t>>> vertex_faces;
  // The sharpness before the edit of every edge of a removed or new face
  // that had one, by the edge's key (undirected_edge_key) in the slots the
  // new faces' vertices take before the kept vertices move down.
  std::vector<std::pair<uint64_t, double>> creases;
};

// The report of the edit that undoes `edit`: what it added is removed, what
// it removed is added back, moved elements move back.
TopologyEdit inverse_edit(const TopologyEdit& edit);

}  // namespace linea::mesh
