// C API tests of character-line definitions: several targets, sliding, the twist law, the accuracy.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Guard {
  linea_bspline s = nullptr;
  ~Guard() { linea_bspline_release(s); }
};

// A 20 x 20 degree-5 patch flat in z = 0 over [0, 1]², control points at the
// Greville abscissae of the default clamped uniform knots: S(u, v) = (u, v, 0).
linea_bspline flat_patch() {
  const int p = 5, n = 20, spans = n - p;
  auto knot = [&](int k) { return std::clamp(double(k - p) / spans, 0.0, 1.0); };
  std::vector<double> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double gi = 0.0, gj = 0.0;
      for (int a = 1; a <= p; ++a) {
        gi += knot(i + a);
        gj += knot(j + a);
      }
      points.insert(points.end(), {gi / p, gj / p, 0.0});
    }
  }
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(p, p, n, n, nullptr, 0, nullptr, 0, points.data(), nullptr, &s),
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

std::vector<double> control_points(linea_bspline s) {
  int32_t nu = 0, nv = 0;
  EXPECT_EQ(linea_bspline_get_counts(s, nullptr, nullptr, &nu, &nv), LINEA_OK);
  std::vector<double> p(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv) * 3);
  EXPECT_EQ(linea_bspline_control_points(s, p.data(), p.size() / 3), LINEA_OK);
  return p;
}

double squared_change(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]) * (a[k] - b[k]);
  return sum;
}

struct Evaluation {
  double position[3];
  double normal[3];
};

Evaluation evaluate(linea_bspline s, double u, double v) {
  Evaluation e{};
  EXPECT_EQ(linea_bspline_evaluate(s, u, v, e.position, nullptr, nullptr, e.normal, nullptr, nullptr),
            LINEA_OK)
      << linea_last_error_message();
  return e;
}

// The params of one exact solve: no adaptive points, no knots, limiting circle of radius 0.38.
struct Line {
  std::vector<double> limiting = circle(0.5, 0.5, 0.38, 48);
  linea_charline_params params;
  Line(const double* target, size_t count) {
    EXPECT_EQ(linea_charline_params_init(&params), LINEA_OK);
    params.target = target;
    params.target_count = count;
    params.limiting = limiting.data();
    params.limiting_count = limiting.size() / 3;
    params.adaptive_epsilon = 0.0;
    params.knots_auto = 0;
  }
};

linea_charline_report report_with(std::vector<linea_charline_line_report>& lines) {
  linea_charline_report r;
  std::memset(&r, 0, sizeof(r));
  r.struct_size = sizeof(r);
  r.lines = lines.data();
  r.line_capacity = lines.size();
  return r;
}

TEST(CharlineLinesApi, SeveralTargetsAtOnce) {
  Guard g{flat_patch()};
  const double first[] = {0.3, 0.4, 0.04, 0.7, 0.4, 0.04};
  const double second[] = {0.35, 0.62, -0.03, 0.65, 0.62, -0.03};
  const double second_initial[] = {0.35, 0.62, 0.0, 0.65, 0.62, 0.0};  // right under it
  const double third[] = {0.4, 0.25, 0.02, 0.6, 0.25, 0.02};
  linea_charline_target extra[2] = {{second, 2, second_initial, 2}, {third, 2, nullptr, 0}};
  Line line(first, 2);
  line.params.target_points = 5;
  line.params.extra_targets = extra;
  line.params.extra_target_count = 2;
  std::vector<linea_charline_line_report> lines(5);
  lines[4].position_constraints = -7;  // beyond line_count: left alone
  linea_charline_report r = report_with(lines);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_OK)
      << linea_last_error_message();
  EXPECT_EQ(r.line_count, 4);
  EXPECT_EQ(r.lines, lines.data());  // the caller's members are kept
  EXPECT_EQ(r.line_capacity, 5u);
  EXPECT_EQ(lines[4].position_constraints, -7);
  double largest = 0.0;
  int32_t constraints = 0;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(lines[k].position_constraints, 5) << "line " << k;
    EXPECT_EQ(lines[k].tangency_constraints, 0);
    EXPECT_LT(lines[k].relative_deviation, 2e-3);
    largest = std::max(largest, lines[k].relative_deviation);
    constraints += lines[k].position_constraints + lines[k].tangency_constraints;
  }
  EXPECT_EQ(lines[3].position_constraints, line.params.limiting_points);
  EXPECT_EQ(r.target_relative_deviation, largest);
  EXPECT_EQ(r.target_constraints, constraints);
  EXPECT_EQ(r.limiting_relative_deviation, lines[3].relative_deviation);
  // Every line's end points are carried by the one surface: one line up, one down.
  for (const double* t : {first, second, third}) {
    for (int end = 0; end < 2; ++end) {
      const double* p = t + 3 * end;
      EXPECT_NEAR(evaluate(g.s, p[0], p[1]).position[2], p[2], 1e-9);
    }
  }
}

