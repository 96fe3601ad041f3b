// The closest point of a triangle to a point, for projections onto meshes.
#include "core/mesh/closest_point.h"

#include <algorithm>
#include <utility>

#include "core/curves/vec3_ops.h"

namespace linea::mesh {

using curves::add_scaled;
using curves::distance;
using curves::dot;
using curves::sub;
using Vec3 = std::array<double, 3>;

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return add_scaled(a, ab, d1 / (d1 - d3));
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return add_scaled(a, ac, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return add_scaled(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = va + vb + vc;
  if (denom == 0.0) {  // degenerate triangle: its closest edge point is the best answer
    Vec3 best = a;
    for (const auto& [s, e] : {std::pair<Vec3, Vec3>{a, b}, {b, c}, {c, a}}) {
      const Vec3 se = sub(e, s);
      const double len2 = dot(se, se);
      const double t = len2 > 0.0 ? std::clamp(dot(sub(p, s), se) / len2, 0.0, 1.0) : 0.0;
      const Vec3 q = add_scaled(s, se, t);
      if (distance(p, q) < distance(p, best)) best = q;
    }
    return best;
  }
  return add_scaled(add_scaled(a, ab, vb / denom), ac, vc / denom);
}

}  // namespace linea::mesh
