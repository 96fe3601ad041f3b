// The thesis's character-line experiments (SPEC §3.8, §3.9) as assertions: Fig. 10 and knot rescue.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
#include "support/charline_patches.h"

namespace {

using linea::Error;
using linea::Status;
using linea::bspline::BSplineSurface;
using linea::curves::Polyline;
using linea::curves::Vec3;
using namespace linea::charline;
using linea::test::flat_patch;
using linea::test::kPi;

// A closed polygon of `count` vertices on the ellipse with semi-axes (a, b) on z = 0.
Polyline ellipse(double cx, double cy, double a, double b, int count) {
  Polyline line;
  line.closed = true;
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * kPi * k / count;
    line.points.push_back({cx + a * std::cos(t), cy + b * std::sin(t), 0.0});
  }
  return line;
}

// The seed's Fig. 10 case (SPEC §3.8): degree 5, 20 x 20 control points, a
// circular limiting line with 30 constraints and a slanted character line
// with 8, lifted 0.05 above the plate.
const double kRidge = 0.05;
CharacterLineFeature fig10_feature() {
  CharacterLineFeature feature;
  TargetLine target;
  target.target.points = {{0.3, 0.35, kRidge}, {0.7, 0.6, kRidge}};
  target.count = 8;
  feature.targets.push_back(target);
  feature.limiting.line = ellipse(0.5, 0.5, 0.35, 0.35, 30);
  feature.limiting.count = 30;
  return feature;
}

// The largest distance from `samples` + 1 points of the line to the
// surface, each projected from scratch (a coarse grid, then Newton): an
// independent check of the loop's own interval-wise measurement.
double dense_deviation(const BSplineSurface& surface, const PlannedLine& line, int samples) {
  double worst = 0.0;
  for (int s = 0; s <= samples; ++s) {
    const LinePoint lp = point_at_fraction(line.geometry, static_cast<double>(s) / samples);
    worst = std::max(worst, project_point(surface, lp.point).distance);
  }
  return worst;
}

struct ZRange {
  double lo = 0.0;
  double hi = 0.0;
};
ZRange z_range(const BSplineSurface& surface) {
  ZRange z;
  for (int a = 0; a <= 100; ++a) {
    for (int b = 0; b <= 100; ++b) {
      const Vec3 p = surface.point(a / 100.0, b / 100.0);
      z.lo = std::min(z.lo, p[2]);
      z.hi = std::max(z.hi, p[2]);
    }
  }
  return z;
}

// Every constraint point on its target, the limiting line on the original
// surface, the fixed control points untouched, the input unchanged.
void expect_constraints_met(const CharacterLineResult& result) {
  const double diagonal = result.report.diagonal;
  for (const PlannedLine& line : result.plan.lines) {
    for (const PlannedPoint& p : line.points) {
      const Vec3 at = result.surface.point(p.u, p.v);
      EXPECT_LE(linea::curves::distance(at, p.target), 1e-9 * diagonal) << line.name;
      if (p.tangency) {
        const Vec3 n = result.surface.normal(p.u, p.v);
        EXPECT_NEAR(std::abs(linea::curves::dot(n, p.normal)), 1.0, 1e-9) << line.name;
      }
    }
  }
  for (std::size_t k = 0; k < result.plan.fixed.size(); ++k) {
    if (result.plan.fixed[k]) {
      EXPECT_EQ(result.surface.control_points()[k], result.original.control_points()[k]);
    }
  }
}

// Prints the report and the independent checks; returns the dense deviations (relative).
struct Checked {
  double target = 0.0;
  double limiting = 0.0;
  ZRange z;
};
Checked check_and_print(const char* label, const CharacterLineResult& result) {
  Checked c;
  c.target = dense_deviation(result.surface, result.plan.lines[0], 500) / result.report.diagonal;
  c.limiting = dense_deviation(result.surface, result.plan.lines[1], 500) / result.report.diagonal;
  c.z = z_range(result.surface);
  std::printf("%s:\n%s", label, format_report(result.report).c_str());
  std::printf(
      "%s: target %.3e, limiting %.3e (dense re-check %.3e, %.3e), net %d x %d, z in [%.3e, "
      "%.3e], amplification %.2f\n",
      label, result.report.lines[0].relative_deviation, result.report.lines[1].relative_deviation,
      c.target, c.limiting, result.original.count_u(), result.original.count_v(), c.z.lo, c.z.hi,
      result.adaptive.amplification);
  // The loop's measurement is the dense one (a few % of sampling slack).
  EXPECT_LE(c.target, 1.05 * result.report.lines[0].relative_deviation + 1e-12);
  EXPECT_LE(c.limiting, 1.05 * result.report.lines[1].relative_deviation + 1e-12);
  return c;
}

