// A B-spline curve of any degree over a control polygon, and the uniform cubic limit of a point
// strip.
#pragma once

#include <vector>

#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"

namespace linea::curves {

// C(t) = sum_i N_{i,p}(t) P_i over a non-decreasing knot vector of
// n + p + 1 knots (n control points); the domain is [knots[p], knots[n]].
class BSplineCurve {
 public:
  // Clamped uniform knots on [0, 1]: the curve starts at the first control
  // point and ends at the last. Needs degree >= 1 and at least degree + 1
  // control points; throws Error(invalid_argument) otherwise.
  explicit BSplineCurve(std::vector<Vec3> control_points, int degree = 3);
  // Explicit knots (n + p + 1, non-decreasing, a non-empty domain); degree >= 0
  // so that derivative curves of linear curves can be represented.
  BSplineCurve(std::vector<Vec3> control_points, int degree, std::vector<double> knots);

  int degree() const { return degree_; }
  const std::vector<Vec3>& control_points() const { return control_points_; }
  const std::vector<double>& knots() const { return knots_; }
  double domain_start() const { return knots_[degree_]; }
  double domain_end() const { return knots_[control_points_.size()]; }

  // de Boor's algorithm; t is clamped to the domain.
  Vec3 evaluate(double t) const;
  // The `order`-th derivative at t (zero beyond the degree).
  Vec3 derivative(double t, int order = 1) const;
  // The derivative as a curve of degree p - 1 (needs degree >= 1).
  BSplineCurve derivative_curve() const;

  // `samples` >= 2 points at parameters uniform over the domain, ends included.
  Polyline sample(int samples) const;
  // Arc length of that sampling (converges as samples grows).
  double approximate_length(int samples = 256) const;

 private:
  std::size_t find_span(double t) const;

  std::vector<Vec3> control_points_;
  int degree_;
  std::vector<double> knots_;
};

// Clamped uniform knot vector for n control points and degree p on [0, 1].
std::vector<double> clamped_uniform_knots(std::size_t control_point_count, int degree);

// The uniform (unclamped, integer knots) cubic B-spline of `points`: what
// Catmull-Clark converges to across a regular strip of faces. An open sequence
// of n >= 4 points has n - 3 spans (the curve does not reach the end points); a
// closed one (n >= 3) has n spans and wraps. Each span is sampled at
// `samples_per_span` >= 1 uniform parameters; the polyline holds the span
// starts plus, when open, the very end. Throws Error(invalid_argument).
Polyline uniform_cubic_limit_polyline(const std::vector<Vec3>& points, int samples_per_span,
                                      bool closed = false);

// A point of one uniform cubic span with control points p0..p3, t in [0, 1].
Vec3 uniform_cubic_point(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t);

}  // namespace linea::curves
