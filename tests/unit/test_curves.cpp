// Unit tests of linea::curves: polyline arc length and queries, plane fitting, B-spline curves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/curves/bspline_curve.h"
#include "core/curves/polyline.h"
#include "core/error.h"

namespace linea::curves {
namespace {

constexpr double eps = 1e-12;

void expect_near(const Vec3& actual, const Vec3& expected, double tolerance = eps) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

// Three sides of a 2 x 2 square in z = 0: (0,0) -> (2,0) -> (2,2) -> (0,2).
Polyline open_square() {
  return Polyline{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, false};
}

TEST(Polyline, LengthsOpenAndClosed) {
  Polyline square = open_square();
  EXPECT_EQ(square.segment_count(), 3u);
  EXPECT_DOUBLE_EQ(length(square), 6.0);
  EXPECT_EQ(cumulative_lengths(square), (std::vector<double>{0, 2, 4, 6}));
  square.closed = true;
  EXPECT_EQ(square.segment_count(), 4u);
  EXPECT_DOUBLE_EQ(length(square), 8.0);
  EXPECT_EQ(cumulative_lengths(square), (std::vector<double>{0, 2, 4, 6, 8}));
}

TEST(Polyline, LengthOfSampledCircleConvergesToTwoPi) {
  Polyline circle;
  circle.closed = true;
  const int n = 2000;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    circle.points.push_back({std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0.0});
  // A regular n-gon inscribed in the unit circle has perimeter 2 n sin(pi / n).
  EXPECT_NEAR(length(circle), 2 * n * std::sin(pi / n), 1e-9);
  EXPECT_NEAR(length(circle), 2 * pi, 1e-5);
}

TEST(Polyline, DegenerateLengths) {
  EXPECT_DOUBLE_EQ(length(Polyline{}), 0.0);
  EXPECT_TRUE(cumulative_lengths(Polyline{}).empty());
  const Polyline single{{{1, 2, 3}}, true};
  EXPECT_EQ(single.segment_count(), 0u);
  EXPECT_DOUBLE_EQ(length(single), 0.0);
  EXPECT_EQ(cumulative_lengths(single), (std::vector<double>{0}));
  expect_near(point_at_length(single, 5.0), {1, 2, 3});
}

TEST(Polyline, PointAtLength) {
  Polyline square = open_square();
  expect_near(point_at_length(square, 0.0), {0, 0, 0});
  expect_near(point_at_length(square, 1.0), {1, 0, 0});
  expect_near(point_at_length(square, 2.0), {2, 0, 0});
  expect_near(point_at_length(square, 3.0), {2, 1, 0});
  expect_near(point_at_length(square, 5.5), {0.5, 2, 0});
  expect_near(point_at_length(square, 6.0), {0, 2, 0});
  // Open: clamped to the ends.
  expect_near(point_at_length(square, -1.0), {0, 0, 0});
  expect_near(point_at_length(square, 100.0), {0, 2, 0});
  // Closed: wraps, the closing segment (0,2) -> (0,0) included.
  square.closed = true;
  expect_near(point_at_length(square, 7.0), {0, 1, 0});
  expect_near(point_at_length(square, 9.0), {1, 0, 0});
  expect_near(point_at_length(square, -1.0), {0, 1, 0});
  EXPECT_THROW(point_at_length(Polyline{}, 0.0), Error);
}

TEST(Polyline, ClosestPoint) {
  const Polyline square = open_square();
  ClosestPoint c = closest_point(square, {3, 1.5, 1});
  expect_near(c.point, {2, 1.5, 0});
  EXPECT_EQ(c.segment, 1u);
  EXPECT_NEAR(c.segment_parameter, 0.75, eps);
  EXPECT_NEAR(c.arc_length, 3.5, eps);
  EXPECT_NEAR(c.distance, std::sqrt(2.0), eps);
  // Beyond the first point: the end is closest.
  c = closest_point(square, {-1, -1, 0});
  expect_near(c.point, {0, 0, 0});
  EXPECT_NEAR(c.arc_length, 0.0, eps);
  // A closed polyline's closing segment counts.
  Polyline closed = square;
  closed.closed = true;
  c = closest_point(closed, {-0.5, 1, 0});
  expect_near(c.point, {0, 1, 0});
  EXPECT_EQ(c.segment, 3u);
  EXPECT_NEAR(c.arc_length, 7.0, eps);
  EXPECT_NEAR(c.distance, 0.5, eps);
  // One point is its own closest point; none is an error.
  c = closest_point(Polyline{{{1, 1, 1}}, false}, {1, 1, 3});
  EXPECT_NEAR(c.distance, 2.0, eps);
  EXPECT_THROW(closest_point(Polyline{}, {0, 0, 0}), Error);
}

TEST(PointSet, DistinctPointsAndSize) {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 1e-10, 0}, {1, 1, 1}};
  EXPECT_EQ(distinct_point_count(points), 4u);
  EXPECT_EQ(distinct_point_count(points, 1e-9), 3u);
  EXPECT_EQ(distinct_point_count({}), 0u);
  EXPECT_NEAR(bounding_box_diagonal(points), std::sqrt(3.0), eps);
  EXPECT_DOUBLE_EQ(bounding_box_diagonal({}), 0.0);
}

