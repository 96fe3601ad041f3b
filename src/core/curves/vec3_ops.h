// Named arithmetic on Vec3 (std::array<double, 3>) for the curve and sweep code.
#pragma once

#include <cmath>

#include "core/subdiv/vec3.h"

namespace linea::curves {

// Named functions rather than operators: operators on std::array declared here
// would not be found from other namespaces (ADL only looks into std).
using Vec3 = subdiv::Vec3;
using subdiv::cross;
using subdiv::dot;
using subdiv::normalized;

inline Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 scale(const Vec3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
// a + s * b, the workhorse of affine combinations.
inline Vec3 add_scaled(const Vec3& a, const Vec3& b, double s) {
  return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]};
}
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return add_scaled(a, sub(b, a), t);
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline double distance(const Vec3& a, const Vec3& b) {
  return norm(sub(a, b));
}
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

}  // namespace linea::curves
