// B-spline curve evaluation (de Boor), derivatives, sampling, and uniform cubic limit curves.
#include "core/curves/bspline_curve.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace linea::curves {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::invalid_argument, message);
}

}  // namespace

std::vector<double> clamped_uniform_knots(std::size_t control_point_count, int degree) {
  if (degree < 1) fail("degree: a B-spline curve needs degree >= 1, got " + std::to_string(degree));
  const std::size_t p = static_cast<std::size_t>(degree);
  if (control_point_count < p + 1) {
    fail("control_points: a degree " + std::to_string(degree) + " B-spline needs at least " +
         std::to_string(p + 1) + " control points, got " + std::to_string(control_point_count));
  }
  const std::size_t spans = control_point_count - p;
  std::vector<double> knots(p + 1, 0.0);
  for (std::size_t i = 1; i < spans; ++i) knots.push_back(static_cast<double>(i) / spans);
  knots.insert(knots.end(), p + 1, 1.0);
  return knots;
}

BSplineCurve::BSplineCurve(std::vector<Vec3> control_points, int degree)
    : control_points_(std::move(control_points)), degree_(degree) {
  knots_ = clamped_uniform_knots(control_points_.size(), degree_);
}

BSplineCurve::BSplineCurve(std::vector<Vec3> control_points, int degree, std::vector<double> knots)
    : control_points_(std::move(control_points)), degree_(degree), knots_(std::move(knots)) {
  if (degree_ < 0) fail("degree: must be >= 0, got " + std::to_string(degree_));
  const std::size_t n = control_points_.size(), p = static_cast<std::size_t>(degree_);
  if (n < p + 1) fail("control_points: need at least degree + 1 = " + std::to_string(p + 1));
  if (knots_.size() != n + p + 1) {
    fail("knots: need n + p + 1 = " + std::to_string(n + p + 1) + " knots, got " +
         std::to_string(knots_.size()));
  }
  for (std::size_t i = 1; i < knots_.size(); ++i) {
    if (!(knots_[i] >= knots_[i - 1]))
      fail("knots: must be non-decreasing (knot " + std::to_string(i) + ")");
  }
  if (!(domain_end() > domain_start())) fail("knots: the domain [knots[p], knots[n]] is empty");
}

// The span k with knots[k] <= t < knots[k + 1], p <= k < n; t at the domain end
// uses the last non-empty span so that the end point is reached.
std::size_t BSplineCurve::find_span(double t) const {
  const std::size_t n = control_points_.size(), p = static_cast<std::size_t>(degree_);
  if (t >= knots_[n]) {
    std::size_t k = n - 1;
    while (k > p && knots_[k] == knots_[n]) --k;
    return k;
  }
  const auto it = std::upper_bound(knots_.begin() + p, knots_.begin() + n + 1, t);
  return static_cast<std::size_t>(it - knots_.begin()) - 1;
}

Vec3 BSplineCurve::evaluate(double t) const {
  t = std::clamp(t, domain_start(), domain_end());
  const std::size_t p = static_cast<std::size_t>(degree_);
  const std::size_t k = find_span(t);
  // de Boor: d[j] starts as P_{k-p+j} and is blended p times in place.
  std::vector<Vec3> d(control_points_.begin() + (k - p), control_points_.begin() + (k + 1));
  for (std::size_t r = 1; r <= p; ++r) {
    for (std::size_t j = p; j >= r; --j) {
      const std::size_t i = j + k - p;
      const double denominator = knots_[i + p + 1 - r] - knots_[i];
      const double alpha = denominator > 0.0 ? (t - knots_[i]) / denominator : 0.0;
      d[j] = lerp(d[j - 1], d[j], alpha);
    }
  }
  return d[p];
}

BSplineCurve BSplineCurve::derivative_curve() const {
  if (degree_ < 1) fail("derivative_curve: a degree 0 curve has no derivative curve");
  const std::size_t n = control_points_.size(), p = static_cast<std::size_t>(degree_);
  std::vector<Vec3> points;
  points.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double span = knots_[i + p + 1] - knots_[i + 1];
    // Coincident knots there make that basis function vanish: its coefficient is irrelevant.
    const double factor = span > 0.0 ? static_cast<double>(p) / span : 0.0;
    points.push_back(scale(sub(control_points_[i + 1], control_points_[i]), factor));
  }
  // Dropping the first and last knot gives the n + p - 1 knots of degree p - 1.
  std::vector<double> knots(knots_.begin() + 1, knots_.end() - 1);
  return BSplineCurve(std::move(points), degree_ - 1, std::move(knots));
}

Vec3 BSplineCurve::derivative(double t, int order) const {
  if (order < 0) fail("order: a derivative order must be >= 0, got " + std::to_string(order));
  if (order == 0) return evaluate(t);
  if (order > degree_) return {0.0, 0.0, 0.0};
  BSplineCurve curve = derivative_curve();
  for (int r = 1; r < order; ++r) curve = curve.derivative_curve();
  return curve.evaluate(t);
}

Polyline BSplineCurve::sample(int samples) const {
  if (samples < 2) fail("samples: need at least 2, got " + std::to_string(samples));
  Polyline polyline;
  polyline.points.reserve(static_cast<std::size_t>(samples));
  const double a = domain_start(), b = domain_end();
  for (int i = 0; i < samples; ++i)
    polyline.points.push_back(evaluate(a + (b - a) * i / (samples - 1)));
  return polyline;
}

double BSplineCurve::approximate_length(int samples) const {
  return length(sample(samples));
}

Vec3 uniform_cubic_point(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t) {
  const double s = 1.0 - t, t2 = t * t, t3 = t2 * t;
  const double b0 = s * s * s / 6.0;
  const double b1 = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  const double b2 = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  const double b3 = t3 / 6.0;
  Vec3 point = scale(p0, b0);
  point = add_scaled(point, p1, b1);
  point = add_scaled(point, p2, b2);
  return add_scaled(point, p3, b3);
}

Polyline uniform_cubic_limit_polyline(const std::vector<Vec3>& points, int samples_per_span,
                                      bool closed) {
  if (samples_per_span < 1)
    fail("samples_per_span: need at least 1, got " + std::to_string(samples_per_span));
  const std::size_t n = points.size();
  if (closed ? n < 3 : n < 4) {
    fail(std::string("points: a ") + (closed ? "closed" : "open") +
         " uniform cubic B-spline needs at least " + (closed ? "3" : "4") + " points, got " +
         std::to_string(n));
  }
  const std::size_t spans = closed ? n : n - 3;
  Polyline polyline;
  polyline.closed = closed;
  for (std::size_t span = 0; span < spans; ++span) {
    const Vec3& p0 = points[span];
    const Vec3& p1 = points[(span + 1) % n];
    const Vec3& p2 = points[(span + 2) % n];
    const Vec3& p3 = points[(span + 3) % n];
    for (int s = 0; s < samples_per_span; ++s)
      polyline.points.push_back(
          uniform_cubic_point(p0, p1, p2, p3, static_cast<double>(s) / samples_per_span));
  }
  if (!closed)
    polyline.points.push_back(
        uniform_cubic_point(points[n - 4], points[n - 3], points[n - 2], points[n - 1], 1.0));
  return polyline;
}

}  // namespace linea::curves
