// Small 3-vector helpers on std::array<double, 3>.
#pragma once

#include <array>
#include <cmath>

namespace linea::subdiv {

using Vec3 = std::array<double, 3>;

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Unit vector along `a`; the zero vector stays zero (a degenerate tangent plane).
inline Vec3 normalized(const Vec3& a) {
  const double length = std::sqrt(dot(a, a));
  if (length == 0.0) return a;
  return {a[0] / length, a[1] / length, a[2] / length};
}

}  // namespace linea::subdiv
