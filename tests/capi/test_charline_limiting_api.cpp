// C API tests of several limiting lines: an annulus, two disjoint areas, older structs, a subdivision surface.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

constexpr int kDegree = 3;
constexpr int kCount = 20;

struct Guard {
  linea_bspline s = nullptr;
  ~Guard() { linea_bspline_release(s); }
};

double knot(int k) { return std::clamp(double(k - kDegree) / (kCount - kDegree), 0.0, 1.0); }

// A 20 x 20 degree-3 patch flat in z = 0 over [0, 1]², control points at the
// Greville abscissae of the default clamped uniform knots: S(u, v) = (u, v, 0).
linea_bspline flat_patch() {
  std::vector<double> points;
  for (int i = 0; i < kCount; ++i) {
    for (int j = 0; j < kCount; ++j) {
      double gi = 0.0, gj = 0.0;
      for (int a = 1; a <= kDegree; ++a) {
        gi += knot(i + a);
        gj += knot(j + a);
      }
      points.insert(points.end(), {gi / kDegree, gj / kDegree, 0.0});
    }
  }
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(kDegree, kDegree, kCount, kCount, nullptr, 0, nullptr, 0,
                                 points.data(), nullptr, &s),
            LINEA_OK)
      << linea_last_error_message();
  return s;
}

// A circle of radius r about (cx, cy) in z = 0, closed by repeating the first point.
std::vector<double> circle(double cx, double cy, double r, int n) {
  std::vector<double> points;
  for (int k = 0; k <= n; ++k) {
    const double t = 2.0 * M_PI * (k % n) / n;
    points.insert(points.end(), {cx + r * std::cos(t), cy + r * std::sin(t), 0.0});
  }
  return points;
}

// An arc of radius r about (0.5, 0.5) at height z, as an open polyline.
std::vector<double> arc(double r, double z, double a0, double a1, int n) {
  std::vector<double> points;
  for (int k = 0; k < n; ++k) {
    const double t = a0 + (a1 - a0) * k / (n - 1);
    points.insert(points.end(), {0.5 + r * std::cos(t), 0.5 + r * std::sin(t), z});
  }
  return points;
}

std::vector<double> control_points(linea_bspline s) {
  int32_t nu = 0, nv = 0;
  EXPECT_EQ(linea_bspline_get_counts(s, nullptr, nullptr, &nu, &nv), LINEA_OK);
  std::vector<double> p(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv) * 3);
  EXPECT_EQ(linea_bspline_control_points(s, p.data(), p.size() / 3), LINEA_OK);
  return p;
}

double height(linea_bspline s, double u, double v) {
  double p[3] = {0, 0, 0};
  EXPECT_EQ(linea_bspline_evaluate(s, u, v, p, nullptr, nullptr, nullptr, nullptr, nullptr), LINEA_OK)
      << linea_last_error_message();
  return p[2];
}

// Node (i, j)'s support box lies within `radius` of (0.5, 0.5).
bool support_in_hole(int i, int j, double radius) {
  for (double u : {knot(i), knot(i + kDegree + 1)})
    for (double v : {knot(j), knot(j + kDegree + 1)})
      if (std::hypot(u - 0.5, v - 0.5) >= radius) return false;
  return true;
}

struct Annulus {
  std::vector<double> target = arc(0.39, 0.02, -0.5, 0.5, 9);
  std::vector<double> outer = circle(0.5, 0.5, 0.48, 48);
  std::vector<double> inner = circle(0.5, 0.5, 0.3, 48);
  linea_charline_limiting hole[1] = {{inner.data(), inner.size() / 3}};
  linea_charline_params params() const {
    linea_charline_params p;
    EXPECT_EQ(linea_charline_params_init(&p), LINEA_OK);
    p.target = target.data();
    p.target_count = target.size() / 3;
    p.limiting = outer.data();
    p.limiting_count = outer.size() / 3;
    p.extra_limiting = hole;
    p.extra_limiting_count = 1;
    p.knots_auto = 0;
    return p;
  }
};

linea_charline_report report_with(linea_charline_line_report* lines, std::size_t capacity) {
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  report.lines = lines;
  report.line_capacity = capacity;
  return report;
}

TEST(CharlineLimitingApi, InitLeavesNoExtraLimitingLines) {
  linea_charline_params p;
  std::memset(&p, 0x5a, sizeof(p));
  ASSERT_EQ(linea_charline_params_init(&p), LINEA_OK);
  EXPECT_EQ(p.extra_limiting, nullptr);
  EXPECT_EQ(p.extra_limiting_count, 0u);
}

