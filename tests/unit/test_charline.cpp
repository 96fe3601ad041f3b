// Unit tests of linea::charline: projection, distribution, the character-line feature, adaptivity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/distribution.h"
#include "core/charline/feature.h"
#include "core/charline/projection.h"
#include "core/charline/report.h"
#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"
#include "core/fdm/equilibrium.h"
#include "support/charline_patches.h"

namespace {

using linea::Error;
using linea::Status;
using linea::bspline::BSplineSurface;
using linea::curves::Polyline;
using linea::curves::Vec3;
using namespace linea::charline;
using linea::test::circle;
using linea::test::flat_patch;
using linea::test::kPi;

// The seed's Fig. 10 case (SPEC §3.8).
CharacterLineFeature fig10_feature() {
  CharacterLineFeature feature;
  TargetLine target;
  target.target.points = {{0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}};
  target.count = 8;
  feature.targets.push_back(target);
  feature.limiting.line = circle(0.5, 0.5, 0.35, 30);
  feature.limiting.count = 30;
  return feature;
}

template <class F>
std::string error_message(F&& f, Status expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no linea::Error thrown";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double dist(const Vec3& a, const Vec3& b) {
  return linea::curves::distance(a, b);
}

// Every constraint point on its target, the limiting line on the original
// surface (result.original: the input, knots inserted if the fallback ran),
// the fixed control points untouched.
void expect_constraints_met(const CharacterLineResult& result) {
  const BSplineSurface& original = result.original;
  const double diagonal = result.report.diagonal;
  for (const PlannedLine& line : result.plan.lines) {
    for (const PlannedPoint& p : line.points) {
      const Vec3 at = result.surface.point(p.u, p.v);
      EXPECT_LE(dist(at, p.target), 1e-9 * diagonal) << line.name;
      if (line.limiting) {
        EXPECT_LE(dist(at, original.point(p.u, p.v)), 1e-9 * diagonal);
      }
    }
  }
  for (std::size_t k = 0; k < result.plan.fixed.size(); ++k) {
    if (!result.plan.fixed[k]) continue;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(result.surface.control_points()[k][static_cast<std::size_t>(c)],
                original.control_points()[k][static_cast<std::size_t>(c)]);
    }
  }
}

TEST(CharlineProjection, RoundTrip) {
  const BSplineSurface surface = flat_patch(8, 3, 0.2);
  for (double u : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    for (double v : {0.0, 0.31, 0.62, 0.95}) {
      const SurfaceProjection p = project_point(surface, surface.point(u, v));
      EXPECT_NEAR(p.u, u, 1e-10);
      EXPECT_NEAR(p.v, v, 1e-10);
      EXPECT_LE(p.distance, 1e-12);
    }
  }
  // Off the surface along the normal: still the foot point.
  const Vec3 n = surface.normal(0.4, 0.6);
  const SurfaceProjection p =
      project_point(surface, linea::curves::add_scaled(surface.point(0.4, 0.6), n, 0.01));
  EXPECT_NEAR(p.u, 0.4, 1e-10);
  EXPECT_NEAR(p.v, 0.6, 1e-10);
  EXPECT_NEAR(p.distance, 0.01, 1e-12);
  EXPECT_TRUE(contains(error_message(
                           [&] {
                             project_point(surface, {NAN, 0.0, 0.0});
                           },
                           Status::invalid_argument),
                       "query"));
}

TEST(CharlineDistribution, ArcLengthSpacingIsEqual) {
  Polyline line;
  line.points = {{0, 0, 0}, {0.1, 0, 0}, {1.0, 0, 0}, {1.0, 2.0, 0}};  // uneven vertices
  const std::vector<LinePoint> points = distribute(line, DistributionLaw::arc_length, 7);
  ASSERT_EQ(points.size(), 7u);
  const double step = linea::curves::length(line) / 6.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(points[k].fraction, k / 6.0, 1e-12);
    if (k > 0) {
      // Arc-length steps (along the polyline, corners included) are equal.
      EXPECT_NEAR((points[k].fraction - points[k - 1].fraction) * 3.0, step, 1e-12);
    }
  }
  EXPECT_EQ(points.back().point, line.points.back());
  // The parameter law follows the vertices: 4 points land on the 4 vertices.
  const std::vector<LinePoint> by_vertex = distribute(line, DistributionLaw::parameter, 4);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LE(dist(by_vertex[k].point, line.points[k]), 1e-12);
}

