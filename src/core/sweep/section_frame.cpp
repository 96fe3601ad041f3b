// Computing the section frame (with its degenerate cases) and the section's local 2D profile.
#include "core/sweep/section_frame.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "core/curves/polyline.h"

namespace linea::sweep {
namespace {

using curves::add_scaled;
using curves::cross;
using curves::dot;
using curves::norm;
using curves::normalized;
using curves::scale;
using curves::sub;

// The sign convention for axes that have no natural orientation: the largest
// world component is made positive, so equal inputs give equal frames.
Vec3 canonical_sign(const Vec3& v) {
  std::size_t largest = 0;
  for (std::size_t c = 1; c < 3; ++c)
    if (std::abs(v[c]) > std::abs(v[largest])) largest = c;
  return v[largest] < 0.0 ? scale(v, -1.0) : v;
}

// The world axis least aligned with `x` (ties prefer z, then y, then x).
Vec3 least_aligned_axis(const Vec3& x) {
  const Vec3 axes[3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  const Vec3* best = &axes[0];
  for (const Vec3& a : axes)
    if (std::abs(dot(a, x)) < std::abs(dot(*best, x))) best = &a;
  return *best;
}

// Completes a unit X' and a normal guess into a right-handed frame.
void complete_axes(SectionFrame& frame, const Vec3& normal_guess) {
  frame.z_axis =
      normalized(add_scaled(normal_guess, frame.x_axis, -dot(normal_guess, frame.x_axis)));
  frame.y_axis = cross(frame.z_axis, frame.x_axis);
}

// The best-fit plane constrained to contain the chord line (through O' along
// X'): Y' is the direction of largest spread of the points once their X'
// components are removed, Z' = X' x Y'. For a planar section this is its
// plane; constraining it keeps S0 and Sm-1 exactly on y = 0.
void fit_plane_through_chord(SectionFrame& frame, const std::vector<Vec3>& points) {
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Vec3 d = sub(p, frame.origin);
    const Vec3 q = add_scaled(d, frame.x_axis, -dot(d, frame.x_axis));
    const Eigen::Vector3d v(q[0], q[1], q[2]);
    moments += v * v.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moments);
  const Eigen::Vector3d spread = solver.eigenvectors().col(2);
  const Vec3 y{spread(0), spread(1), spread(2)};
  frame.y_axis = normalized(add_scaled(y, frame.x_axis, -dot(y, frame.x_axis)));
  frame.z_axis = cross(frame.x_axis, frame.y_axis);
}

// The plane containing the line along X' and the world axis least aligned with it.
void choose_plane_for_line(SectionFrame& frame) {
  frame.z_axis = normalized(cross(frame.x_axis, least_aligned_axis(frame.x_axis)));
  frame.y_axis = cross(frame.z_axis, frame.x_axis);
}

// Twice the signed area between the profile and its chord in the (X', Y')
// plane, as the integral of y dx from S0 to Sm-1: positive when it bulges to +Y'.
double bulge_area(const SectionFrame& frame, const std::vector<Vec3>& points) {
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = to_frame(frame, points[i]), b = to_frame(frame, points[i + 1]);
    area += (b[0] - a[0]) * (a[1] + b[1]);
  }
  return area;
}

void orient_towards_bulge(SectionFrame& frame, const std::vector<Vec3>& points, double width) {
  const double area = bulge_area(frame, points);
  bool flip = area < 0.0;
  if (std::abs(area) <= 1e-12 * width * width) {
    // No net bulge (e.g. a symmetric S): the point farthest from the chord decides.
    double farthest = 0.0;
    for (const Vec3& p : points) {
      const double y = to_frame(frame, p)[1];
      if (std::abs(y) > std::abs(farthest)) farthest = y;
    }
    flip = farthest < 0.0;
  }
  if (flip) {
    frame.y_axis = scale(frame.y_axis, -1.0);
    frame.z_axis = scale(frame.z_axis, -1.0);
  }
}

double distance_to_line(const Vec3& p, const Vec3& origin, const Vec3& unit_direction) {
  const Vec3 d = sub(p, origin);
  return norm(add_scaled(d, unit_direction, -dot(d, unit_direction)));
}

// S0 == Sm-1: the repeated closing point is counted once, so that it does not
// pull the centroid and the axes towards itself.
SectionFrame closed_loop_frame(std::vector<Vec3> points, double size) {
  if (points.size() > 1 &&
      curves::distance(points.front(), points.back()) <= frame_degeneracy_tolerance * size)
    points.pop_back();
  const curves::PlaneFit fit = curves::fit_plane(points);
  SectionFrame frame;
  frame.kind = FrameKind::closed_loop;
  frame.origin = fit.centroid;
  frame.x_axis = canonical_sign(fit.axes[2]);
  const bool line_like = std::sqrt(fit.eigenvalues[1] / static_cast<double>(points.size())) <=
                         frame_collinearity_tolerance * size;
  if (line_like) {
    choose_plane_for_line(frame);
  } else {
    complete_axes(frame, canonical_sign(fit.normal));
  }
  return frame;
}

}  // namespace

Vec2 to_frame(const SectionFrame& frame, const Vec3& p) {
  const Vec3 d = sub(p, frame.origin);
  return {dot(d, frame.x_axis), dot(d, frame.y_axis)};
}

Vec3 from_frame(const SectionFrame& frame, const Vec2& q) {
  return add_scaled(add_scaled(frame.origin, frame.x_axis, q[0]), frame.y_axis, q[1]);
}

SectionFrame section_frame(const std::vector<Vec3>& points, bool closed) {
  SectionFrame frame;
  if (points.empty()) return frame;
  const double size = curves::bounding_box_diagonal(points);
  if (size == 0.0) {
    frame.origin = points.front();
    return frame;
  }
  const Vec3 chord = sub(points.back(), points.front());
  const double width = norm(chord);
  if (closed || width <= frame_degeneracy_tolerance * size) return closed_loop_frame(points, size);

  frame.origin = scale(curves::add(points.front(), points.back()), 0.5);
  frame.x_axis = scale(chord, 1.0 / width);
  double off_chord = 0.0;
  for (const Vec3& p : points)
    off_chord = std::max(off_chord, distance_to_line(p, points.front(), frame.x_axis));
  if (off_chord <= frame_collinearity_tolerance * size) {
    frame.kind = FrameKind::collinear;
    choose_plane_for_line(frame);
    return frame;
  }
  frame.kind = FrameKind::regular;
  fit_plane_through_chord(frame, points);
  orient_towards_bulge(frame, points, width);
  return frame;
}

SectionProfile section_profile(const std::vector<Vec3>& points, bool closed) {
  SectionProfile profile;
  profile.frame = section_frame(points, closed);
  profile.points.reserve(points.size());
  for (const Vec3& p : points) {
    profile.points.push_back(to_frame(profile.frame, p));
    profile.height = std::max(profile.height, profile.points.back()[1]);
  }
  if (!points.empty() && profile.frame.kind != FrameKind::closed_loop)
    profile.width = curves::distance(points.front(), points.back());
  return profile;
}

}  // namespace linea::sweep
