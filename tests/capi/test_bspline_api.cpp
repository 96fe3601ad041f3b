// C API tests of B-spline surfaces and character lines: creation, evaluation, files, bad input.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Guard {
  linea_bspline s = nullptr;
  ~Guard() { linea_bspline_release(s); }
};

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "linea_test_bspline_api";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  return p;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// S(u, v) = (3u, 2v, uv).
linea_bspline bilinear() {
  const double points[] = {0, 0, 0, 0, 2, 0, 3, 0, 0, 3, 2, 1};
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, points, nullptr, &s), LINEA_OK)
      << linea_last_error_message();
  return s;
}

// Clamped uniform cubic knots for `count` control points on [0, 1].
std::vector<double> cubic_knots(int count) {
  const int p = 3;
  std::vector<double> knots(static_cast<std::size_t>(count + p + 1), 0.0);
  const int spans = count - p;
  for (int k = 0; k < count + p + 1; ++k) {
    const int i = k - p;
    knots[static_cast<std::size_t>(k)] = i <= 0 ? 0.0 : i >= spans ? 1.0 : double(i) / spans;
  }
  return knots;
}

// A count x count degree-3 patch, flat in z = 0 over [0, extent]^2: the
// control points at the Greville abscissae, so (x, y) = extent (u, v).
linea_bspline flat_patch(int count, double extent) {
  const int p = 3;
  const std::vector<double> knots = cubic_knots(count);
  std::vector<double> points;
  for (int i = 0; i < count; ++i) {
    double gi = 0.0;
    for (int a = 1; a <= p; ++a) gi += knots[static_cast<std::size_t>(i + a)];
    gi /= p;
    for (int j = 0; j < count; ++j) {
      double gj = 0.0;
      for (int a = 1; a <= p; ++a) gj += knots[static_cast<std::size_t>(j + a)];
      gj /= p;
      points.insert(points.end(), {extent * gi, extent * gj, 0.0});
    }
  }
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(p, p, count, count, knots.data(), knots.size(), knots.data(),
                                 knots.size(), points.data(), nullptr, &s),
            LINEA_OK)
      << linea_last_error_message();
  return s;
}

std::vector<double> control_points(linea_bspline s) {
  int32_t nu = 0, nv = 0;
  EXPECT_EQ(linea_bspline_get_counts(s, nullptr, nullptr, &nu, &nv), LINEA_OK);
  std::vector<double> points(static_cast<std::size_t>(3 * nu * nv));
  EXPECT_EQ(linea_bspline_control_points(s, points.data(), static_cast<size_t>(nu * nv)), LINEA_OK);
  return points;
}

TEST(BSplineApi, BilinearEvaluation) {
  Guard g{bilinear()};
  int32_t pu = 0, pv = 0, nu = 0, nv = 0;
  ASSERT_EQ(linea_bspline_get_counts(g.s, &pu, &pv, &nu, &nv), LINEA_OK);
  EXPECT_EQ(pu, 1);
  EXPECT_EQ(pv, 1);
  EXPECT_EQ(nu, 2);
  EXPECT_EQ(nv, 2);
  double p[3], du[3], dv[3], n[3], k = 0, h = 0;
  ASSERT_EQ(linea_bspline_evaluate(g.s, 0.5, 0.25, p, du, dv, n, &k, &h), LINEA_OK)
      << linea_last_error_message();
  EXPECT_NEAR(p[0], 1.5, 1e-14);
  EXPECT_NEAR(p[1], 0.5, 1e-14);
  EXPECT_NEAR(p[2], 0.125, 1e-14);
  EXPECT_NEAR(du[0], 3.0, 1e-14);
  EXPECT_NEAR(du[1], 0.0, 1e-14);
  EXPECT_NEAR(du[2], 0.25, 1e-14);
  EXPECT_NEAR(dv[0], 0.0, 1e-14);
  EXPECT_NEAR(dv[1], 2.0, 1e-14);
  EXPECT_NEAR(dv[2], 0.5, 1e-14);
  // du x dv = (-0.5, -1.5, 6), |.|^2 = 38.5.
  const double len = std::sqrt(38.5);
  EXPECT_NEAR(n[0], -0.5 / len, 1e-14);
  EXPECT_NEAR(n[1], -1.5 / len, 1e-14);
  EXPECT_NEAR(n[2], 6.0 / len, 1e-14);
  // L = N = 0, M = 6 / len, EG - F^2 = 38.5, F = 0.125.
  EXPECT_NEAR(k, -36.0 / (38.5 * 38.5), 1e-12);
  EXPECT_NEAR(h, -0.125 * (6.0 / len) / 38.5, 1e-12);
}