TEST(PlaneFit, PlanarPointsOnATiltedPlane) {
  // Points of z = 0.5 x + 2: the unit normal is (-0.5, 0, 1) / |(-0.5, 0, 1)|.
  std::vector<Vec3> points;
  for (double x : {-1.0, 0.0, 2.0, 3.0})
    for (double y : {0.0, 1.5}) points.push_back({x, y, 0.5 * x + 2});
  const PlaneFit fit = fit_plane(points);
  const Vec3 expected = normalized({-0.5, 0, 1});
  EXPECT_NEAR(std::abs(dot(fit.normal, expected)), 1.0, 1e-12);
  EXPECT_NEAR(fit.max_distance, 0.0, 1e-12);
  expect_near(fit.centroid, {1, 0.75, 2.5});
  EXPECT_TRUE(is_planar(points, 1e-9));
}

TEST(PlaneFit, TetrahedronIsNotPlanar) {
  // Covariance I - J/4: the smallest eigenvalue 1/4 along (1,1,1); the origin
  // lies 0.75 / sqrt(3) from the plane through the centroid.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const PlaneFit fit = fit_plane(points);
  EXPECT_NEAR(std::abs(dot(fit.normal, normalized({1, 1, 1}))), 1.0, 1e-12);
  EXPECT_NEAR(fit.eigenvalues[0], 0.25, 1e-12);
  EXPECT_NEAR(fit.eigenvalues[1], 1.0, 1e-12);
  EXPECT_NEAR(fit.eigenvalues[2], 1.0, 1e-12);
  EXPECT_NEAR(fit.max_distance, 0.75 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(fit.farthest_point, 0u);
  EXPECT_FALSE(is_planar(points, 0.4));
  EXPECT_TRUE(is_planar(points, 0.44));
}

TEST(PlaneFit, DegenerateSetsStayFinite) {
  PlaneFit fit = fit_plane({});
  expect_near(fit.normal, {0, 0, 1});
  fit = fit_plane({{1, 2, 3}, {1, 2, 3}});
  expect_near(fit.centroid, {1, 2, 3});
  expect_near(fit.normal, {0, 0, 1});
  EXPECT_DOUBLE_EQ(fit.max_distance, 0.0);
  // Collinear points: the normal is some unit vector perpendicular to the line.
  fit = fit_plane({{0, 0, 0}, {1, 1, 1}, {3, 3, 3}});
  EXPECT_NEAR(norm(fit.normal), 1.0, 1e-12);
  EXPECT_NEAR(dot(fit.normal, normalized({1, 1, 1})), 0.0, 1e-9);
  EXPECT_NEAR(fit.max_distance, 0.0, 1e-12);
}

// Cox-de Boor recursion, an independent reference for de Boor's algorithm.
double basis(std::size_t i, int p, double t, const std::vector<double>& u) {
  if (p == 0) return u[i] <= t && t < u[i + 1] ? 1.0 : 0.0;
  double value = 0.0;
  if (u[i + p] > u[i]) value += (t - u[i]) / (u[i + p] - u[i]) * basis(i, p - 1, t, u);
  if (u[i + p + 1] > u[i + 1])
    value += (u[i + p + 1] - t) / (u[i + p + 1] - u[i + 1]) * basis(i + 1, p - 1, t, u);
  return value;
}

const std::vector<Vec3> five_points = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {5, 1, 0}, {6, 0, 2}};

