// Moving the end points of each section copy onto the surface (SPEC 2.5 step 6).
#include "core/sweep/end_snapping.h"

#include <cmath>
#include <limits>
#include <optional>

#include "core/subdiv/vec3.h"

namespace linea::sweep {
namespace {

using curves::add_scaled;
using curves::sub;
using subdiv::cross;
using subdiv::dot;

// Parameter t of the line origin + t * direction where it crosses triangle
// (a, b, c), Möller–Trumbore; none when parallel or outside.
std::optional<double> line_triangle(const Vec3& origin, const Vec3& direction, const Vec3& a,
                                    const Vec3& b, const Vec3& c) {
  const Vec3 e1 = sub(b, a), e2 = sub(c, a);
  const Vec3 p = cross(direction, e2);
  const double det = dot(e1, p);
  const double scale = std::sqrt(dot(e1, e1) * dot(e2, e2) * dot(direction, direction));
  if (std::fabs(det) <= 1e-14 * scale) return std::nullopt;
  const Vec3 s = sub(origin, a);
  const double u = dot(s, p) / det;
  constexpr double slack = 1e-9;  // a hit on a shared edge must not fall between two triangles
  if (u < -slack || u > 1 + slack) return std::nullopt;
  const Vec3 q = cross(s, e1);
  const double v = dot(direction, q) / det;
  if (v < -slack || u + v > 1 + slack) return std::nullopt;
  return dot(e2, q) / det;
}

// The crossing of the line with the faces (fan-triangulated) whose t is
// nearest to `preferred`, within [t_min, t_max].
std::optional<double> nearest_crossing(const mesh::ControlMesh& mesh, const std::vector<int32_t>& faces,
                                       const Vec3& origin, const Vec3& direction, double preferred,
                                       double t_min, double t_max) {
  std::optional<double> best;
  for (int32_t f : faces) {
    const auto& loop = mesh.face(f);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      const auto t = line_triangle(origin, direction, mesh.position(loop[0]), mesh.position(loop[k]),
                                   mesh.position(loop[k + 1]));
      if (!t || *t < t_min || *t > t_max) continue;
      if (!best || std::fabs(*t - preferred) < std::fabs(*best - preferred)) best = t;
    }
  }
  return best;
}

}  // namespace

Vec3 snap_end_onto_faces(const mesh::ControlMesh& mesh, const std::vector<int32_t>& faces,
                         const Vec3& inner, const Vec3& end, const Vec3& normal) {
  const Vec3 segment = sub(end, inner);
  if (const auto t = nearest_crossing(mesh, faces, inner, segment, 1.0, 0.0, 4.0))
    return add_scaled(inner, segment, *t);
  const double reach = std::sqrt(dot(segment, segment));
  if (const auto t = nearest_crossing(mesh, faces, end, normal, 0.0, -4.0 * reach, 4.0 * reach))
    return add_scaled(end, normal, *t);
  return end;
}

}  // namespace linea::sweep