TEST(CharlineLinesApi, TooSmallLineBufferChangesNothing) {
  Guard g{flat_patch()};
  const std::vector<double> before = control_points(g.s);
  const double first[] = {0.3, 0.4, 0.04, 0.7, 0.4, 0.04};
  const double second[] = {0.35, 0.62, -0.03, 0.65, 0.62, -0.03};
  linea_charline_target extra[1] = {{second, 2, nullptr, 0}};
  Line line(first, 2);
  line.params.extra_targets = extra;
  line.params.extra_target_count = 1;
  std::vector<linea_charline_line_report> lines(2);
  linea_charline_report r = report_with(lines);
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_ERROR_BUFFER_TOO_SMALL);
  EXPECT_NE(std::string(linea_last_error_message()).find("report.line_capacity: 3 lines"),
            std::string::npos)
      << linea_last_error_message();
  EXPECT_EQ(r.line_count, 0);
  EXPECT_EQ(control_points(g.s), before);
  // The core's messages name the host's fields.
  const double outside[] = {0.35, 0.62, -0.03, 0.98, 0.62, -0.03};
  extra[0].points = outside;
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &line.params, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  const std::string message = linea_last_error_message();
  EXPECT_EQ(message.rfind("params.extra_targets[0].points: ", 0), 0u) << message;
  EXPECT_NE(message.find("outside"), std::string::npos) << message;
  EXPECT_EQ(control_points(g.s), before);
}

TEST(CharlineLinesApi, OlderStructSizesAreAccepted) {
  Guard g{flat_patch()};
  const double first[] = {0.3, 0.4, 0.04, 0.7, 0.4, 0.04};
  Line line(first, 2);
  // The first header's params ended with knots_auto: what follows is not read.
  line.params.struct_size = offsetof(linea_charline_params, knots_auto) + sizeof(int32_t);
  line.params.extra_target_count = 5;  // with extra_targets NULL: refused if it were read
  line.params.twist_start = 1000.0;
  // The first header's report ended with stop_reason (80 bytes with the padding).
  linea_charline_report r;
  std::memset(&r, 0, sizeof(r));
  r.struct_size = offsetof(linea_charline_report, lines);
  r.line_capacity = 99;  // not read, not written
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_OK)
      << linea_last_error_message();
  EXPECT_EQ(r.struct_size, offsetof(linea_charline_report, lines));
  EXPECT_GT(r.target_constraints, 0);
  EXPECT_EQ(r.line_capacity, 99u);
  EXPECT_EQ(r.lines, nullptr);
  line.params.struct_size -= 1;
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.struct_size"), std::string::npos);
}