TEST(BSplineCurve, ClampedUniformKnots) {
  EXPECT_EQ(clamped_uniform_knots(5, 3), (std::vector<double>{0, 0, 0, 0, 0.5, 1, 1, 1, 1}));
  EXPECT_EQ(clamped_uniform_knots(4, 3), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(clamped_uniform_knots(3, 1), (std::vector<double>{0, 0, 0.5, 1, 1}));
  EXPECT_THROW(clamped_uniform_knots(3, 3), Error);
  EXPECT_THROW(clamped_uniform_knots(3, 0), Error);
}

TEST(BSplineCurve, CubicBezierHandValues) {
  // Four control points with clamped knots: the cubic Bezier curve.
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 1}};
  const BSplineCurve curve(p);
  expect_near(curve.evaluate(0.0), p[0]);
  expect_near(curve.evaluate(1.0), p[3]);
  // (P0 + 3 P1 + 3 P2 + P3) / 8
  expect_near(curve.evaluate(0.5), {2, 1.5, 0.125});
  // C'(0) = 3 (P1 - P0), C'(1) = 3 (P3 - P2), C''(0) = 6 (P0 - 2 P1 + P2)
  expect_near(curve.derivative(0.0), {3, 6, 0});
  expect_near(curve.derivative(1.0), {3, -6, 3});
  expect_near(curve.derivative(0.0, 2), {6, -12, 0});
  expect_near(curve.derivative(0.3, 4), {0, 0, 0});
  // Outside the domain the parameter is clamped.
  expect_near(curve.evaluate(-2.0), p[0]);
}

TEST(BSplineCurve, MatchesCoxDeBoorAndHandValues) {
  const BSplineCurve curve(five_points);
  // Knots 0,0,0,0,.5,1,1,1,1: at t = 0.5 the weights are 1/4, 1/2, 1/4 on P1..P3.
  expect_near(curve.evaluate(0.5), {3, 2.25, 0.5});
  // At t = 0.25: 1/8, 19/32, 1/4, 1/32 on P0..P3.
  expect_near(curve.evaluate(0.25),
              {19.0 / 32 + 0.75 + 5.0 / 32, 19.0 / 16 + 0.75 + 1.0 / 32, 0.25});
  for (double t : {0.0, 0.1, 0.37, 0.5, 0.61, 0.99}) {
    Vec3 reference{0, 0, 0};
    for (std::size_t i = 0; i < five_points.size(); ++i)
      reference = add_scaled(reference, five_points[i], basis(i, 3, t, curve.knots()));
    expect_near(curve.evaluate(t), reference, 1e-12);
  }
  expect_near(curve.evaluate(1.0), five_points.back());
}

TEST(BSplineCurve, DerivativesMatchFiniteDifferences) {
  const BSplineCurve curve(five_points);
  const double h = 1e-6;
  for (double t : {0.1, 0.3, 0.7, 0.9}) {
    const Vec3 difference = scale(sub(curve.evaluate(t + h), curve.evaluate(t - h)), 0.5 / h);
    expect_near(curve.derivative(t), difference, 1e-6);
    const Vec3 second = scale(sub(curve.derivative(t + h), curve.derivative(t - h)), 0.5 / h);
    expect_near(curve.derivative(t, 2), second, 1e-5);
  }
  EXPECT_EQ(curve.derivative_curve().degree(), 2);
  EXPECT_THROW(curve.derivative(0.5, -1), Error);
}

TEST(BSplineCurve, DegreeOneIsThePolyline) {
  const Polyline square = open_square();
  const BSplineCurve curve(square.points, 1);
  EXPECT_EQ(curve.knots(), (std::vector<double>{0, 0, 1.0 / 3, 2.0 / 3, 1, 1}));
  for (std::size_t i = 0; i < square.points.size(); ++i)
    expect_near(curve.evaluate(static_cast<double>(i) / 3), square.points[i]);
  expect_near(curve.evaluate(0.5), {2, 1, 0});
  expect_near(curve.derivative(0.1), {6, 0, 0});
  EXPECT_NEAR(curve.approximate_length(301), 6.0, 1e-12);
}

