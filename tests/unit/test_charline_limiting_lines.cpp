// Several limiting lines: an annulus (a line inside another cuts a hole) and two disjoint areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/character_line.h"
#include "core/charline/feature.h"
#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"
#include "core/fdm/influence.h"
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

LimitingLine limiting_circle(double cx, double cy, double radius) {
  LimitingLine l;
  l.line = circle(cx, cy, radius, 48);
  l.count = 36;
  return l;
}

// An arc of radius r about (cx, cy) at height z, from angle a0 to a1.
TargetLine arc_target(double cx, double cy, double r, double z, double a0, double a1) {
  TargetLine t;
  for (int k = 0; k < 9; ++k) {
    const double a = a0 + (a1 - a0) * k / 8;
    t.target.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a), z});
  }
  t.count = 7;
  return t;
}

TargetLine segment_target(const Vec3& a, const Vec3& b) {
  TargetLine t;
  t.target.points = {a, b};
  t.count = 6;
  return t;
}

AdaptiveOptions plain_solve() {
  AdaptiveOptions options;
  options.max_steps = 0;  // the planned points are the constraints
  return options;
}

// Is node (i, j)'s support box [u_i, u_{i+p+1}] x [v_j, v_{j+q+1}] within
// distance `radius` of (cx, cy) (all four corners)?
bool support_within(const BSplineSurface& s, int i, int j, double cx, double cy, double radius) {
  const double u0 = s.knots_u()[static_cast<std::size_t>(i)];
  const double u1 = s.knots_u()[static_cast<std::size_t>(i + s.degree_u() + 1)];
  const double v0 = s.knots_v()[static_cast<std::size_t>(j)];
  const double v1 = s.knots_v()[static_cast<std::size_t>(j + s.degree_v() + 1)];
  for (double u : {u0, u1})
    for (double v : {v0, v1})
      if (std::hypot(u - cx, v - cy) >= radius) return false;
  return true;
}

// Does node (i, j)'s support box miss the disc of `radius` about (cx, cy)?
bool support_misses(const BSplineSurface& s, int i, int j, double cx, double cy, double radius) {
  const double u0 = s.knots_u()[static_cast<std::size_t>(i)];
  const double u1 = s.knots_u()[static_cast<std::size_t>(i + s.degree_u() + 1)];
  const double v0 = s.knots_v()[static_cast<std::size_t>(j)];
  const double v1 = s.knots_v()[static_cast<std::size_t>(j + s.degree_v() + 1)];
  const double du = std::max({u0 - cx, 0.0, cx - u1});
  const double dv = std::max({v0 - cy, 0.0, cy - v1});
  return std::hypot(du, dv) > radius;
}