TEST(BSplineApi, BicubicEvaluation) {
  // Bezier control values of u^2 in degree 3: 0, 0, 1/3, 1; so S = (u, v, u^2).
  const double z[] = {0.0, 0.0, 1.0 / 3.0, 1.0};
  std::vector<double> points;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) points.insert(points.end(), {i / 3.0, j / 3.0, z[i]});
  Guard g;
  ASSERT_EQ(linea_bspline_create(3, 3, 4, 4, nullptr, 0, nullptr, 0, points.data(), nullptr, &g.s),
            LINEA_OK)
      << linea_last_error_message();
  double p[3], du[3], dv[3], n[3], k = 1, h = 0;
  ASSERT_EQ(linea_bspline_evaluate(g.s, 0.5, 0.5, p, du, dv, n, &k, &h), LINEA_OK);
  EXPECT_NEAR(p[0], 0.5, 1e-14);
  EXPECT_NEAR(p[1], 0.5, 1e-14);
  EXPECT_NEAR(p[2], 0.25, 1e-14);
  EXPECT_NEAR(du[0], 1.0, 1e-13);
  EXPECT_NEAR(du[2], 1.0, 1e-13);
  EXPECT_NEAR(dv[1], 1.0, 1e-13);
  EXPECT_NEAR(dv[2], 0.0, 1e-13);
  EXPECT_NEAR(n[0], -1.0 / std::sqrt(2.0), 1e-13);
  EXPECT_NEAR(n[1], 0.0, 1e-13);
  EXPECT_NEAR(n[2], 1.0 / std::sqrt(2.0), 1e-13);
  EXPECT_NEAR(k, 0.0, 1e-12);
  // L = n . Puu = sqrt 2, E = 2, G = 1: H = G L / (2 E G) = sqrt 2 / 4.
  EXPECT_NEAR(h, std::sqrt(2.0) / 4.0, 1e-12);
  // Position only: the rest may be NULL.
  EXPECT_EQ(linea_bspline_evaluate(g.s, 1.0, 0.0, p, nullptr, nullptr, nullptr, nullptr, nullptr),
            LINEA_OK);
  EXPECT_NEAR(p[2], 1.0, 1e-14);
}

TEST(BSplineApi, FileRoundTripIsBitIdentical) {
  Guard a{flat_patch(6, 2.0)};
  // Make the numbers awkward.
  std::vector<double> pts = control_points(a.s);
  for (std::size_t k = 0; k < pts.size(); ++k) pts[k] += std::sin(0.1 + double(k)) / 3.0;
  Guard b;
  ASSERT_EQ(linea_bspline_create(3, 3, 6, 6, nullptr, 0, nullptr, 0, pts.data(), nullptr, &b.s),
            LINEA_OK);
  const fs::path first = temp_file("round.bspline");
  const fs::path second = temp_file("round2.bspline");
  ASSERT_EQ(linea_bspline_write_file(b.s, first.string().c_str(), 0), LINEA_OK)
      << linea_last_error_message();
  Guard c;
  ASSERT_EQ(linea_bspline_create_from_file(first.string().c_str(), &c.s), LINEA_OK)
      << linea_last_error_message();
  const std::vector<double> back = control_points(c.s);
  ASSERT_EQ(back.size(), pts.size());
  EXPECT_EQ(std::memcmp(back.data(), pts.data(), pts.size() * sizeof(double)), 0);
  ASSERT_EQ(linea_bspline_write_file(c.s, second.string().c_str(), 0), LINEA_OK);
  EXPECT_EQ(read_all(first), read_all(second));
}

TEST(BSplineApi, IgesFileHasAStartSection) {
  Guard g{bilinear()};
  const fs::path path = temp_file("patch.igs");
  ASSERT_EQ(linea_bspline_write_file(g.s, path.string().c_str(), 0), LINEA_OK)
      << linea_last_error_message();
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ASSERT_EQ(line.size(), 80u);
  EXPECT_EQ(line[72], 'S');
  EXPECT_EQ(line.substr(73), "      1");
  std::string all = read_all(path);
  EXPECT_NE(all.find("128,"), std::string::npos);
}

