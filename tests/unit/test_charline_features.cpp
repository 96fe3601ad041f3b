// Character-line definition features: several targets, sliding points, the twist law, the accuracy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/character_line.h"
#include "core/charline/distribution.h"
#include "core/charline/feature.h"
#include "core/charline/projection.h"
#include "core/charline/sliding.h"
#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"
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
namespace curves = linea::curves;

TargetLine straight_target(const Vec3& a, const Vec3& b, int count = 8) {
  TargetLine t;
  t.target.points = {a, b};
  t.count = count;
  return t;
}

// An arc of a circle of radius r about (cx, cy) at height z, from angle a0 to a1, as n vertices.
Polyline arc(double cx, double cy, double r, double z, double a0, double a1, int n) {
  Polyline line;
  for (int k = 0; k < n; ++k) {
    const double a = a0 + (a1 - a0) * k / (n - 1);
    line.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z});
  }
  return line;
}

AdaptiveOptions plain_solve() {
  AdaptiveOptions options;
  options.max_steps = 0;  // measure only: the planned points are the constraints
  return options;
}

double squared_change(const BSplineSurface& a, const BSplineSurface& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.control_points().size(); ++k) {
    const double d = curves::distance(a.control_points()[k], b.control_points()[k]);
    sum += d * d;
  }
  return sum;
}

template <class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::invalid_argument) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no linea::Error thrown";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CharlineFeatures, SeveralTargetsAtOnce) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature;
  feature.targets.push_back(straight_target({0.3, 0.4, 0.04}, {0.7, 0.4, 0.04}, 6));
  feature.targets.push_back(straight_target({0.35, 0.62, -0.03}, {0.65, 0.62, -0.03}, 5));
  feature.limiting.line = circle(0.5, 0.5, 0.35, 40);
  const CharacterLineResult result = apply_character_line(surface, feature, plain_solve(), 0);
  ASSERT_EQ(result.plan.lines.size(), 3u);
  ASSERT_EQ(result.report.lines.size(), 3u);
  EXPECT_EQ(result.report.lines[0].name, "target 0");
  EXPECT_EQ(result.report.lines[1].name, "target 1");
  EXPECT_TRUE(result.report.lines[2].limiting);
  EXPECT_EQ(result.report.lines[0].position_constraints, 6);
  EXPECT_EQ(result.report.lines[1].position_constraints, 5);
  // Both lines are carried by the one deformation: one up, one down.
  for (std::size_t line = 0; line < 2; ++line) {
    for (const PlannedPoint& p : result.plan.lines[line].points) {
      EXPECT_LE(curves::distance(result.surface.point(p.u, p.v), p.target), 1e-9);
    }
  }
  // Between the points too, roughly (no adaptive insertion here).
  EXPECT_NEAR(result.surface.point(0.5, 0.4)[2], 0.04, 2e-3);
  EXPECT_NEAR(result.surface.point(0.5, 0.62)[2], -0.03, 2e-3);
}

TEST(CharlineFeatures, SlidingMeetsTheTargetWithFreeParametricPoints) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature;
  TargetLine target = straight_target({0.35, 0.45, 0.03}, {0.65, 0.55, 0.03}, 6);
  // The initial line is offset on the surface: a fixed run must drag these
  // surface points sideways onto the target; a sliding one need not.
  target.initial = Polyline{};
  target.initial->points = {{0.38, 0.41, 0.0}, {0.68, 0.51, 0.0}};
  feature.targets.push_back(target);
  feature.limiting.line = circle(0.5, 0.5, 0.38, 40);

  const SlidingResult fixed = apply_sliding_character_line(surface, feature, plain_solve(), 0);
  EXPECT_EQ(fixed.rounds, 1);  // nothing slides: one solve
  feature.targets[0].sliding = true;
  const SlidingResult sliding = apply_sliding_character_line(surface, feature, plain_solve(), 0);
  EXPECT_TRUE(sliding.settled);
  EXPECT_GT(sliding.rounds, 1);
  const double diagonal = sliding.result.report.diagonal;

  // Every target point lies on the deformed surface (an independent projection) ...
  const PlannedLine& line = sliding.result.plan.lines[0];
  ASSERT_EQ(line.points.size(), 6u);
  for (std::size_t k = 0; k < line.points.size(); ++k) {
    const PlannedPoint& p = line.points[k];
    EXPECT_LE(project_point(sliding.result.surface, p.target).distance, 1e-8 * diagonal);
    // ... but not where the initial line put it: the parametric points slid.
    const PlannedPoint& held = fixed.result.plan.lines[0].points[k];
    EXPECT_GT(std::hypot(p.u - held.u, p.v - held.v), 0.02) << "point " << k;
  }
  // And so does the whole line between the points.
  EXPECT_LT(sliding.result.report.lines[0].relative_deviation, 5e-3);
  // The fixed run meets its own prescription (its (u, v) on the target).
  for (const PlannedPoint& p : fixed.result.plan.lines[0].points) {
    EXPECT_LE(curves::distance(fixed.result.surface.point(p.u, p.v), p.target), 1e-9 * diagonal);
  }
  // Sliding deforms less: the surface only rises, it is not dragged.
  const double moved_fixed = squared_change(surface, fixed.result.surface);
  const double moved_sliding = squared_change(surface, sliding.result.surface);
  std::printf("sliding: %d rounds, gap %.2e; squared control-point change %.3e (fixed %.3e)\n",
              sliding.rounds, sliding.largest_gap / diagonal, moved_sliding, moved_fixed);
  EXPECT_LT(moved_sliding, 0.8 * moved_fixed) << moved_sliding << " vs " << moved_fixed;
  // The limiting line stays on the original surface.
  for (const PlannedPoint& p : sliding.result.plan.lines[1].points) {
    EXPECT_LE(curves::distance(sliding.result.surface.point(p.u, p.v), p.target), 1e-9 * diagonal);
  }
}