TEST(CharlineThesis, Fig10PlainPositionSolve) {
  // The thesis's own setting: 8 + 30 position constraints, no insertion, no knots.
  const BSplineSurface surface = flat_patch(20, 5);
  AdaptiveOptions plain;
  plain.max_steps = 0;
  plain.samples_per_interval = 32;
  const CharacterLineResult r = apply_character_line(surface, fig10_feature(), plain, 0);
  expect_constraints_met(r);
  const Checked c = check_and_print("Fig. 10, 8 + 30 position constraints, plain solve", r);
  EXPECT_EQ(r.report.lines[0].position_constraints, 8);
  EXPECT_EQ(r.report.lines[1].position_constraints, 30);
  EXPECT_EQ(r.adaptive.reason, StopReason::max_steps);
  // Eight points cannot hold a 0.05 ridge over 0.47: the figure the loop starts from.
  EXPECT_GT(c.target, 3.45e-4);
  EXPECT_LT(r.adaptive.amplification, 2.0);
}

TEST(CharlineThesis, Fig10AdaptivePositionReaches1e5) {
  const BSplineSurface surface = flat_patch(20, 5);
  const std::vector<Vec3> before = surface.control_points();
  AdaptiveOptions options;
  options.epsilon_max = 1e-5;
  options.samples_per_interval = 32;
  const CharacterLineResult r = apply_character_line(surface, fig10_feature(), options, 2);
  expect_constraints_met(r);
  const Checked c = check_and_print("Fig. 10 adaptive, position only, eps 1e-5", r);
  EXPECT_EQ(r.adaptive.reason, StopReason::success) << r.adaptive.message;
  EXPECT_GT(r.report.knots_added, 0);  // the 20 x 20 net alone cannot follow the points
  EXPECT_LT(r.report.lines[0].relative_deviation, 1e-5);
  EXPECT_LT(r.report.lines[1].relative_deviation, 1e-5);
  EXPECT_LT(c.target, 1e-5);
  EXPECT_LT(c.limiting, 3.36e-5);
  // Sane between the lines: no overshoot above the ridge, hardly a dip below the plate.
  EXPECT_GT(c.z.lo, -2e-3);
  EXPECT_LT(c.z.hi, 1.05 * kRidge);
  EXPECT_LE(r.adaptive.amplification, options.max_amplification);
  EXPECT_LT(r.report.gaussian_min, 0.0);  // a ridge on a flat plate: saddles appear
  EXPECT_EQ(surface.control_points(), before);
}

TEST(CharlineThesis, Fig10TangencyOnTheLimitingLine) {
  // The thesis's second run: position + tangency on the limiting line. The
  // loop goes to 1e-7 on every line, below both thesis figures (1e-4 on the
  // target, 1.1e-7 on the limiting line).
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature = fig10_feature();
  feature.limiting.tangency = true;
  AdaptiveOptions options;
  options.epsilon_max = 1e-7;
  options.samples_per_interval = 32;
  const CharacterLineResult r = apply_character_line(surface, feature, options, 2);
  expect_constraints_met(r);
  const Checked c = check_and_print("Fig. 10 adaptive, tangency on the limiting line, eps 1e-7", r);
  EXPECT_EQ(r.adaptive.reason, StopReason::success) << r.adaptive.message;
  EXPECT_EQ(r.report.lines[1].tangency_constraints, r.report.lines[1].position_constraints);
  EXPECT_LT(c.target, 1e-4);
  EXPECT_LT(c.limiting, 1.1e-7);
  EXPECT_GT(c.z.lo, -0.1 * kRidge);
  EXPECT_LT(c.z.hi, 1.05 * kRidge);
  EXPECT_LE(r.adaptive.amplification, options.max_amplification);
}

TEST(CharlineThesis, Fig10TangencyOnBothLines) {
  const BSplineSurface surface = flat_patch(20, 5);
  CharacterLineFeature feature = fig10_feature();
  feature.limiting.tangency = true;
  feature.targets[0].condition = Condition::position_tangency;
  AdaptiveOptions options;
  options.epsilon_max = 1e-7;
  options.samples_per_interval = 32;
  const CharacterLineResult r = apply_character_line(surface, feature, options, 2);
  expect_constraints_met(r);
  const Checked c = check_and_print("Fig. 10 adaptive, tangency on both lines, eps 1e-7", r);
  EXPECT_EQ(r.adaptive.reason, StopReason::success) << r.adaptive.message;
  EXPECT_EQ(r.report.lines[0].tangency_constraints, r.report.lines[0].position_constraints);
  EXPECT_LT(c.target, 1e-4);
  EXPECT_LT(c.limiting, 1.1e-7);
  EXPECT_GT(c.z.lo, -0.1 * kRidge);
  EXPECT_LT(c.z.hi, 1.05 * kRidge);
}