void expect_lines_met(const CharacterLineResult& result, const BSplineSurface& original) {
  for (const PlannedLine& line : result.plan.lines) {
    for (const PlannedPoint& p : line.points) {
      EXPECT_LE(curves::distance(result.surface.point(p.u, p.v), p.target), 1e-9) << line.name;
      // A limiting line's points stay on the original surface.
      if (line.limiting) EXPECT_LE(curves::distance(p.target, original.point(p.u, p.v)), 1e-12);
    }
  }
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

TEST(CharlineLimitingLines, AnnulusKeepsTheHoleFixed) {
  const BSplineSurface surface = flat_patch(20, 3);
  CharacterLineFeature feature;
  feature.targets.push_back(arc_target(0.5, 0.5, 0.39, 0.02, -0.5, 0.5));
  feature.limiting = limiting_circle(0.5, 0.5, 0.48);
  feature.extra_limiting.push_back(limiting_circle(0.5, 0.5, 0.3));
  const CharacterLineResult result = apply_character_line(surface, feature, plain_solve(), 0);

  ASSERT_EQ(result.report.lines.size(), 3u);
  EXPECT_EQ(result.report.lines[0].name, "target 0");
  EXPECT_EQ(result.report.lines[1].name, "limiting");
  EXPECT_EQ(result.report.lines[2].name, "limiting 1");
  EXPECT_FALSE(result.report.lines[0].limiting);
  EXPECT_TRUE(result.report.lines[1].limiting);
  EXPECT_TRUE(result.report.lines[2].limiting);
  EXPECT_EQ(result.report.lines[1].position_constraints, 36);
  EXPECT_EQ(result.report.lines[2].position_constraints, 36);
  ASSERT_EQ(result.plan.area.size(), 2u);
  expect_lines_met(result, surface);

  // The inner circle's polygon (48 chords) contains radius 0.3 cos(pi/48).
  const double hole = 0.3 * std::cos(kPi / 48);
  // The same feature without the hole, to show the hole's nodes would move.
  CharacterLineFeature disc = feature;
  disc.extra_limiting.clear();
  const CharacterLineResult without = apply_character_line(surface, disc, plain_solve(), 0);
  int in_hole = 0;
  int moving_without_hole = 0;
  for (int i = 0; i < surface.count_u(); ++i) {
    for (int j = 0; j < surface.count_v(); ++j) {
      const std::size_t k = static_cast<std::size_t>(surface.index(i, j));
      if (!support_within(surface, i, j, 0.5, 0.5, hole)) continue;
      ++in_hole;
      EXPECT_TRUE(result.plan.fixed[k]) << i << ", " << j;
      EXPECT_EQ(result.surface.control_points()[k], surface.control_points()[k]) << i << ", " << j;
      if (!(without.surface.control_points()[k] == surface.control_points()[k]))
        ++moving_without_hole;
    }
  }
  EXPECT_EQ(in_hole, 16);  // nodes 8..11 in u and v
  EXPECT_GE(moving_without_hole, 1);
  // The hole's surface stays flat (only the 16 nodes reach its centre); the target's side of the annulus rises.
  EXPECT_EQ(result.surface.point(0.5, 0.5)[2], 0.0);
  EXPECT_NEAR(result.surface.point(0.89, 0.5)[2], 0.02, 2e-3);
}

TEST(CharlineLimitingLines, TheInfluenceThresholdSamplesOnlyTheAnnulus) {
  const BSplineSurface surface = flat_patch(20, 3);
  namespace fdm = linea::fdm;
  std::vector<fdm::ParamPoint> outer, inner;
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * kPi * k / 48;
    outer.push_back({0.5 + 0.48 * std::cos(a), 0.5 + 0.48 * std::sin(a)});
    inner.push_back({0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a)});
  }
  const fdm::ParamArea annulus{outer, inner};
  // No sample falls in the hole, or outside the outer line.
  const std::vector<fdm::ParamPoint> samples = fdm::sample_area(surface, annulus);
  ASSERT_GT(samples.size(), 100u);
  for (const fdm::ParamPoint& p : samples) {
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.5);
    EXPECT_GE(r, 0.3 * std::cos(kPi / 48) - 1e-12);
    EXPECT_LE(r, 0.48 + 1e-12);
  }
  // The exact test and a small threshold both fix the 16 centre nodes; the
  // threshold fixes more (those barely reaching the annulus), never fewer.
  const std::vector<bool> exact = fdm::fixed_outside_area(surface, annulus);
  const std::vector<bool> thresholded = fdm::fixed_outside_area(surface, annulus, 0.05);
  int exact_fixed = 0, thresholded_fixed = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    exact_fixed += exact[k] ? 1 : 0;
    thresholded_fixed += thresholded[k] ? 1 : 0;
    if (exact[k]) EXPECT_TRUE(thresholded[k]) << k;
  }
  EXPECT_GT(thresholded_fixed, exact_fixed);
  for (int i = 8; i <= 11; ++i)
    for (int j = 8; j <= 11; ++j) EXPECT_TRUE(exact[static_cast<std::size_t>(surface.index(i, j))]);
  // Without the hole the centre nodes are free.
  EXPECT_FALSE(fdm::fixed_outside_area(surface, {outer})[static_cast<std::size_t>(surface.index(9, 9))]);
  // An area's polygons are named by index.
  EXPECT_EQ(error_message([&] { fdm::fixed_outside_area(surface, {outer, {{0.5, 0.5}, {0.6, 0.5}}}); })
                .rfind("area[1]: 2 vertices", 0),
            0u);
  EXPECT_EQ(error_message([&] { fdm::fixed_outside_area(surface, {}); }).rfind("area: ", 0), 0u);
}