TEST(CharlineLimitingApi, AnnulusMeetsTheTargetAndKeepsTheHole) {
  Guard g{flat_patch()};
  const std::vector<double> before = control_points(g.s);
  const Annulus a;
  const linea_charline_params p = a.params();
  linea_charline_line_report lines[3] = {};
  linea_charline_report report = report_with(lines, 3);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();

  EXPECT_EQ(report.stop_reason, LINEA_CHARLINE_STOP_SUCCESS);
  ASSERT_EQ(report.line_count, 3);
  EXPECT_LE(report.target_relative_deviation, 1e-4);
  EXPECT_LE(report.limiting_relative_deviation, 1e-4);
  for (const linea_charline_line_report& line : lines) EXPECT_LE(line.relative_deviation, 1e-4);
  // Both limiting lines carry their constraints (30 each, the adaptive ones besides).
  EXPECT_GE(lines[1].position_constraints, 30);
  EXPECT_GE(lines[2].position_constraints, 30);
  EXPECT_EQ(report.limiting_constraints, lines[1].position_constraints + lines[2].position_constraints);

  // The hole: control points whose support lies inside the inner circle stay.
  const std::vector<double> after = control_points(g.s);
  ASSERT_EQ(after.size(), before.size());
  int in_hole = 0;
  for (int i = 0; i < kCount; ++i) {
    for (int j = 0; j < kCount; ++j) {
      if (!support_in_hole(i, j, 0.3 * std::cos(M_PI / 48))) continue;
      ++in_hole;
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 3 * static_cast<std::size_t>(i * kCount + j) + static_cast<std::size_t>(c);
        EXPECT_EQ(after[k], before[k]) << i << ", " << j;
      }
    }
  }
  EXPECT_EQ(in_hole, 16);  // nodes 8..11 in u and v: alone they reach the centre
  EXPECT_EQ(height(g.s, 0.5, 0.5), 0.0);
  // On both limiting lines the surface stays at z = 0; on the target it rose.
  for (int k = 0; k < 24; ++k) {
    const double t = 2.0 * M_PI * k / 24;
    for (double r : {0.3, 0.48}) EXPECT_NEAR(height(g.s, 0.5 + r * std::cos(t), 0.5 + r * std::sin(t)), 0.0, 1e-4 * std::sqrt(2.0));
  }
  EXPECT_NEAR(height(g.s, 0.89, 0.5), 0.02, 1e-4 * std::sqrt(2.0));
}

TEST(CharlineLimitingApi, TwoDisjointAreasTwoTargets) {
  Guard g{flat_patch()};
  const double left[] = {0.2, 0.5, 0.02, 0.34, 0.5, 0.02};
  const double right[] = {0.66, 0.5, -0.02, 0.8, 0.5, -0.02};
  const std::vector<double> area_left = circle(0.27, 0.5, 0.17, 40);
  const std::vector<double> area_right = circle(0.73, 0.5, 0.17, 40);
  const linea_charline_target extra[] = {{right, 2, nullptr, 0}};
  const linea_charline_limiting limiting[] = {{area_right.data(), area_right.size() / 3}};
  linea_charline_params p;
  ASSERT_EQ(linea_charline_params_init(&p), LINEA_OK);
  p.target = left;
  p.target_count = 2;
  p.extra_targets = extra;
  p.extra_target_count = 1;
  p.limiting = area_left.data();
  p.limiting_count = area_left.size() / 3;
  p.extra_limiting = limiting;
  p.extra_limiting_count = 1;
  p.target_points = 6;
  p.knots_auto = 0;
  linea_charline_line_report lines[4] = {};
  linea_charline_report report = report_with(lines, 4);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(report.line_count, 4);
  // Small areas on a coarse net: within 1e-3 of the net's diagonal everywhere.
  for (const linea_charline_line_report& line : lines) EXPECT_LE(line.relative_deviation, 1e-3);
  EXPECT_GE(lines[2].position_constraints, 30);
  EXPECT_GE(lines[3].position_constraints, 30);
  EXPECT_NEAR(height(g.s, 0.27, 0.5), 0.02, 2e-4);
  EXPECT_NEAR(height(g.s, 0.73, 0.5), -0.02, 2e-4);
  // Far from both discs nothing moved.
  for (double v : {0.05, 0.95}) EXPECT_EQ(height(g.s, 0.5, v), 0.0);
}

TEST(CharlineLimitingApi, TargetInTheHoleIsRefusedAndNothingChanges) {
  Guard g{flat_patch()};
  const std::vector<double> before = control_points(g.s);
  const Annulus a;
  linea_charline_params p = a.params();
  const double across[] = {0.15, 0.5, 0.02, 0.85, 0.5, 0.02};
  const linea_charline_target extra[] = {{across, 2, nullptr, 0}};
  p.extra_targets = extra;
  p.extra_target_count = 1;
  linea_charline_report report = report_with(nullptr, 0);
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &p, &report), LINEA_ERROR_INVALID_ARGUMENT);
  const std::string message = linea_last_error_message();
  EXPECT_NE(message.find("params.extra_targets[0].points"), std::string::npos) << message;
  EXPECT_NE(message.find("outside the limiting lines' area"), std::string::npos) << message;
  EXPECT_EQ(control_points(g.s), before);
}

