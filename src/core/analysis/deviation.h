// Distance of one mesh's vertices to another mesh's surface (closest point on its triangles).
#pragma once

#include <array>
#include <vector>

#include "core/mesh/closest_point.h"
#include "core/mesh/mesh_data.h"

namespace linea::analysis {

using mesh::closest_point_on_triangle;

// For every vertex of `from`, its unsigned distance to the surface of `to`
// (polygons fan-split into triangles), exact: a uniform grid of cells only
// limits which triangles are tried. Throws Error naming "from" or "to" for bad meshes.
std::vector<double> vertex_deviation(const mesh::MeshData& from, const mesh::MeshData& to);

}  // namespace linea::analysis