TEST(CharlineFeatures, SlidingWithTheAdaptiveLoop) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature;
  TargetLine target = straight_target({0.35, 0.45, 0.03}, {0.65, 0.55, 0.03}, 6);
  target.sliding = true;
  feature.targets.push_back(target);
  feature.limiting.line = circle(0.5, 0.5, 0.38, 40);
  AdaptiveOptions options;
  options.epsilon_max = 1e-4;
  const SlidingResult result = apply_sliding_character_line(surface, feature, options, 2);
  EXPECT_TRUE(result.settled);
  EXPECT_LT(result.result.report.lines[0].relative_deviation, 1e-4);
}

TEST(CharlineFeatures, TwistLawTurnsTheTangentPlane) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature;
  TargetLine target = straight_target({0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}, 8);
  target.condition = Condition::position_tangency;
  const double a0 = 0.0, a1 = 20.0 * kPi / 180.0;
  target.twist_start = a0;
  target.twist_end = a1;
  feature.targets.push_back(target);
  feature.limiting.line = circle(0.5, 0.5, 0.35, 30);
  const CharacterLineResult result = apply_character_line(surface, feature, plain_solve(), 0);
  const PlannedLine& line = result.plan.lines[0];
  ASSERT_EQ(line.points.size(), 8u);
  const Vec3 original_normal{0.0, 0.0, 1.0};  // of the flat patch, and of the untwisted plane
  for (const PlannedPoint& p : line.points) {
    ASSERT_TRUE(p.tangency);
    const Vec3 n = result.surface.normal(p.u, p.v);
    const double expected = a0 + p.fraction * (a1 - a0);
    const double angle = std::acos(std::clamp(curves::dot(n, original_normal), -1.0, 1.0));
    EXPECT_NEAR(angle, expected, 1e-6) << "fraction " << p.fraction;
    // Turned about the line's tangent: the normal stays orthogonal to it, and
    // leans towards tangent x original normal by the angle.
    EXPECT_NEAR(curves::dot(n, p.tangent), 0.0, 1e-9);
    const Vec3 side = curves::cross(p.tangent, original_normal);
    EXPECT_NEAR(curves::dot(n, side), std::sin(expected), 1e-6);
    EXPECT_LE(curves::distance(result.surface.point(p.u, p.v), p.target), 1e-9);
  }
  // A constant twist of the same sign everywhere, the other way.
  feature.targets[0].twist_start = feature.targets[0].twist_end = -10.0 * kPi / 180.0;
  const CharacterLineResult turned = apply_character_line(surface, feature, plain_solve(), 0);
  for (const PlannedPoint& p : turned.plan.lines[0].points) {
    const Vec3 n = turned.surface.normal(p.u, p.v);
    EXPECT_NEAR(curves::dot(n, curves::cross(p.tangent, original_normal)),
                std::sin(-10.0 * kPi / 180.0), 1e-6);
  }
}

// The largest distance of the target between two fractions to their chord, densely sampled.
double sampled_chord_deviation(const Polyline& line, double a, double b) {
  const Vec3 pa = point_at_fraction(line, a).point, pb = point_at_fraction(line, b).point;
  const Vec3 ab = curves::sub(pb, pa);
  double worst = 0.0;
  for (int s = 0; s <= 400; ++s) {
    const Vec3 q = point_at_fraction(line, a + (b - a) * s / 400.0).point;
    const double t = std::clamp(curves::dot(curves::sub(q, pa), ab) / curves::dot(ab, ab), 0.0, 1.0);
    worst = std::max(worst, curves::distance(q, curves::add_scaled(pa, ab, t)));
  }
  return worst;
}

