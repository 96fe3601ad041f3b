// Bad input to the B-spline surfaces and character lines section of linea.h: a status and a message, never a crash or a change.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "capi/bad_input_checks.h"

namespace {

using namespace linea::test;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int32_t big = std::numeric_limits<int32_t>::max();
constexpr size_t huge = std::numeric_limits<size_t>::max();

std::vector<double> net(int nu, int nv) {
  std::vector<double> p;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) p.insert(p.end(), {double(i), double(j), 0.0});
  return p;
}

TEST(BadInputBspline, Create) {
  const std::vector<double> p = net(4, 4);
  linea_bspline b = nullptr;
  expect_refused(linea_bspline_create(3, 3, 4, 4, nullptr, 0, nullptr, 0, p.data(), nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_refused(linea_bspline_create(3, 3, 4, 4, nullptr, 0, nullptr, 0, nullptr, nullptr, &b),
                 LINEA_ERROR_INVALID_ARGUMENT, "control_points");
  for (int32_t degree : {0, -1, 10, big})
    expect_refused(linea_bspline_create(degree, 3, 4, 4, nullptr, 0, nullptr, 0, p.data(), nullptr, &b),
                   LINEA_ERROR_INVALID_ARGUMENT, "degree_u");
  for (int32_t count : {3, -4, std::numeric_limits<int32_t>::min()})
    expect_refused(linea_bspline_create(3, 3, 4, count, nullptr, 0, nullptr, 0, p.data(), nullptr, &b),
                   LINEA_ERROR_INVALID_ARGUMENT, "count_v");
  // A net too large to hold is refused before the points are read.
  expect_refused(linea_bspline_create(3, 3, big, big, nullptr, 0, nullptr, 0, p.data(), nullptr, &b),
                 LINEA_ERROR_INVALID_ARGUMENT, "count_u");
  const double knots[] = {0, 0, 0, 0, 1, 1, 1, 1};
  for (size_t count : {size_t{7}, size_t{9}, huge})
    expect_refused(linea_bspline_create(3, 3, 4, 4, knots, count, nullptr, 0, p.data(), nullptr, &b),
                   LINEA_ERROR_INVALID_ARGUMENT, "knot_count_u");
  const double descending[] = {1, 1, 1, 1, 0, 0, 0, 0};
  EXPECT_NE(linea_bspline_create(3, 3, 4, 4, nullptr, 0, descending, 8, p.data(), nullptr, &b), LINEA_OK);
  EXPECT_NE(std::string(linea_last_error_message()).find("knots_v"), std::string::npos)
      << linea_last_error_message();
  const double nan_knots[] = {0, 0, 0, 0, nan, 1, 1, 1, 1};
  EXPECT_NE(linea_bspline_create(3, 3, 5, 4, nan_knots, 9, nullptr, 0, net(5, 4).data(), nullptr, &b),
            LINEA_OK);
  EXPECT_NE(std::string(linea_last_error_message()).find("knots_u"), std::string::npos)
      << linea_last_error_message();
  std::vector<double> bad = p;
  for (double value : {nan, inf}) {
    bad[7] = value;
    expect_refused(linea_bspline_create(3, 3, 4, 4, nullptr, 0, nullptr, 0, bad.data(), nullptr, &b),
                   LINEA_ERROR_INVALID_ARGUMENT, "control_points[7]");
  }
  std::vector<double> weights(16, 1.0);
  for (double value : {0.0, -1.0, nan, inf}) {
    weights[5] = value;
    expect_refused(linea_bspline_create(3, 3, 4, 4, nullptr, 0, nullptr, 0, p.data(), weights.data(), &b),
                   LINEA_ERROR_INVALID_ARGUMENT, "weights[5]");
  }
  EXPECT_EQ(b, nullptr);
}

TEST(BadInputBspline, Files) {
  Handles h;
  linea_bspline b = nullptr;
  expect_refused(linea_bspline_create_from_file(nullptr, &b), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_bspline_create_from_file("x.bspline", nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_refused(linea_bspline_create_from_file("no-such-dir/x.bspline", &b), LINEA_ERROR_IO, "x.bspline");
  const std::string path = (std::filesystem::temp_directory_path() / "linea-bad.bspline").string();
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("linea-bspline 1\ndegree 3 3\nrational 0\nknots_u 3 0 0 1\n", f);
    std::fclose(f);
  }
  expect_refused(linea_bspline_create_from_file(path.c_str(), &b), LINEA_ERROR_PARSE, ":4:");
  EXPECT_EQ(b, nullptr);

  expect_handles_refused(h, h.not_bsplines(), "surface",
                         [&](linea_bspline s) { return linea_bspline_write_file(s, path.c_str(), 4); });
  const uint64_t before = h.hash();
  expect_refused(linea_bspline_write_file(h.bspline, nullptr, 4), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_bspline_write_file(h.bspline, "", 4), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_bspline_write_file(h.bspline, "x.xyz", 4), LINEA_ERROR_UNSUPPORTED, "x.xyz");
  const std::string obj = (std::filesystem::temp_directory_path() / "linea-bad-tess.obj").string();
  for (int32_t samples : {1, -5, 4097, big})
    expect_refused(linea_bspline_write_file(h.bspline, obj.c_str(), samples), LINEA_ERROR_INVALID_ARGUMENT,
                   "samples");
  EXPECT_FALSE(std::filesystem::exists(obj));
  expect_refused(linea_bspline_write_file(h.bspline, "no-such-dir/x.bspline", 4), LINEA_ERROR_IO, "x.bspline");
  EXPECT_EQ(h.hash(), before);
  std::filesystem::remove(path);
}

TEST(BadInputBspline, CloneReleaseAndQueries) {
  Handles h;
  linea_bspline copy = nullptr;
  expect_handles_refused(h, h.not_bsplines(), "surface",
                         [&](linea_bspline s) { return linea_bspline_clone(s, &copy); });
  EXPECT_EQ(copy, nullptr);
  expect_refused(linea_bspline_clone(h.bspline, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
  int32_t du = -1, dv = -1, nu = -1, nv = -1;
  expect_handles_refused(h, h.not_bsplines(), "surface",
                         [&](linea_bspline s) { return linea_bspline_get_counts(s, &du, &dv, &nu, &nv); });
  EXPECT_EQ(du, -1);
  std::vector<double> points(75, -7.0);
  expect_handles_refused(h, h.not_bsplines(), "surface",
                         [&](linea_bspline s) { return linea_bspline_control_points(s, points.data(), 25); });
  const uint64_t before = h.hash();
  expect_refused(linea_bspline_control_points(h.bspline, nullptr, 25), LINEA_ERROR_INVALID_ARGUMENT, "points");
  expect_refused(linea_bspline_control_points(h.bspline, points.data(), 24), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "capacity");
  EXPECT_EQ(points[0], -7.0);
  for (linea_bspline s : h.not_bsplines()) linea_bspline_release(s);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputBspline, Evaluate) {
  Handles h;
  double p[3] = {-7, -7, -7}, du[3], dv[3], n[3], k = -7, m = -7;
  expect_handles_refused(h, h.not_bsplines(), "surface", [&](linea_bspline s) {
    return linea_bspline_evaluate(s, 0.5, 0.5, p, du, dv, n, &k, &m);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_bspline_evaluate(h.bspline, 0.5, 0.5, nullptr, du, dv, n, &k, &m),
                 LINEA_ERROR_INVALID_ARGUMENT, "position");
  for (double bad : {nan, inf, -inf, 1.5, -0.5}) {
    EXPECT_NE(linea_bspline_evaluate(h.bspline, bad, 0.5, p, du, dv, n, &k, &m), LINEA_OK);
    EXPECT_NE(std::string(linea_last_error_message()).find("u"), std::string::npos);
    EXPECT_NE(linea_bspline_evaluate(h.bspline, 0.5, bad, p, du, dv, n, &k, &m), LINEA_OK);
    EXPECT_NE(std::string(linea_last_error_message()).find("v"), std::string::npos);
  }
  EXPECT_EQ(p[0], -7.0);
  EXPECT_EQ(k, -7.0);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputCharline, ApplyCharacterLine) {
  Handles h;
  expect_refused(linea_charline_params_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  const double target[] = {1.5, 2.0, 0.5, 2.5, 2.0, 0.5};
  std::vector<double> limiting;
  for (int i = 0; i <= 24; ++i)
    limiting.insert(limiting.end(), {2 + 1.5 * std::cos(i * M_PI / 12), 2 + 1.5 * std::sin(i * M_PI / 12), 0.0});
  linea_charline_params good;
  ASSERT_EQ(linea_charline_params_init(&good), LINEA_OK);
  good.target = target;
  good.target_count = 2;
  good.limiting = limiting.data();
  good.limiting_count = limiting.size() / 3;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  expect_handles_refused(h, h.not_bsplines(), "surface", [&](linea_bspline s) {
    return linea_bspline_apply_character_line(s, &good, &report);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_bspline_apply_character_line(h.bspline, nullptr, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "params");
  static const double nan_target[] = {1.5, 2.0, 0.5, 2.5, nan, 0.5};
  // Extra target lines, each with one thing wrong (the good one is index 0).
  static const double extra_points[] = {1.5, 1.6, 0.3, 2.5, 1.6, 0.3};
  static const linea_charline_target extra_good[] = {{extra_points, 2, nullptr, 0}};
  static const linea_charline_target extra_null[] = {{nullptr, 2, nullptr, 0}};
  static const linea_charline_target extra_short[] = {{extra_points, 1, nullptr, 0}};
  static const linea_charline_target extra_huge[] = {{extra_points, huge, nullptr, 0}};
  static const linea_charline_target extra_nan[] = {{nan_target, 2, nullptr, 0}};
  static const linea_charline_target extra_no_initial[] = {{extra_points, 2, nullptr, 3}};
  static const linea_charline_target extra_short_initial[] = {{extra_points, 2, extra_points, 1}};
  static const linea_charline_target extra_nan_initial[] = {{extra_points, 2, nan_target, 2}};
  // Extra limiting lines, each with one thing wrong: a closed square inside
  // the limiting circle is the good one.
  static const double square[] = {1.6, 1.6, 0.0, 2.4, 1.6, 0.0, 2.4, 2.4, 0.0, 1.6, 2.4, 0.0, 1.6, 1.6, 0.0};
  static const double nan_square[] = {1.6, 1.6, 0.0, 2.4, 1.6, 0.0, 2.4, nan, 0.0, 1.6, 2.4, 0.0, 1.6, 1.6, 0.0};
  static const linea_charline_limiting limiting_good[] = {{square, 5}};
  static const linea_charline_limiting limiting_null[] = {{nullptr, 5}};
  static const linea_charline_limiting limiting_short[] = {{square, 3}};
  static const linea_charline_limiting limiting_huge[] = {{square, huge}};
  static const linea_charline_limiting limiting_nan[] = {{nan_square, 5}};
  static const linea_charline_limiting limiting_open[] = {{square, 4}};  // the repeat left off
  // Reaching the core's closedness check needs a first limiting line that is closed exactly.
  static std::vector<double> closed_limiting;
  closed_limiting.assign(limiting.begin(), limiting.end() - 3);
  closed_limiting.insert(closed_limiting.end(), limiting.begin(), limiting.begin() + 3);
  struct Bad {
    const char* field;
    void (*change)(linea_charline_params&);
  };
  const Bad bad[] = {
      {"struct_size", [](linea_charline_params& p) { p.struct_size = 1; }},
      {"target", [](linea_charline_params& p) { p.target = nullptr; }},
      {"target_count", [](linea_charline_params& p) { p.target_count = 1; }},
      {"target[4]", [](linea_charline_params& p) { p.target = nan_target; }},
      {"limiting", [](linea_charline_params& p) { p.limiting = nullptr; }},
      {"limiting_count", [](linea_charline_params& p) { p.limiting_count = 3; }},
      {"initial_count", [](linea_charline_params& p) { p.initial_count = 4; }},
      {"law", [](linea_charline_params& p) { std::memset(&p.law, 0x44, 4); }},
      {"tangency", [](linea_charline_params& p) { std::memset(&p.tangency, 0xf0, 4); }},
      {"relaxation", [](linea_charline_params& p) { p.relaxation = 0.5; }},
      {"relaxation", [](linea_charline_params& p) { p.relaxation = nan; }},
      {"adaptive_epsilon", [](linea_charline_params& p) { p.adaptive_epsilon = -inf; }},
      {"max_steps", [](linea_charline_params& p) { p.max_steps = -1; }},
      {"target_points", [](linea_charline_params& p) { p.target_points = std::numeric_limits<int32_t>::max(); }},
      {"limiting_points", [](linea_charline_params& p) { p.limiting_points = 2; }},
      {"target_count", [](linea_charline_params& p) { p.target_count = huge; }},
      {"limiting_count", [](linea_charline_params& p) { p.limiting_count = huge; }},
      {"initial_count", [](linea_charline_params& p) { p.initial = nan_target; p.initial_count = huge; }},
      {"initial_count", [](linea_charline_params& p) { p.initial = nan_target; p.initial_count = 1; }},
      {"initial[4]", [](linea_charline_params& p) { p.initial = nan_target; p.initial_count = 2; }},
      {"extra_targets", [](linea_charline_params& p) { p.extra_target_count = 1; }},
      {"extra_target_count", [](linea_charline_params& p) { p.extra_targets = extra_good; p.extra_target_count = huge; }},
      {"extra_target_count", [](linea_charline_params& p) { p.extra_targets = extra_good; p.extra_target_count = 1001; }},
      {"extra_targets[0].points", [](linea_charline_params& p) { p.extra_targets = extra_null; p.extra_target_count = 1; }},
      {"extra_targets[0].count", [](linea_charline_params& p) { p.extra_targets = extra_short; p.extra_target_count = 1; }},
      {"extra_targets[0].count", [](linea_charline_params& p) { p.extra_targets = extra_huge; p.extra_target_count = 1; }},
      {"extra_targets[0].points[4]", [](linea_charline_params& p) { p.extra_targets = extra_nan; p.extra_target_count = 1; }},
      {"extra_targets[0].initial_count", [](linea_charline_params& p) { p.extra_targets = extra_no_initial; p.extra_target_count = 1; }},
      {"extra_targets[0].initial_count", [](linea_charline_params& p) { p.extra_targets = extra_short_initial; p.extra_target_count = 1; }},
      {"extra_targets[0].initial[4]", [](linea_charline_params& p) { p.extra_targets = extra_nan_initial; p.extra_target_count = 1; }},
      {"params.extra_limiting:", [](linea_charline_params& p) { p.extra_limiting_count = 1; }},
      {"extra_limiting_count", [](linea_charline_params& p) { p.extra_limiting = limiting_good; p.extra_limiting_count = huge; }},
      {"extra_limiting_count", [](linea_charline_params& p) { p.extra_limiting = limiting_good; p.extra_limiting_count = 1001; }},
      {"extra_limiting[0].points", [](linea_charline_params& p) { p.extra_limiting = limiting_null; p.extra_limiting_count = 1; }},
      {"extra_limiting[0].count", [](linea_charline_params& p) { p.extra_limiting = limiting_short; p.extra_limiting_count = 1; }},
      {"extra_limiting[0].count", [](linea_charline_params& p) { p.extra_limiting = limiting_huge; p.extra_limiting_count = 1; }},
      {"extra_limiting[0].points[7]", [](linea_charline_params& p) { p.extra_limiting = limiting_nan; p.extra_limiting_count = 1; }},
      {"extra_limiting[0].points: is not closed", [](linea_charline_params& p) {
         p.limiting = closed_limiting.data();
         p.extra_limiting = limiting_open;
         p.extra_limiting_count = 1;
       }},
      {"target_accuracy", [](linea_charline_params& p) { p.target_accuracy = nan; }},
      {"target_accuracy", [](linea_charline_params& p) { p.target_accuracy = -1e-3; }},
      {"target_accuracy", [](linea_charline_params& p) { p.target_accuracy = inf; }},
      {"twist_start", [](linea_charline_params& p) { p.tangency = LINEA_CHARLINE_TANGENCY_TARGET; p.twist_start = nan; }},
      {"twist_start", [](linea_charline_params& p) { p.tangency = LINEA_CHARLINE_TANGENCY_BOTH; p.twist_start = 90.0; }},
      {"twist_end", [](linea_charline_params& p) { p.tangency = LINEA_CHARLINE_TANGENCY_TARGET; p.twist_end = -inf; }},
      {"twist_end", [](linea_charline_params& p) { p.twist_end = 10.0; }},  // no tangency to turn
      {"twist_start", [](linea_charline_params& p) { p.tangency = LINEA_CHARLINE_TANGENCY_LIMITING; p.twist_start = 5.0; }},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.field);
    linea_charline_params p = good;
    b.change(p);
    expect_refused(linea_bspline_apply_character_line(h.bspline, &p, &report), LINEA_ERROR_INVALID_ARGUMENT,
                   b.field);
  }
  // The sliding flag has no bad value: any non-zero value slides.
  // The per-line report array: NULL with a capacity, or too small.
  linea_charline_line_report lines[2];
  report.lines = nullptr;
  report.line_capacity = 2;
  expect_refused(linea_bspline_apply_character_line(h.bspline, &good, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "report.lines");
  report.lines = lines;
  report.line_capacity = 1;
  expect_refused(linea_bspline_apply_character_line(h.bspline, &good, &report), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "report.line_capacity");
  {
    linea_charline_params p = good;
    p.extra_targets = extra_good;
    p.extra_target_count = 1;
    report.line_capacity = 2;  // three lines now
    expect_refused(linea_bspline_apply_character_line(h.bspline, &p, &report), LINEA_ERROR_BUFFER_TOO_SMALL,
                   "3 lines");
    p.extra_targets = nullptr;
    p.extra_target_count = 0;
    p.extra_limiting = limiting_good;
    p.extra_limiting_count = 1;  // a target and two limiting lines: three again
    expect_refused(linea_bspline_apply_character_line(h.bspline, &p, &report), LINEA_ERROR_BUFFER_TOO_SMALL,
                   "3 lines");
  }
  report.struct_size = 0;
  expect_refused(linea_bspline_apply_character_line(h.bspline, &good, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "struct_size");
  report.struct_size = offsetof(linea_charline_report, stop_reason);
  expect_refused(linea_bspline_apply_character_line(h.bspline, &good, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "report.struct_size");
  EXPECT_EQ(h.hash(), before);
}

}  // namespace