TEST(CharlineDistribution, CurvatureLawIsDenserAtACorner) {
  Polyline line;  // an L: 20 segments along x, a 90° corner, 20 along y
  for (int k = 0; k <= 20; ++k) line.points.push_back({k / 20.0, 0.0, 0.0});
  for (int k = 1; k <= 20; ++k) line.points.push_back({1.0, k / 20.0, 0.0});
  const std::vector<LinePoint> points = distribute(line, DistributionLaw::curvature, 21);
  const std::vector<LinePoint> uniform = distribute(line, DistributionLaw::arc_length, 21);
  auto spacing = [](const std::vector<LinePoint>& p, std::size_t k) {
    return p[k + 1].fraction - p[k].fraction;
  };
  // The points next to the corner (index 10) are closer than those at the ends.
  EXPECT_LT(spacing(points, 9), 0.5 * spacing(points, 0));
  EXPECT_NEAR(spacing(uniform, 9), spacing(uniform, 0), 1e-12);
  int near_corner = 0, near_corner_uniform = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    near_corner += dist(points[k].point, {1.0, 0.0, 0.0}) < 0.2 ? 1 : 0;
    near_corner_uniform += dist(uniform[k].point, {1.0, 0.0, 0.0}) < 0.2 ? 1 : 0;
  }
  EXPECT_GT(near_corner, near_corner_uniform);
  // Closed: count points, the first not repeated.
  const std::vector<LinePoint> ring =
      distribute(circle(0, 0, 1, 12), DistributionLaw::arc_length, 6);
  ASSERT_EQ(ring.size(), 6u);
  EXPECT_NEAR(ring[5].fraction, 5.0 / 6.0, 1e-12);
  EXPECT_TRUE(contains(error_message([&] { distribute(line, DistributionLaw::arc_length, 1); },
                                     Status::invalid_argument),
                       "count"));
}

// The Fig. 10 figures (SPEC §3.8) are asserted in test_charline_thesis.cpp.

TEST(CharlineFeature, InitialLinePairsByArcLength) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature = fig10_feature();
  const FeaturePlan projected = plan_feature(surface, feature);
  // The initial line right under the target: the same parametric points.
  Polyline initial;
  initial.points = {{0.3, 0.35, 0.0}, {0.7, 0.6, 0.0}};
  feature.targets[0].initial = initial;
  const FeaturePlan paired = plan_feature(surface, feature);
  ASSERT_EQ(paired.lines[0].points.size(), projected.lines[0].points.size());
  for (std::size_t k = 0; k < paired.lines[0].points.size(); ++k) {
    EXPECT_NEAR(paired.lines[0].points[k].u, projected.lines[0].points[k].u, 1e-12);
    EXPECT_NEAR(paired.lines[0].points[k].v, projected.lines[0].points[k].v, 1e-12);
    EXPECT_EQ(paired.lines[0].points[k].target, projected.lines[0].points[k].target);
  }
  // A shifted initial line moves other surface points onto the same target.
  initial.points = {{0.35, 0.4, 0.0}, {0.6, 0.55, 0.0}};
  feature.targets[0].initial = initial;
  const FeaturePlan shifted = plan_feature(surface, feature);
  EXPECT_NEAR(shifted.lines[0].points.front().u, 0.35, 1e-12);
  EXPECT_NEAR(shifted.lines[0].points.back().v, 0.55, 1e-12);
  EXPECT_EQ(shifted.lines[0].points.back().target, (Vec3{0.7, 0.6, 0.05}));
  // The limiting line's points are on the surface: targets are surface points.
  for (const PlannedPoint& p : projected.lines[1].points) {
    EXPECT_EQ(p.target, surface.point(p.u, p.v));
  }
}

TEST(CharlineFeature, TangencyHolds) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature = fig10_feature();
  feature.targets[0].condition = Condition::position_tangency;
  feature.targets[0].relaxation = 0.125;  // first and last point: position only
  feature.limiting.tangency = true;
  AdaptiveOptions options;
  options.max_steps = 0;
  const CharacterLineResult result = apply_character_line(surface, feature, options, 0);
  expect_constraints_met(result);
  const PlannedLine& target = result.plan.lines[0];
  EXPECT_FALSE(target.points.front().tangency);
  EXPECT_FALSE(target.points.back().tangency);
  EXPECT_EQ(result.report.lines[0].tangency_constraints, 6);
  EXPECT_EQ(result.report.lines[1].tangency_constraints, 30);
  for (const PlannedLine& line : result.plan.lines) {
    for (const PlannedPoint& p : line.points) {
      if (!p.tangency) continue;
      const Vec3 n = result.surface.normal(p.u, p.v);
      // The deformed tangent plane is the planned one: it contains the target's tangent.
      EXPECT_NEAR(std::abs(linea::curves::dot(n, p.normal)), 1.0, 1e-9);
      EXPECT_NEAR(linea::curves::dot(n, p.tangent), 0.0, 1e-9);
    }
  }
}

