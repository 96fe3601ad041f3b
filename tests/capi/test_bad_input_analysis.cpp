// Bad input to the Surface analysis and pictures section of linea.h: a status and a message, never a crash or a change.
#include <linea/linea.h>

#include <gtest/gtest.h>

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
constexpr size_t huge = std::numeric_limits<size_t>::max();

TEST(BadInputAnalysis, LimitCurvature) {
  Handles h;
  size_t nv = 0;
  ASSERT_EQ(linea_surface_level_counts(h.surface, 1, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> k(nv, -7.0), m(nv, -7.0);
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_limit_curvature(s, 1, k.data(), m.data(), nv);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_limit_curvature(h.surface, 1, nullptr, nullptr, nv),
                 LINEA_ERROR_INVALID_ARGUMENT, "NULL");
  expect_refused(linea_surface_limit_curvature(h.surface, 1, k.data(), m.data(), nv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  for (int32_t level : {-1, 2, std::numeric_limits<int32_t>::max()})
    expect_refused(linea_surface_limit_curvature(h.surface, level, k.data(), m.data(), huge),
                   LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(k[0], -7.0);
  EXPECT_EQ(m[0], -7.0);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputAnalysis, RenderPng) {
  Handles h;
  const std::string path = (std::filesystem::temp_directory_path() / "linea-bad-render.png").string();
  std::filesystem::remove(path);
  expect_refused(linea_render_options_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "options");
  linea_render_options good;
  ASSERT_EQ(linea_render_options_init(&good), LINEA_OK);
  good.width = good.height = 16;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_render_png(s, &good, path.c_str()); });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_render_png(h.surface, &good, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_surface_render_png(h.surface, &good, ""), LINEA_ERROR_INVALID_ARGUMENT, "path");
  struct Bad {
    const char* field;
    void (*change)(linea_render_options&);
  };
  const Bad bad[] = {
      {"struct_size", [](linea_render_options& o) { o.struct_size = 8; }},
      {"width", [](linea_render_options& o) { o.width = 0; }},
      {"width", [](linea_render_options& o) { o.width = std::numeric_limits<int32_t>::max(); }},
      {"height", [](linea_render_options& o) { o.height = -3; }},
      {"level", [](linea_render_options& o) { o.level = 2; }},
      {"level", [](linea_render_options& o) { o.level = -2; }},
      {"field", [](linea_render_options& o) { std::memset(&o.field, 0x66, 4); }},
      {"range", [](linea_render_options& o) { o.range = nan; }},
      {"light_direction", [](linea_render_options& o) { o.light_direction[1] = inf; }},
      {"light_direction", [](linea_render_options& o) {
         o.field = LINEA_FIELD_ISOPHOTE;
         o.light_direction[0] = o.light_direction[1] = o.light_direction[2] = 0;
       }},
      {"light_point", [](linea_render_options& o) { o.light_point[0] = nan; }},
      {"camera_position", [](linea_render_options& o) { o.camera_position[2] = -inf; }},
      {"camera_position", [](linea_render_options& o) {
         std::memcpy(o.camera_position, o.camera_target, sizeof(o.camera_position));
       }},
      {"camera_target", [](linea_render_options& o) { o.camera_target[0] = nan; }},
      {"camera_up", [](linea_render_options& o) { o.camera_up[0] = o.camera_up[1] = o.camera_up[2] = 0; }},
      {"field_of_view", [](linea_render_options& o) { o.field_of_view = 180.0; }},
      {"field_of_view", [](linea_render_options& o) { o.field_of_view = nan; }},
      {"stripes", [](linea_render_options& o) { o.stripes = 1; }},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.field);
    linea_render_options o = good;
    b.change(o);
    const linea_status status = linea_surface_render_png(h.surface, &o, path.c_str());
    EXPECT_TRUE(status == LINEA_ERROR_INVALID_ARGUMENT || status == LINEA_ERROR_OUT_OF_RANGE)
        << linea_status_name(status);
    EXPECT_NE(std::string(linea_last_error_message()).find(b.field), std::string::npos)
        << linea_last_error_message();
  }
  expect_refused(linea_surface_render_png(h.surface, &good, "no-such-dir/x.png"), LINEA_ERROR_IO, "x.png");
  EXPECT_FALSE(std::filesystem::exists(path));  // a failed call writes no file
  EXPECT_EQ(h.hash(), before);
}

}  // namespace
