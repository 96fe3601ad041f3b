// Generated patterns: copies of a directrix translated or rotated, re-projected and snapped onto edge paths.
#include "core/sweep/generated_pattern.h"

#include <optional>
#include <string>

#include "core/error.h"
#include "core/error_text.h"
#include "core/mesh/closest_point.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/directrix_path.h"

namespace linea::sweep {
namespace {

using curves::add_scaled;
using curves::sub;
using subdiv::cross;
using subdiv::dot;

Vec3 moved(const Vec3& p, const PatternTransform& t, int times) {
  if (t.kind == PatternTransform::Kind::translation) return add_scaled(p, t.step, times);
  // Rodrigues' rotation of p about the axis by times * angle.
  const Vec3 k = subdiv::normalized(t.axis_direction);
  const Vec3 v = sub(p, t.axis_point);
  const double a = t.angle * times, c = std::cos(a), s = std::sin(a);
  const Vec3 kv = cross(k, v);
  const double kd = dot(k, v) * (1.0 - c);
  return {t.axis_point[0] + v[0] * c + kv[0] * s + k[0] * kd, t.axis_point[1] + v[1] * c + kv[1] * s + k[1] * kd,
          t.axis_point[2] + v[2] * c + kv[2] * s + k[2] * kd};
}

// p projected onto the faces around the mesh vertex nearest to it; nullopt
// when no vertex is at a finite distance (p is beyond the range of doubles,
// or so far that the distance overflows).
std::optional<Vec3> project_onto_mesh(const mesh::ControlMesh& mesh, const Vec3& p) {
  const int32_t nearest = mesh.nearest_vertex(p);
  if (nearest < 0) return std::nullopt;
  Vec3 result = mesh.position(nearest);
  double best = curves::distance(result, p);
  for (int32_t f : mesh.vertex_faces(nearest)) {
    const auto& loop = mesh.face(f);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      const Vec3 q = mesh::closest_point_on_triangle(p, mesh.position(loop[0]), mesh.position(loop[k]), mesh.position(loop[k + 1]));
      if (curves::distance(q, p) < best) {
        best = curves::distance(q, p);
        result = q;
      }
    }
  }
  return result;
}

}  // namespace

std::vector<DirectrixParams> generate_pattern_selections(const mesh::ControlMesh& mesh,
                                                         const DirectrixParams& base, int count,
                                                         const PatternTransform& transform) {
  if (count < 1 || count > 10000)
    throw Error(Status::invalid_argument, "pattern: the count must be between 1 and 10000");
  const DirectrixPath path = normalise_directrix(base);
  if (path.vertices.size() < 2) throw Error(Status::invalid_argument, "pattern: the base directrix needs 2 vertices");
  const curves::Polyline polyline = directrix_polyline(path, mesh);
  const double step = curves::length(polyline) /
                      static_cast<double>(path.closed ? path.vertices.size() : path.vertices.size() - 1);
  std::vector<DirectrixParams> members{base};
  for (int k = 1; k < count; ++k) {
    curves::Polyline copy;
    copy.closed = path.closed;
    for (const Vec3& p : polyline.points) {
      // A finite step can still move a copy beyond the doubles (1e308 x 2):
      // such a copy has no nearest vertex to project onto.
      const std::optional<Vec3> on = project_onto_mesh(mesh, moved(p, transform, k));
      if (!on)
        throw Error(Status::invalid_argument, "transform: member " + std::to_string(k) +
                                                  "'s directrix moves too far to be projected onto the surface");
      copy.points.push_back(*on);
    }
    try {
      const SnappedPath snapped = snap_curve_to_edges(mesh, copy, 0.5 * step);
      members.push_back({snapped.vertices, snapped.closed, {}, {}, 0.0});
    } catch (const Error& error) {
      throw Error(Status::invalid_argument,
                  "pattern.member[" + std::to_string(k) + "]: " + message_sentence(error.what()));
    }
  }
  return members;
}

}  // namespace linea::sweep
