// The closest point of a triangle to a point, for projections onto meshes.
#pragma once

#include <array>

namespace linea::mesh {

// Closest point to p on the triangle (a, b, c) (Ericson, Real-Time Collision
// Detection 5.1.5); a degenerate triangle answers with its closest edge point.
std::array<double, 3> closest_point_on_triangle(const std::array<double, 3>& p,
                                                const std::array<double, 3>& a,
                                                const std::array<double, 3>& b,
                                                const std::array<double, 3>& c);

}  // namespace linea::mesh
