// Cross-sections of a refined surface's limit by a plane, and their height and width, for the sweep tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "core/curves/vec3_ops.h"
#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/subdiv/vec3.h"

namespace linea::test {

using Point2 = std::array<double, 2>;  // (across, up) in a cutting plane
using subdiv::Vec3;

// A plane cutting the surface: through `origin`, normal to the directrix,
// with `across` (in the tangent plane) and `up` (the surface normal) spanning it.
struct CuttingPlane {
  Vec3 origin, normal, across, up;
  double radius;  // only the part of the surface this close to the origin counts
};

inline Point2 in_plane(const CuttingPlane& plane, const Vec3& p) {
  const Vec3 d = curves::sub(p, plane.origin);
  return {subdiv::dot(d, plane.across), subdiv::dot(d, plane.up)};
}

// The limit surface, sampled at the limit points of every vertex of a refined level.
struct LimitMesh {
  std::vector<Vec3> points;
  std::vector<int32_t> sizes, loops;
};

inline LimitMesh limit_mesh(subdiv::Surface& surface, int level) {
  surface.refine(level);
  LimitMesh out;
  std::vector<double> flat(3 * surface.level_vertex_count(level));
  surface.limit_points(level, flat.data(), nullptr);
  for (std::size_t v = 0; v < flat.size() / 3; ++v) out.points.push_back({flat[3 * v], flat[3 * v + 1], flat[3 * v + 2]});
  out.sizes.resize(surface.level_face_count(level));
  out.loops.resize(surface.level_face_vertex_count(level));
  surface.level_faces(level, out.sizes.data(), out.loops.data());
  return out;
}

// The cross-section of the sampled limit surface: where its edges cross the
// plane, sorted across. Limit points are exact; between them the edges are
// chords a few thousandths of the section long.
inline std::vector<Point2> cross_section(const LimitMesh& limit, const CuttingPlane& plane) {
  std::vector<Point2> out;
  std::set<std::pair<int32_t, int32_t>> seen;
  std::size_t at = 0;
  for (int32_t size : limit.sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int32_t a = limit.loops[at + k], b = limit.loops[at + (k + 1) % size];
      if (!seen.insert({std::min(a, b), std::max(a, b)}).second) continue;
      const Vec3& p = limit.points[a];
      const Vec3& q = limit.points[b];
      const double dp = subdiv::dot(curves::sub(p, plane.origin), plane.normal);
      const double dq = subdiv::dot(curves::sub(q, plane.origin), plane.normal);
      if ((dp > 0) == (dq > 0) || dp == dq) continue;
      const double t = dp / (dp - dq);
      const Vec3 x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
      if (curves::distance(x, plane.origin) <= plane.radius) out.push_back(in_plane(plane, x));
    }
    at += static_cast<std::size_t>(size);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The control vertices lying in the plane (within the radius), sorted across:
// the control polygon Catmull-Clark refines into the cross-section.
inline std::vector<Point2> control_polygon(const mesh::ControlMesh& mesh, const CuttingPlane& plane) {
  std::vector<Point2> out;
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v) {
    const Vec3& p = mesh.position(v);
    if (std::fabs(subdiv::dot(curves::sub(p, plane.origin), plane.normal)) > 1e-9) continue;
    if (curves::distance(p, plane.origin) <= plane.radius) out.push_back(in_plane(plane, p));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The uniform cubic B-spline of a control polygon, densely sampled.
inline std::vector<Point2> uniform_cubic_bspline(const std::vector<Point2>& control) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i + 3 < control.size(); ++i) {
    for (int s = 0; s <= 200; ++s) {
      const double t = s / 200.0, u = 1 - t;
      const double b[4] = {u * u * u / 6, (3 * t * t * t - 6 * t * t + 4) / 6,
                           (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, t * t * t / 6};
      Point2 p{0, 0};
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 2; ++c) p[c] += b[k] * control[i + k][c];
      out.push_back(p);
    }
  }
  return out;
}

// Up coordinate of a cross-section (sorted across) at `across`, linearly
// between its points; 0 for an empty one (a plane through the base).
inline double up_at(const std::vector<Point2>& section, double across) {
  if (section.empty()) return 0.0;
  const auto it = std::lower_bound(section.begin(), section.end(), Point2{across, -INFINITY});
  if (it == section.begin()) return it->at(1);
  if (it == section.end()) return section.back()[1];
  const Point2 &a = *(it - 1), &b = *it;
  return b[0] == a[0] ? a[1] : a[1] + (across - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
}

// The feature's height: the largest distance of the cross-section from the
// surface without it (`base`, the same plane's cut before the insertion;
// empty: the plane up = 0), either side, so grooves count too; its width:
// how far across that distance stays at half the height or more.
struct Measure {
  double height = 0.0;
  double width = 0.0;
};

inline Measure measure(const std::vector<Point2>& section, const std::vector<Point2>& base = {}) {
  std::vector<Point2> rise;
  for (const auto& p : section) rise.push_back({p[0], p[1] - up_at(base, p[0])});
  double extreme = 0.0;
  for (const auto& p : rise)
    if (std::fabs(p[1]) > std::fabs(extreme)) extreme = p[1];
  const double half = extreme / 2;
  // The outermost crossings of half height on each side.
  double left = INFINITY, right = -INFINITY;
  for (std::size_t i = 0; i + 1 < rise.size(); ++i) {
    const Point2 &a = rise[i], &b = rise[i + 1];
    if ((a[1] - half) * (b[1] - half) > 0 || a[1] == b[1]) continue;
    const double x = a[0] + (half - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
    left = std::min(left, x);
    right = std::max(right, x);
  }
  return {std::fabs(extreme), right - left};
}

}  // namespace linea::test