TEST(CharlineFeatures, AccuracyGivesTheCount) {
  const BSplineSurface surface = flat_patch(20, 5);
  const double diagonal = curves::bounding_box_diagonal(surface.control_points());
  CharacterLineFeature feature;
  TargetLine target;
  target.target = arc(0.5, 0.3, 0.25, 0.03, 0.35 * kPi, 0.65 * kPi, 90);
  target.count = 3;  // ignored once an accuracy is given
  feature.targets.push_back(target);
  feature.limiting.line = circle(0.5, 0.5, 0.4, 40);
  std::vector<std::size_t> counts;
  for (DistributionLaw law : {DistributionLaw::arc_length, DistributionLaw::curvature,
                              DistributionLaw::parameter}) {
    for (double accuracy : {1e-3, 1e-4, 1e-5}) {
      feature.targets[0].accuracy = accuracy;
      feature.targets[0].law = law;
      const FeaturePlan plan = plan_feature(surface, feature);
      const std::vector<PlannedPoint>& points = plan.lines[0].points;
      EXPECT_EQ(points.front().fraction, 0.0);
      EXPECT_EQ(points.back().fraction, 1.0);
      for (std::size_t k = 1; k < points.size(); ++k) {
        ASSERT_LT(points[k - 1].fraction, points[k].fraction);
        EXPECT_LE(sampled_chord_deviation(target.target, points[k - 1].fraction, points[k].fraction),
                  accuracy * diagonal * (1 + 1e-9))
            << "interval " << k << " at accuracy " << accuracy;
      }
      if (law == DistributionLaw::arc_length) counts.push_back(points.size());
    }
  }
  ASSERT_EQ(counts.size(), 3u);
  std::printf("accuracy 1e-3, 1e-4, 1e-5: %zu, %zu, %zu points\n", counts[0], counts[1], counts[2]);
  EXPECT_GT(counts[0], 3u);
  EXPECT_GT(counts[1], counts[0]);
  EXPECT_GT(counts[2], counts[1]);
  // A straight target is exact with its two ends.
  CharacterLineFeature straight;
  straight.targets.push_back(straight_target({0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}));
  straight.targets[0].accuracy = 1e-6;
  straight.limiting.line = circle(0.5, 0.5, 0.35, 30);
  EXPECT_EQ(plan_feature(surface, straight).lines[0].points.size(), 2u);
  // The bisection's own cap.
  const std::string m = error_message(
      [&] { distribute_to_accuracy(target.target, DistributionLaw::arc_length, 1e-9, 10); });
  EXPECT_TRUE(contains(m, "count")) << m;
  EXPECT_TRUE(contains(m, "10")) << m;
}

TEST(CharlineFeatures, ChordDeviationOfAPolyline) {
  Polyline corner;
  corner.points = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}};
  EXPECT_NEAR(chord_deviation(corner, 0.0, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(chord_deviation(corner, 0.0, 0.5), 0.0, 1e-12);  // one straight segment
  EXPECT_NEAR(chord_deviation(corner, 0.25, 0.75), 0.5,
              1e-12);
}

TEST(CharlineFeatures, BadInputNamesTheSetting) {
  const BSplineSurface surface = flat_patch(20, 5);
  const std::vector<Vec3> before = surface.control_points();
  CharacterLineFeature good;
  good.targets.push_back(straight_target({0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}));
  good.limiting.line = circle(0.5, 0.5, 0.35, 30);
  auto refused = [&](const CharacterLineFeature& feature, const std::string& needle) {
    const std::string m = error_message([&] { apply_sliding_character_line(surface, feature); });
    EXPECT_TRUE(contains(m, needle)) << m;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double accuracy : {nan, -1e-3, std::numeric_limits<double>::infinity()}) {
    CharacterLineFeature f = good;
    f.targets[0].accuracy = accuracy;
    refused(f, "targets[0].accuracy");
  }
  {
    CharacterLineFeature f = good;  // a twist needs tangency
    f.targets[0].twist_end = 0.2;
    refused(f, "targets[0].twist_end");
  }
  for (double angle : {nan, 0.5 * kPi, -2.0}) {
    CharacterLineFeature f = good;
    f.targets[0].condition = Condition::position_tangency;
    f.targets[0].twist_start = angle;
    refused(f, "targets[0].twist_start");
  }
  {
    CharacterLineFeature f = good;
    f.targets.push_back(good.targets[0]);
    f.targets[1].slid = {{0.5, 0.5, 0.5}, {0.2, 0.5, 0.5}};
    refused(f, "targets[1].slid");
    f.targets[1].slid = {{0.2, nan, 0.5}};
    refused(f, "targets[1].slid");
  }
  {
    SlidingOptions options;
    options.max_rounds = 0;
    const std::string m = error_message(
        [&] { apply_sliding_character_line(surface, good, AdaptiveOptions{}, 2, options); });
    EXPECT_TRUE(contains(m, "sliding")) << m;
  }
  EXPECT_EQ(surface.control_points(), before);
}

}  // namespace