TEST(BSplineCurve, SamplingGivesArcLength) {
  // Collinear control points with x increasing along the curve: the arc
  // length is exactly the chord's, whatever the (non-uniform) speed.
  const BSplineCurve line({{0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {4, 0, 0}});
  const Polyline samples = line.sample(50);
  EXPECT_EQ(samples.size(), 50u);
  expect_near(samples.points.front(), {0, 0, 0});
  expect_near(samples.points.back(), {4, 0, 0});
  EXPECT_NEAR(line.approximate_length(), 4.0, 1e-12);
  EXPECT_THROW(line.sample(1), Error);
}

TEST(BSplineCurve, RejectsBadInput) {
  EXPECT_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 3), Error);
  EXPECT_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 0), Error);
  EXPECT_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 1, {0, 0, 1}), Error);       // too few knots
  EXPECT_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 1, {0, 1, 0.5, 1}), Error);  // decreasing
  EXPECT_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 1, {0, 1, 1, 1}), Error);    // empty domain
  EXPECT_NO_THROW(BSplineCurve({{0, 0, 0}, {1, 0, 0}}, 1, {0, 0, 1, 1}));
}

TEST(UniformCubicLimit, CollinearEquallySpacedPointsGiveTheLine) {
  std::vector<Vec3> points;
  for (int i = 0; i < 6; ++i) points.push_back({static_cast<double>(i), 0, 0});
  const Polyline limit = uniform_cubic_limit_polyline(points, 4);
  ASSERT_EQ(limit.size(), 3u * 4u + 1u);
  // Equally spaced points reproduce the line x = 1 + s, s in [0, 3] (linear precision).
  for (std::size_t k = 0; k < limit.size(); ++k) expect_near(limit.points[k], {1 + k / 4.0, 0, 0});
}

TEST(UniformCubicLimit, UnequallySpacedCollinearPointsStayOnTheLine) {
  const Vec3 direction = normalized({1, 2, -2});
  std::vector<Vec3> points;
  for (double s : {0.0, 0.3, 1.7, 2.0, 4.5, 5.0}) points.push_back(scale(direction, s));
  const Polyline limit = uniform_cubic_limit_polyline(points, 16);
  for (const Vec3& p : limit.points) {
    const Vec3 off_line = add_scaled(p, direction, -dot(p, direction));
    EXPECT_NEAR(norm(off_line), 0.0, 1e-12);
  }
}

TEST(UniformCubicLimit, SpanValuesAndAgreementWithKnotVector) {
  const Polyline limit = uniform_cubic_limit_polyline(five_points, 2);
  // Span starts (P_i + 4 P_{i+1} + P_{i+2}) / 6; span midpoints
  // (P_i + 23 P_{i+1} + 23 P_{i+2} + P_{i+3}) / 48.
  expect_near(limit.points[0], {(0 + 4 + 3) / 6.0, (0 + 8 + 3) / 6.0, (0 + 0 + 1) / 6.0});
  expect_near(limit.points[1],
              {(0 + 23 + 69 + 5) / 48.0, (0 + 46 + 69 + 1) / 48.0, (0 + 0 + 23 + 0) / 48.0});
  expect_near(limit.points.back(), {(3 + 20 + 6) / 6.0, (3 + 4 + 0) / 6.0, (1 + 0 + 2) / 6.0});
  // The same curve as a BSplineCurve over integer knots 0..8: domain [3, 5].
  const BSplineCurve curve(five_points, 3, {0, 1, 2, 3, 4, 5, 6, 7, 8});
  for (std::size_t k = 0; k < limit.size(); ++k)
    expect_near(limit.points[k], curve.evaluate(3.0 + k / 2.0), 1e-12);
}

TEST(UniformCubicLimit, ClosedLoopWrapsAndIsSymmetric) {
  // The uniform cubic B-spline of a square's corners: span starts at (P0 + 4 P1 + P2) / 6.
  const std::vector<Vec3> square = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const Polyline limit = uniform_cubic_limit_polyline(square, 8, true);
  EXPECT_TRUE(limit.closed);
  ASSERT_EQ(limit.size(), 32u);
  expect_near(limit.points[0], {0, 4.0 / 6.0, 0});
  expect_near(limit.points[8], {-4.0 / 6.0, 0, 0});
  // Four-fold symmetry: rotating by 90 degrees maps sample k to sample k + 8.
  for (std::size_t k = 0; k < 32; ++k) {
    const Vec3& p = limit.points[k];
    expect_near(limit.points[(k + 8) % 32], {-p[1], p[0], 0}, 1e-12);
  }
}

TEST(UniformCubicLimit, RejectsTooFewPoints) {
  EXPECT_THROW(uniform_cubic_limit_polyline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 4), Error);
  EXPECT_THROW(uniform_cubic_limit_polyline({{0, 0, 0}, {1, 0, 0}}, 4, true), Error);
  EXPECT_THROW(uniform_cubic_limit_polyline(five_points, 0), Error);
}

}  // namespace
}  // namespace linea::curves
