// Bad input to linea_surface_apply_character_line: a status and a message naming the parameter, never a change.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "capi/bad_input_checks.h"
#include "support/capi_subdiv_charline.h"

namespace {

using namespace linea::test;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> circle(double cx, double cy, double r, double z, int n) {
  std::vector<double> p;
  for (int i = 0; i < n; ++i)
    p.insert(p.end(), {cx + r * std::cos(2 * M_PI * i / n), cy + r * std::sin(2 * M_PI * i / n), z});
  p.insert(p.end(), {p[0], p[1], p[2]});  // the first point repeated: closed
  return p;
}

TEST(BadInputSubdivCharline, ApplyCharacterLine) {
  // The grid is made first: made after the handles, it may take the very
  // address of their released surface, which is then live again.
  linea_surface grid = create(flat_grid(12, 12));
  Handles h;
  const double target[] = {4.0, 5.0, 0.3, 8.0, 7.0, 0.6};
  const std::vector<double> limiting = circle(6, 6, 4, 0, 48);
  linea_charline_params good;
  ASSERT_EQ(linea_charline_params_init(&good), LINEA_OK);
  good.target = target;
  good.target_count = 2;
  good.limiting = limiting.data();
  good.limiting_count = limiting.size() / 3;
  good.max_steps = 0;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));  // lines = NULL, line_capacity = 0
  report.struct_size = sizeof(report);

  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_apply_character_line(s, &good, &report);
  });
  const uint64_t before = surface_hash(grid);
  expect_refused(linea_surface_apply_character_line(grid, nullptr, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "params");

  static const double nan_target[] = {4.0, 5.0, 0.3, 8.0, nan, 0.6};
  static const double outside_target[] = {0.5, 0.5, 0.3, 1.5, 1.0, 0.3};
  static const std::vector<double> open_limiting = [] {
    std::vector<double> p = circle(6, 6, 4, 0, 48);
    p.resize(p.size() - 3);  // the closing point dropped
    return p;
  }();
  static const std::vector<double> far_limiting = circle(6, 6, 4, 3.0, 48);
  static const std::vector<double> tiny_limiting = circle(6, 6, 0.3, 0, 12);
  static const double tiny_target[] = {5.9, 6.0, 0.1, 6.1, 6.0, 0.1};
  struct Bad {
    const char* field;
    void (*change)(linea_charline_params&);
  };
  const Bad bad[] = {
      {"struct_size", [](linea_charline_params& p) { p.struct_size = 1; }},
      {"params.target", [](linea_charline_params& p) { p.target = nullptr; }},
      {"target_count", [](linea_charline_params& p) { p.target_count = 1; }},
      {"target[4]", [](linea_charline_params& p) { p.target = nan_target; }},
      {"params.limiting", [](linea_charline_params& p) { p.limiting = nullptr; }},
      {"limiting_count", [](linea_charline_params& p) { p.limiting_count = 3; }},
      {"law", [](linea_charline_params& p) { std::memset(&p.law, 0x44, 4); }},
      {"tangency", [](linea_charline_params& p) { std::memset(&p.tangency, 0xf0, 4); }},
      {"relaxation", [](linea_charline_params& p) { p.relaxation = nan; }},
      {"adaptive_epsilon", [](linea_charline_params& p) { p.adaptive_epsilon = nan; }},
      {"max_steps", [](linea_charline_params& p) { p.max_steps = -1; }},
      {"target_points", [](linea_charline_params& p) { p.target_points = 1; }},
      {"limiting_points", [](linea_charline_params& p) { p.limiting_points = 2; }},
      // Geometry the surface cannot take.
      {"params.limiting: is not closed",
       [](linea_charline_params& p) {
         p.limiting = open_limiting.data();
         p.limiting_count = open_limiting.size() / 3;
       }},
      {"from the limit surface",
       [](linea_charline_params& p) {
         p.limiting = far_limiting.data();
         p.limiting_count = far_limiting.size() / 3;
       }},
      {"params.target: constraint point 0", [](linea_charline_params& p) { p.target = outside_target; }},
      {"params.limiting: its area frees",
       [](linea_charline_params& p) {
         p.limiting = tiny_limiting.data();
         p.limiting_count = tiny_limiting.size() / 3;
         p.target = tiny_target;
         p.target_points = 40;
         p.limiting_points = 60;
       }},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.field);
    linea_charline_params p = good;
    b.change(p);
    expect_refused(linea_surface_apply_character_line(grid, &p, &report), LINEA_ERROR_INVALID_ARGUMENT,
                   b.field);
  }
  report.struct_size = 0;
  expect_refused(linea_surface_apply_character_line(grid, &good, &report), LINEA_ERROR_INVALID_ARGUMENT,
                 "struct_size");
  EXPECT_EQ(surface_hash(grid), before);

  // Another scheme: valid, but not what the method works on.
  linea_surface_options loop;
  linea_surface_options_init(&loop);
  loop.scheme = LINEA_SCHEME_BILINEAR;
  linea_surface bilinear = create(flat_grid(12, 12), &loop);
  report.struct_size = sizeof(report);
  const uint64_t bilinear_before = surface_hash(bilinear);
  expect_refused(linea_surface_apply_character_line(bilinear, &good, &report), LINEA_ERROR_UNSUPPORTED,
                 "surface");
  EXPECT_EQ(surface_hash(bilinear), bilinear_before);
  linea_surface_release(bilinear);
  linea_surface_release(grid);
}