TEST(CharlineThesis, DenserPointsThanTheNetCanFollowAreRefused) {
  // On the 20 x 20 net without knots the loop can meet the lines to 1e-5
  // only by swinging the net far beyond the ridge (the minimum-norm solve
  // of nearly dependent rows); the amplification guard refuses that state.
  const BSplineSurface surface = flat_patch(20, 5);
  AdaptiveOptions options;
  options.epsilon_max = 1e-5;
  options.samples_per_interval = 32;
  const CharacterLineResult guarded = apply_character_line(surface, fig10_feature(), options, 0);
  expect_constraints_met(guarded);
  const Checked c = check_and_print("Fig. 10 on the 20 x 20 net, guarded", guarded);
  EXPECT_EQ(guarded.adaptive.reason, StopReason::no_progress);
  EXPECT_NE(guarded.adaptive.message.find("max_amplification"), std::string::npos)
      << guarded.adaptive.message;
  EXPECT_LE(guarded.adaptive.amplification, options.max_amplification);
  EXPECT_LT(c.z.hi, 1.05 * kRidge);

  options.max_amplification = 0.0;  // the guard off
  const CharacterLineResult wild = apply_character_line(surface, fig10_feature(), options, 0);
  const ZRange z = z_range(wild.surface);
  std::printf("Fig. 10 on the 20 x 20 net, unguarded: %s, target %.3e, z in [%.3e, %.3e], "
              "amplification %.1f\n",
              stop_reason_name(wild.adaptive.reason), wild.report.lines[0].relative_deviation,
              z.lo, z.hi, wild.adaptive.amplification);
  EXPECT_GT(wild.adaptive.amplification, 4.0);
  EXPECT_GT(z.hi - z.lo, 10.0 * kRidge);  // the lines are met, the patch is not a ridge
}

// A long thin limiting line across a coarse net (SPEC §3.9, the thesis's
// elongated-area failure): an ellipse 0.7 long and 0.12 wide on a degree-3
// 10 x 10 net (knot spans 1/7 wide), with a straight character line lifted
// 0.02 along its axis. The strip is narrower than a span, so only 32 control
// points are free: fewer unknowns (96) than the 8 + 30 position constraints
// ask (114).
const double kLift = 0.02;
CharacterLineFeature elongated_feature() {
  CharacterLineFeature feature;
  TargetLine target;
  target.target.points = {{0.25, 0.5, kLift}, {0.75, 0.5, kLift}};
  target.count = 8;
  feature.targets.push_back(target);
  feature.limiting.line = ellipse(0.5, 0.5, 0.35, 0.06, 40);
  feature.limiting.count = 30;
  return feature;
}

// The lowest point of the deformed surface inside the ellipse (x/a)² + (y/b)² < 1.
double lowest_inside_ellipse(const BSplineSurface& surface, double a, double b) {
  double lo = 0.0;
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const double u = i / 200.0, v = j / 200.0;
      const double x = (u - 0.5) / a, y = (v - 0.5) / b;
      if (x * x + y * y < 1.0) lo = std::min(lo, surface.point(u, v)[2]);
    }
  }
  return lo;
}

TEST(CharlineThesis, KnotInsertionRescuesAnElongatedArea) {
  const BSplineSurface surface = flat_patch(10, 3);
  AdaptiveOptions options;
  options.epsilon_max = 1e-4;
  options.samples_per_interval = 32;

  // Without knots the solver refuses the constraints: too few free control points.
  try {
    apply_character_line(surface, elongated_feature(), options, 0);
    ADD_FAILURE() << "the elongated area was solved without knot insertion";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), Status::invalid_argument);
    const std::string what = error.what();
    std::printf("elongated area, no knots: %s\n", what.c_str());
    EXPECT_NE(what.find("over-constrained"), std::string::npos) << what;
    EXPECT_NE(what.find("32 free control points"), std::string::npos) << what;
  }

  // With the fallback the spans across the strip are halved until it is reachable.
  const CharacterLineResult r = apply_character_line(surface, elongated_feature(), options, 3);
  expect_constraints_met(r);
  const Checked c = check_and_print("elongated area, knot insertion, eps 1e-4", r);
  const double inside = lowest_inside_ellipse(r.surface, 0.35, 0.06);
  std::printf("elongated area: lowest point inside the limiting line %.3e\n", inside);
  EXPECT_EQ(r.adaptive.reason, StopReason::success) << r.adaptive.message;
  EXPECT_GT(r.report.knots_added, 0);
  EXPECT_GT(r.report.free_nodes, 32);
  EXPECT_LT(c.target, 1e-4);
  EXPECT_LT(c.limiting, 1e-4);
  EXPECT_LT(c.z.hi, 1.05 * kLift);
  EXPECT_LE(r.adaptive.amplification, options.max_amplification);
  EXPECT_GT(inside, -0.1 * kLift);
}

}  // namespace