TEST(CharlineLimitingLines, TwoDisjointAreasEachWithATarget) {
  const BSplineSurface surface = flat_patch(20, 3);
  CharacterLineFeature feature;
  feature.targets.push_back(segment_target({0.2, 0.5, 0.02}, {0.34, 0.5, 0.02}));
  feature.targets.push_back(segment_target({0.66, 0.5, -0.02}, {0.8, 0.5, -0.02}));
  feature.limiting = limiting_circle(0.27, 0.5, 0.17);
  feature.extra_limiting.push_back(limiting_circle(0.73, 0.5, 0.17));
  const CharacterLineResult result = apply_character_line(surface, feature, plain_solve(), 0);

  ASSERT_EQ(result.report.lines.size(), 4u);
  EXPECT_EQ(result.report.lines[2].name, "limiting");
  EXPECT_EQ(result.report.lines[3].name, "limiting 1");
  expect_lines_met(result, surface);
  // One area goes up, the other down.
  EXPECT_GT(result.surface.point(0.27, 0.5)[2], 0.01);
  EXPECT_LT(result.surface.point(0.73, 0.5)[2], -0.01);
  // Nodes whose support misses both discs do not move, among them some
  // whose support straddles u = 0.5, between the areas.
  int outside = 0;
  int straddling = 0;
  for (int i = 0; i < surface.count_u(); ++i) {
    for (int j = 0; j < surface.count_v(); ++j) {
      if (!support_misses(surface, i, j, 0.27, 0.5, 0.17) ||
          !support_misses(surface, i, j, 0.73, 0.5, 0.17))
        continue;
      const std::size_t k = static_cast<std::size_t>(surface.index(i, j));
      ++outside;
      if (surface.knots_u()[static_cast<std::size_t>(i)] < 0.5 &&
          surface.knots_u()[static_cast<std::size_t>(i + 4)] > 0.5)
        ++straddling;
      EXPECT_TRUE(result.plan.fixed[k]) << i << ", " << j;
      EXPECT_EQ(result.surface.control_points()[k], surface.control_points()[k]) << i << ", " << j;
    }
  }
  EXPECT_GE(outside, 100);
  EXPECT_GE(straddling, 4);
  for (double v : {0.05, 0.95}) EXPECT_EQ(result.surface.point(0.5, v)[2], 0.0);
}

TEST(CharlineLimitingLines, TargetCrossingIntoTheHoleIsRefused) {
  const BSplineSurface surface = flat_patch(20, 3);
  CharacterLineFeature feature;
  feature.targets.push_back(arc_target(0.5, 0.5, 0.39, 0.02, -0.5, 0.5));
  feature.targets.push_back(segment_target({0.15, 0.5, 0.02}, {0.85, 0.5, 0.02}));
  feature.limiting = limiting_circle(0.5, 0.5, 0.48);
  feature.extra_limiting.push_back(limiting_circle(0.5, 0.5, 0.3));
  const std::string message =
      error_message([&] { apply_character_line(surface, feature, plain_solve(), 0); });
  EXPECT_EQ(message.rfind("targets[1].target: ", 0), 0u) << message;
  EXPECT_NE(message.find("outside the limiting lines' area"), std::string::npos) << message;

  // Without the hole the same target is inside.
  feature.extra_limiting.clear();
  EXPECT_NO_THROW(apply_character_line(surface, feature, plain_solve(), 0));
}

TEST(CharlineLimitingLines, AnExtraLimitingLineIsCheckedByName) {
  const BSplineSurface surface = flat_patch(20, 3);
  CharacterLineFeature feature;
  feature.targets.push_back(arc_target(0.5, 0.5, 0.39, 0.02, -0.5, 0.5));
  feature.limiting = limiting_circle(0.5, 0.5, 0.48);
  LimitingLine open = limiting_circle(0.5, 0.5, 0.3);
  open.line.closed = false;
  feature.extra_limiting.push_back(open);
  EXPECT_EQ(error_message([&] { plan_feature(surface, feature); })
                .rfind("extra_limiting[0].line: is not closed", 0),
            0u);
  feature.extra_limiting[0] = limiting_circle(0.5, 0.5, 0.3);
  feature.extra_limiting[0].line.points[3][1] = std::nan("");
  EXPECT_EQ(error_message([&] { plan_feature(surface, feature); })
                .rfind("extra_limiting[0].line: point 3 is not finite", 0),
            0u);
  feature.extra_limiting[0] = limiting_circle(0.5, 0.5, 0.3);
  feature.extra_limiting[0].count = 1;
  EXPECT_EQ(error_message([&] { plan_feature(surface, feature); }).rfind("extra_limiting[0].count: ", 0),
            0u);
}

}  // namespace