// The history calls for a character-line entry: a grid with a line (entry 0) and a control-point move (entry 1).
TEST(BadInputSubdivCharline, FeatureCharlineParamsAndSetCharlineParams) {
  linea_surface grid = create(flat_grid(12, 12));
  Handles h;
  SubdivRidge ridge(0.3), other(0.5);
  ASSERT_EQ(linea_surface_apply_character_line(grid, &ridge.params, nullptr), LINEA_OK) << linea_last_error_message();
  const double moved[3] = {0.0, 0.0, 0.25};
  ASSERT_EQ(linea_surface_move_vertex(grid, 0, moved), LINEA_OK);
  const uint64_t before = surface_hash(grid);
  const auto expect_unchanged = [&] {
    EXPECT_EQ(surface_hash(grid), before);
    size_t count = 0, undo = 0, redo = 0;
    EXPECT_EQ(linea_surface_feature_count(grid, &count), LINEA_OK);
    EXPECT_EQ(count, 2u);
    EXPECT_EQ(linea_surface_undo_count(grid, &undo, &redo), LINEA_OK);
    EXPECT_EQ(undo, 2u);
  };

  linea_charline_params params;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_feature_charline_params(s, 0, &params); });
  expect_refused(linea_surface_feature_charline_params(grid, 2, &params), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_charline_params(grid, 1, &params), LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_surface_feature_charline_params(grid, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_unchanged();

  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_feature_set_charline_params(s, 0, &other.params, nullptr, nullptr);
  });
  expect_refused(linea_surface_feature_set_charline_params(grid, 2, &other.params, nullptr, nullptr),
                 LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_surface_feature_set_charline_params(grid, 1, &other.params, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, nullptr, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "params");
  linea_charline_params bad = other.params;
  bad.relaxation = nan;
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, &bad, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "params.relaxation");
  bad = other.params;
  bad.limiting_count = 3;
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, &bad, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "params.limiting_count");
  bad = other.params;
  bad.sliding = 1;
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, &bad, nullptr, nullptr),
                 LINEA_ERROR_UNSUPPORTED, "params.sliding");
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = 2;
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, &other.params, &report, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "report.struct_size");
  linea_charline_line_report lines[1];
  report.struct_size = sizeof(report);
  report.lines = lines;
  report.line_capacity = 1;
  expect_refused(linea_surface_feature_set_charline_params(grid, 0, &other.params, &report, nullptr),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "report.line_capacity");
  expect_unchanged();
  linea_surface_release(grid);
}

}  // namespace
