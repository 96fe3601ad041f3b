// The difference between two control meshes under a vertex correspondence, as a change the refined levels follow.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/topology_update.h"

namespace linea::subdiv {

// `after`'s vertex v is `before`'s vertex before_vertex[v] (-1: a new one; no
// two the same). A face of `after` is kept when `before` has a face with the
// same loop (same first vertex) and the same hole tag; every other face of
// `after` is added and every unmatched face of `before` removed. The seeds
// are the vertices of added faces, the kept vertices of removed faces, and
// every vertex whose position, corner sharpness or the crease of an edge at
// it differs. O(mesh). Throws Error(invalid_argument) naming before_vertex
// when it maps two vertices to one or out of range.
ControlChange control_change(const mesh::ControlMesh& before, const mesh::ControlMesh& after,
                             const std::vector<int32_t>& before_vertex);

}  // namespace linea::subdiv