TEST(CharlineLimitingApi, AnOlderStructHasOneLimitingLine) {
  Guard g{flat_patch()};
  const Annulus a;
  linea_charline_params p = a.params();
  // A header without extra_limiting: whatever lies beyond the struct is not read.
  p.struct_size = offsetof(linea_charline_params, extra_limiting);
  p.extra_limiting = reinterpret_cast<const linea_charline_limiting*>(alignof(linea_charline_limiting));
  p.extra_limiting_count = 7;
  linea_charline_line_report lines[2] = {};
  linea_charline_report report = report_with(lines, 2);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(report.line_count, 2);
  // Without the hole the centre moves with the target's side of the disc.
  EXPECT_NE(height(g.s, 0.5, 0.5), 0.0);
}

// On a Catmull-Clark limit surface: an annulus about (6, 6) on a 12 x 12 unit grid. The control
// vertices near the centre only reach the limit surface within 2 sqrt(2) of it, inside the hole.
TEST(CharlineLimitingApi, SubdivisionSurfaceAnnulus) {
  using namespace linea::test;
  const TestMesh m = flat_grid(12, 12);
  SurfaceGuard s{create(m)};
  std::vector<double> target;
  for (int k = 0; k < 7; ++k) {
    const double t = -0.5 + k / 6.0;
    target.insert(target.end(), {6 + 4.25 * std::cos(t), 6 + 4.25 * std::sin(t), 0.3});
  }
  std::vector<double> outer, inner;
  for (int k = 0; k <= 48; ++k) {
    const double t = 2.0 * M_PI * (k % 48) / 48;
    outer.insert(outer.end(), {6 + 5.5 * std::cos(t), 6 + 5.5 * std::sin(t), 0.0});
    inner.insert(inner.end(), {6 + 3.0 * std::cos(t), 6 + 3.0 * std::sin(t), 0.0});
  }
  const linea_charline_limiting hole[] = {{inner.data(), inner.size() / 3}};
  linea_charline_params p;
  ASSERT_EQ(linea_charline_params_init(&p), LINEA_OK);
  p.target = target.data();
  p.target_count = target.size() / 3;
  p.limiting = outer.data();
  p.limiting_count = outer.size() / 3;
  p.extra_limiting = hole;
  p.extra_limiting_count = 1;
  size_t nv = 0, nf = 0, nfv = 0;
  ASSERT_EQ(linea_surface_level_counts(s.s, 0, &nv, &nf, &nfv), LINEA_OK);
  std::vector<double> before(3 * nv), after(3 * nv);
  ASSERT_EQ(linea_surface_level_positions(s.s, 0, before.data(), nv), LINEA_OK);
  linea_charline_line_report lines[3] = {};
  linea_charline_report report = report_with(lines, 3);
  ASSERT_EQ(linea_surface_apply_character_line(s.s, &p, &report), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(report.line_count, 3);
  EXPECT_LE(report.target_relative_deviation, 1e-3);
  EXPECT_LE(lines[1].relative_deviation, 1e-3);
  EXPECT_LE(lines[2].relative_deviation, 1e-3);
  EXPECT_GE(lines[2].position_constraints, 30);
  ASSERT_EQ(linea_surface_level_positions(s.s, 0, after.data(), nv), LINEA_OK);
  int centre = 0, moved = 0;
  for (size_t v = 0; v < nv; ++v) {
    const bool changed = after[3 * v] != before[3 * v] || after[3 * v + 1] != before[3 * v + 1] ||
                         after[3 * v + 2] != before[3 * v + 2];
    moved += changed ? 1 : 0;
    if (std::abs(before[3 * v] - 6) <= 0.5 && std::abs(before[3 * v + 1] - 6) <= 0.5) {
      ++centre;
      EXPECT_FALSE(changed) << "vertex " << v << " in the hole moved";
    }
  }
  EXPECT_EQ(centre, 1);
  EXPECT_GT(moved, 5);

  // A target crossing the hole is refused by name, and nothing changes.
  const double across[] = {2.0, 6.0, 0.3, 10.0, 6.0, 0.3};
  p.target = across;
  p.target_count = 2;
  EXPECT_EQ(linea_surface_apply_character_line(s.s, &p, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.target: "), std::string::npos)
      << linea_last_error_message();
  std::vector<double> again(3 * nv);
  ASSERT_EQ(linea_surface_level_positions(s.s, 0, again.data(), nv), LINEA_OK);
  EXPECT_EQ(again, after);
}

}  // namespace