TEST(BSplineApi, TessellationAndClone) {
  Guard g{bilinear()};
  const fs::path path = temp_file("patch.obj");
  ASSERT_EQ(linea_bspline_write_file(g.s, path.string().c_str(), 5), LINEA_OK)
      << linea_last_error_message();
  EXPECT_TRUE(fs::exists(path));
  const fs::path bad = temp_file("patch2.obj");
  EXPECT_EQ(linea_bspline_write_file(g.s, bad.string().c_str(), 1), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_EQ(linea_bspline_write_file(g.s, temp_file("patch.xyz").string().c_str(), 5),
            LINEA_ERROR_UNSUPPORTED);
  Guard c;
  ASSERT_EQ(linea_bspline_clone(g.s, &c.s), LINEA_OK);
  EXPECT_EQ(control_points(c.s), control_points(g.s));
}

TEST(BSplineApi, BadInputCreatesNothing) {
  const double four[] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  linea_bspline s = nullptr;
  auto expect_fail = [&](linea_status status, const char* word) {
    EXPECT_NE(status, LINEA_OK);
    EXPECT_EQ(s, nullptr);
    EXPECT_NE(std::string(linea_last_error_message()).find(word), std::string::npos)
        << linea_last_error_message();
  };
  expect_fail(linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, nullptr, nullptr, &s),
              "control_points");
  EXPECT_EQ(linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, four, nullptr, nullptr),
            LINEA_ERROR_INVALID_ARGUMENT);
  expect_fail(linea_bspline_create(0, 1, 2, 2, nullptr, 0, nullptr, 0, four, nullptr, &s),
              "degree_u");
  expect_fail(linea_bspline_create(1, 10, 2, 11, nullptr, 0, nullptr, 0, four, nullptr, &s),
              "degree_v");
  expect_fail(linea_bspline_create(2, 1, 2, 2, nullptr, 0, nullptr, 0, four, nullptr, &s),
              "count_u");
  const double knots_short[] = {0, 0, 1};
  expect_fail(linea_bspline_create(1, 1, 2, 2, knots_short, 3, nullptr, 0, four, nullptr, &s),
              "knot_count_u");
  const double unclamped[] = {0, 0.5, 1, 1};
  expect_fail(linea_bspline_create(1, 1, 2, 2, nullptr, 0, unclamped, 4, four, nullptr, &s),
              "knots_v");
  double with_nan[12];
  std::memcpy(with_nan, four, sizeof(four));
  with_nan[5] = nan;
  expect_fail(linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, with_nan, nullptr, &s),
              "control_points[5]");
  const double weights[] = {1, 1, 0, 1};
  expect_fail(linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, four, weights, &s),
              "weights[2]");
  expect_fail(linea_bspline_create_from_file("/nonexistent/x.bspline", &s), "x.bspline");
  expect_fail(linea_bspline_create_from_file(nullptr, &s), "path");

  Guard g{bilinear()};
  double p[3] = {7, 7, 7};
  EXPECT_EQ(linea_bspline_evaluate(g.s, 1.5, 0.5, p, nullptr, nullptr, nullptr, nullptr, nullptr),
            LINEA_ERROR_OUT_OF_RANGE);
  EXPECT_NE(std::string(linea_last_error_message()).find("u"), std::string::npos);
  EXPECT_EQ(linea_bspline_evaluate(g.s, 0.5, nan, p, nullptr, nullptr, nullptr, nullptr, nullptr),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(p[0], 7.0);
  EXPECT_EQ(linea_bspline_evaluate(g.s, 0.5, 0.5, nullptr, nullptr, nullptr, nullptr, nullptr,
                                   nullptr),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(linea_bspline_evaluate(nullptr, 0.5, 0.5, p, nullptr, nullptr, nullptr, nullptr,
                                   nullptr),
            LINEA_ERROR_INVALID_HANDLE);
  double small[3];
  EXPECT_EQ(linea_bspline_control_points(g.s, small, 1), LINEA_ERROR_BUFFER_TOO_SMALL);
}

// A circle of radius r about (cx, cy) in z = 0, closed by repeating the first point.
std::vector<double> circle(double cx, double cy, double r, int n, bool close = true) {
  std::vector<double> points;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * k / n;
    points.insert(points.end(), {cx + r * std::cos(t), cy + r * std::sin(t), 0.0});
  }
  if (close) points.insert(points.end(), {points[0], points[1], points[2]});
  return points;
}

