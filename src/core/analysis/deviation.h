// Distance of one mesh's vertices to another mesh's surface (closest point on its triangles).
#pragma once

#include <array>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::analysis {

// Closest point to p on the triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
std::array<double, 3> closest_point_on_triangle(const std::array<double, 3>& p,
                                                const std::array<double, 3>& a,
                                                const std::array<double, 3>& b,
                                                const std::array<double, 3>& c);

// For every vertex of `from`, its unsigned distance to the surface of `to`
// (polygons fan-split into triangles), exact: a uniform grid of cells only
// limits which triangles are tried. Throws Error naming "from" or "to" for bad meshes.
std::vector<double> vertex_deviation(const mesh::MeshData& from, const mesh::MeshData& to);

}  // namespace linea::analysis
