// A direct control-point edit done as an index-preserving local edit of the control mesh.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"

namespace linea::model {

// Moves control vertex `vertex` to `position`. Every index (vertices and
// faces) stays where it was and the cost is O(valence): the vertex and its
// faces are replaced by copies that take back the same slots. The refined
// levels are kept: only their vertices that depend on the moved one are
// recomputed (O(its neighbourhood) at each level). Throws
// Error(out_of_range / invalid_argument) naming `vertex` or `position`.
mesh::TopologyEdit move_control_vertex(subdiv::Surface& surface, int32_t vertex, const mesh::Point3& position);

// The edit an owner records for moving `vertices` (distinct, in range): each
// of them and each of their faces replaced at its old index. O(their faces).
mesh::TopologyEdit moved_vertices_edit(const mesh::ControlMesh& mesh, const std::vector<int32_t>& vertices);

// Moves several distinct vertices at once, the same way (O(their faces)).
void move_control_vertices(subdiv::Surface& surface, const std::vector<int32_t>& vertices,
                           const std::vector<mesh::Point3>& positions);

}  // namespace linea::model