TEST(CharlineApi, ParamsInit) {
  linea_charline_params params;
  ASSERT_EQ(linea_charline_params_init(&params), LINEA_OK);
  EXPECT_EQ(params.struct_size, sizeof(params));
  EXPECT_EQ(params.law, LINEA_CHARLINE_LAW_ARC_LENGTH);
  EXPECT_EQ(params.tangency, LINEA_CHARLINE_TANGENCY_NONE);
  EXPECT_GT(params.target_points, 1);
  EXPECT_NE(params.knots_auto, 0);
  EXPECT_EQ(linea_charline_params_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT);
}

TEST(CharlineApi, LiftedLineOnAFlatPatch) {
  const double extent = 10.0, radius = 3.5;
  Guard g{flat_patch(12, extent)};
  const std::vector<double> before = control_points(g.s);
  const std::vector<double> limiting = circle(5.0, 5.0, radius, 48);
  const double target[] = {4.0, 5.0, 0.3, 5.0, 5.0, 0.3, 6.0, 5.0, 0.3};
  linea_charline_params params;
  ASSERT_EQ(linea_charline_params_init(&params), LINEA_OK);
  params.target = target;
  params.target_count = 3;
  params.limiting = limiting.data();
  params.limiting_count = limiting.size() / 3;
  params.target_points = 5;  // a short line over three spans: more would be dependent
  params.knots_auto = 0;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  ASSERT_EQ(linea_bspline_apply_character_line(g.s, &params, &report), LINEA_OK)
      << linea_last_error_message();
  EXPECT_EQ(report.struct_size, sizeof(report));
  EXPECT_LT(report.target_relative_deviation, 1e-3);
  EXPECT_GT(report.target_constraints, 0);
  EXPECT_GT(report.limiting_constraints, 0);
  EXPECT_GT(report.free_nodes, 0);
  EXPECT_LE(report.gaussian_min, report.gaussian_max);
  EXPECT_GE(report.solve_ms, 0.0);
  const std::vector<double> after = control_points(g.s);
  ASSERT_EQ(after.size(), before.size());
  // The limiting circle in (u, v): centre (0.5, 0.5), radius radius / extent. A
  // control point whose basis function's support misses it must not move.
  const std::vector<double> knots = cubic_knots(12);
  const double area_radius = radius / extent;
  std::size_t outside = 0;
  bool moved = false;
  for (std::size_t k = 0; k < before.size(); k += 3) {
    const std::size_t i = (k / 3) / 12, j = (k / 3) % 12;
    const double du = std::max({knots[i] - 0.5, 0.5 - knots[i + 4], 0.0});
    const double dv = std::max({knots[j] - 0.5, 0.5 - knots[j + 4], 0.0});
    if (std::hypot(du, dv) > area_radius) {
      ++outside;
      for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(after[k + c], before[k + c]) << "point " << k / 3;
    } else if (after[k + 2] != 0.0) {
      moved = true;
    }
  }
  EXPECT_GT(outside, 0u);
  EXPECT_TRUE(moved);
  double p[3];
  ASSERT_EQ(linea_bspline_evaluate(g.s, 0.5, 0.5, p, nullptr, nullptr, nullptr, nullptr, nullptr),
            LINEA_OK);
  EXPECT_NEAR(p[2], 0.3, 0.05);
}

TEST(CharlineApi, OpenLimitingLineChangesNothing) {
  Guard g{flat_patch(12, 10.0)};
  const std::vector<double> before = control_points(g.s);
  const std::vector<double> limiting = circle(5.0, 5.0, 3.5, 48, false);
  const double target[] = {4.0, 5.0, 0.3, 6.0, 5.0, 0.3};
  linea_charline_params params;
  ASSERT_EQ(linea_charline_params_init(&params), LINEA_OK);
  params.target = target;
  params.target_count = 2;
  params.limiting = limiting.data();
  params.limiting_count = limiting.size() / 3;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &params, &report),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("closed"), std::string::npos)
      << linea_last_error_message();
  EXPECT_EQ(control_points(g.s), before);
  EXPECT_EQ(report.target_constraints, 0);

  // Other bad params.
  params.limiting = nullptr;
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &params, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  params.limiting = limiting.data();
  int32_t bad_law = 7;
  std::memcpy(&params.law, &bad_law, sizeof(bad_law));
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, &params, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.law"), std::string::npos);
  EXPECT_EQ(linea_bspline_apply_character_line(g.s, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(control_points(g.s), before);
}

}  // namespace