TEST(CharlineLinesApi, SlidingPointsDeformLess) {
  // The initial line is offset from the target's foot: a fixed run drags those
  // surface points sideways onto the target, a sliding one lets the surface
  // pass through the target wherever it can.
  const double target[] = {0.35, 0.45, 0.03, 0.65, 0.55, 0.03};
  const double initial[] = {0.38, 0.41, 0.0, 0.68, 0.51, 0.0};
  Guard fixed{flat_patch()}, sliding{flat_patch()};
  const std::vector<double> before = control_points(fixed.s);
  Line line(target, 2);
  line.params.target_points = 6;
  line.params.initial = initial;
  line.params.initial_count = 2;
  ASSERT_EQ(linea_bspline_apply_character_line(fixed.s, &line.params, nullptr), LINEA_OK)
      << linea_last_error_message();
  line.params.sliding = 1;
  std::vector<linea_charline_line_report> lines(2);
  linea_charline_report r = report_with(lines);
  ASSERT_EQ(linea_bspline_apply_character_line(sliding.s, &line.params, &r), LINEA_OK)
      << linea_last_error_message();
  // The target points lie on the sliding result: the sliding planes had the
  // flat patch's normal z, so the surface only moved in z and the target
  // (x, y, z) is on it iff S(x, y) has that height.
  for (int k = 0; k < 6; ++k) {
    const double t = k / 5.0;
    const double x = 0.35 + 0.3 * t, y = 0.45 + 0.1 * t;
    const Evaluation e = evaluate(sliding.s, x, y);
    EXPECT_NEAR(e.position[0], x, 1e-12);
    EXPECT_NEAR(e.position[2], 0.03, 1e-8) << "point " << k;
    // The fixed run put its surface points at the initial line's (u, v) there instead.
    const Evaluation f = evaluate(fixed.s, 0.38 + 0.3 * t, 0.41 + 0.1 * t);
    EXPECT_NEAR(f.position[0], x, 1e-9);
    EXPECT_NEAR(f.position[2], 0.03, 1e-9);
  }
  EXPECT_EQ(lines[0].position_constraints, 6);
  EXPECT_LT(r.target_relative_deviation, 5e-3);
  EXPECT_LT(squared_change(before, control_points(sliding.s)),
            0.8 * squared_change(before, control_points(fixed.s)));
}

TEST(CharlineLinesApi, TwistTurnsTheTangentPlane) {
  Guard g{flat_patch()};
  const double target[] = {0.3, 0.35, 0.05, 0.7, 0.6, 0.05};
  Line line(target, 2);
  line.params.tangency = LINEA_CHARLINE_TANGENCY_TARGET;
  line.params.twist_start = 0.0;
  line.params.twist_end = 20.0;
  std::vector<linea_charline_line_report> lines(2);
  linea_charline_report r = report_with(lines);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_OK)
      << linea_last_error_message();
  EXPECT_EQ(lines[0].tangency_constraints, line.params.target_points);
  // The default 8 points, uniform in arc length: point k at fraction k / 7,
  // over (x, y) = (u, v) of the flat patch.
  const double length = std::hypot(0.4, 0.25);
  const double tx = 0.4 / length, ty = 0.25 / length;
  for (int k = 0; k < 8; ++k) {
    const double f = k / 7.0;
    const Evaluation e = evaluate(g.s, 0.3 + 0.4 * f, 0.35 + 0.25 * f);
    const double angle = std::acos(std::clamp(e.normal[2], -1.0, 1.0)) * 180.0 / M_PI;
    EXPECT_NEAR(angle, 20.0 * f, 1e-5) << "point " << k;
    // About the tangent, leaning towards tangent x z = (ty, -tx, 0).
    EXPECT_NEAR(e.normal[0] * tx + e.normal[1] * ty, 0.0, 1e-9);
    EXPECT_NEAR(e.normal[0] * ty - e.normal[1] * tx, std::sin(20.0 * f * M_PI / 180.0), 1e-7);
  }
}

TEST(CharlineLinesApi, AccuracyGivesTheCount) {
  // An arc of radius 0.25 about (0.5, 0.3) over a third of a half turn, 5 cm up.
  std::vector<double> arc;
  for (int k = 0; k < 90; ++k) {
    const double a = M_PI * (0.35 + 0.3 * k / 89.0);
    arc.insert(arc.end(), {0.5 + 0.25 * std::cos(a), 0.3 + 0.25 * std::sin(a), 0.03});
  }
  std::vector<int32_t> counts;
  for (double accuracy : {1e-3, 1e-4}) {
    Guard g{flat_patch()};
    Line line(arc.data(), arc.size() / 3);
    line.params.target_accuracy = accuracy;
    line.params.target_points = 2;  // not used with an accuracy
    std::vector<linea_charline_line_report> lines(2);
    linea_charline_report r = report_with(lines);
    ASSERT_EQ(linea_bspline_apply_character_line(g.s, &line.params, &r), LINEA_OK)
        << linea_last_error_message();
    counts.push_back(lines[0].position_constraints);
  }
  EXPECT_GT(counts[0], 2);
  EXPECT_GT(counts[1], counts[0]);
}

}  // namespace