TEST(CharlineAdaptive, StopsWithEachReason) {
  const BSplineSurface surface = flat_patch(20, 5);
  {
    AdaptiveOptions options;  // the default 1e-4 is reachable with the knot fallback
    const CharacterLineResult r = apply_character_line(surface, fig10_feature(), options, 2);
    EXPECT_EQ(r.adaptive.reason, StopReason::success) << r.adaptive.message;
    EXPECT_GT(r.report.knots_added, 0);
    EXPECT_TRUE(contains(r.adaptive.message, "within"));
  }
  {
    AdaptiveOptions options;
    options.epsilon_max = 1e-12;
    options.max_steps = 1;
    options.max_amplification = 0.0;  // let the one step be taken however wild
    const CharacterLineResult r = apply_character_line(surface, fig10_feature(), options, 0);
    EXPECT_EQ(r.adaptive.reason, StopReason::max_steps) << r.adaptive.message;
    EXPECT_EQ(r.adaptive.steps_tried, 1);
    EXPECT_TRUE(contains(r.adaptive.message, "maximum"));
  }
  {
    // A high influence threshold fixes most of the area's control points,
    // so the added constraints soon outnumber the free ones: the solver
    // refuses them and the loop falls back to its best state.
    CharacterLineFeature feature = fig10_feature();
    feature.influence_threshold = 0.05;
    AdaptiveOptions options;
    options.epsilon_max = 1e-9;
    options.max_steps = 200;
    options.min_spacing = 0.0;  // so that it is the solver that refuses
    const CharacterLineResult r = apply_character_line(surface, feature, options, 0);
    EXPECT_EQ(r.adaptive.reason, StopReason::no_progress) << r.adaptive.message;
    EXPECT_TRUE(contains(r.adaptive.message, "no progress"));
    EXPECT_LT(r.adaptive.steps_tried, 200);
    // The refused step was undone: the plan holds exactly the accepted points.
    int points = 0;
    for (const PlannedLine& line : r.plan.lines) points += static_cast<int>(line.points.size());
    EXPECT_EQ(points, 8 + 30 + r.adaptive.constraints_added);
    expect_constraints_met(r);
  }
}

TEST(CharlineFeature, BadInput) {
  const BSplineSurface surface = flat_patch(20, 5);
  const std::vector<Vec3> before = surface.control_points();
  auto message = [&](const CharacterLineFeature& feature) {
    return error_message([&] { apply_character_line(surface, feature); }, Status::invalid_argument);
  };
  {
    CharacterLineFeature f = fig10_feature();
    f.limiting.line.closed = false;
    const std::string m = message(f);
    EXPECT_TRUE(contains(m, "limiting.line")) << m;
    EXPECT_TRUE(contains(m, "not closed")) << m;
  }
  {
    CharacterLineFeature f = fig10_feature();
    f.targets[0].target.points = {{0.3, 0.35, 0.05}, {0.95, 0.6, 0.05}};
    const std::string m = message(f);
    EXPECT_TRUE(contains(m, "targets[0].target")) << m;
    EXPECT_TRUE(contains(m, "outside")) << m;
  }
  {
    CharacterLineFeature f = fig10_feature();
    f.targets[0].target.points = {{0.5, 0.5, 0.05}, {0.5, 0.5, 0.05}, {0.5, 0.5, 0.05}};
    const std::string m = message(f);
    EXPECT_TRUE(contains(m, "targets[0].target")) << m;
    EXPECT_TRUE(contains(m, "zero length")) << m;
  }
  {
    CharacterLineFeature f = fig10_feature();
    f.targets[0].target.points[1][2] = std::numeric_limits<double>::quiet_NaN();
    const std::string m = message(f);
    EXPECT_TRUE(contains(m, "targets[0].target")) << m;
    EXPECT_TRUE(contains(m, "not finite")) << m;
  }
  {
    CharacterLineFeature f = fig10_feature();
    f.limiting.line.points[3][0] = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(contains(message(f), "limiting.line"));
  }
  {
    CharacterLineFeature f = fig10_feature();
    f.targets[0].count = 1;
    EXPECT_TRUE(contains(message(f), "targets[0].count"));
    f = fig10_feature();
    f.targets[0].relaxation = 0.5;
    EXPECT_TRUE(contains(message(f), "targets[0].relaxation"));
    f = fig10_feature();
    f.targets.clear();
    EXPECT_TRUE(contains(message(f), "targets"));
  }
  {
    AdaptiveOptions options;
    options.max_amplification = -1.0;
    const std::string m =
        error_message([&] { apply_character_line(surface, fig10_feature(), options); },
                      Status::invalid_argument);
    EXPECT_TRUE(contains(m, "max_amplification")) << m;
  }
  {
    AdaptiveOptions options;
    options.epsilon_max = -1.0;
    EXPECT_TRUE(
        contains(error_message([&] { apply_character_line(surface, fig10_feature(), options); },
                               Status::invalid_argument),
                 "options"));
  }
  EXPECT_EQ(surface.control_points(), before);
}

}  // namespace
