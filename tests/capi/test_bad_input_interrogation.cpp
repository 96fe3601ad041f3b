// C API bad-input tests of the interrogation calls (curvature, fields, light lines, deviation): NULL,
// released and wrong-kind handles, NULL and too-small buffers, NaN, bad enums and levels give a
// status and a message naming the parameter, and nothing is written.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "support/capi_bsplines.h"
#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::BSplineGuard;
using linea::test::create;
using linea::test::SurfaceGuard;

const double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double sentinel = 7.0;

#define EXPECT_REFUSED(call, status, parameter)                                       \
  do {                                                                                \
    EXPECT_EQ((call), (status)) << #call;                                             \
    const std::string text = linea_last_error_message();                              \
    EXPECT_NE(text.find(parameter), std::string::npos) << #call << ": " << text;      \
  } while (0)

bool untouched(const std::vector<double>& v) {
  for (double x : v)
    if (x != sentinel) return false;
  return true;
}

void set_enum(linea_field& field, int32_t value) { std::memcpy(&field, &value, sizeof(value)); }

linea_field_options options_of(linea_field field) {
  linea_field_options o;
  EXPECT_EQ(linea_field_options_init(&o), LINEA_OK);
  o.field = field;
  return o;
}

// Live handles of both kinds, and handles of each kind that were released.
struct Handles {
  SurfaceGuard surface{create(linea::test::cube())};
  BSplineGuard bspline{linea::test::sphere_octant(1.0)};
  linea_surface dead_surface = nullptr;
  linea_bspline dead_bspline = nullptr;
  std::size_t n = 0;  // vertices of level 1 of `surface`
  Handles() {
    EXPECT_EQ(linea_surface_refine(surface.s, 1), LINEA_OK);
    EXPECT_EQ(linea_surface_level_counts(surface.s, 1, &n, nullptr, nullptr), LINEA_OK);
    // Made and released last: no later create can reuse their addresses before the checks.
    dead_surface = create(linea::test::cube());
    linea_surface_release(dead_surface);
    dead_bspline = linea::test::plane_patch(1.0, 1.0);
    linea_bspline_release(dead_bspline);
  }
  linea_surface wrong_surface() const { return reinterpret_cast<linea_surface>(bspline.s); }
  linea_bspline wrong_bspline() const { return reinterpret_cast<linea_bspline>(surface.s); }
};

// A fresh path that must stay absent.
std::string absent_png(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("linea_bad_input_analysis_" + name);
  std::filesystem::remove(p);
  return p.string();
}

// B-splines refuse a DEVIATION field before anything else (they have no
// reference to measure against), so that case names options.field there.
// The field is read as an integer: some cases set values outside the enum.
const char* bspline_parameter(const linea_field_options& o, const char* parameter) {
  int32_t field = 0;
  std::memcpy(&field, &o.field, sizeof field);
  return field == LINEA_FIELD_DEVIATION ? "options.field" : parameter;
}

TEST(BadInputAnalysis, LimitPrincipal) {
  Handles h;
  const std::size_t n = h.n;
  std::vector<double> k1(n, sentinel), k2(n, sentinel), d1(3 * n, sentinel), d2(3 * n, sentinel);
  const auto call = [&](linea_surface s, int32_t level, bool all, std::size_t capacity) {
    return linea_surface_limit_principal(s, level, all ? k1.data() : nullptr,
                                         all ? k2.data() : nullptr, all ? d1.data() : nullptr,
                                         all ? d2.data() : nullptr, capacity);
  };
  EXPECT_REFUSED(call(nullptr, 1, true, n), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.dead_surface, 1, true, n), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.wrong_surface(), 1, true, n), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.surface.s, 2, true, n), LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(call(h.surface.s, -1, true, n), LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(call(h.surface.s, 1, false, n), LINEA_ERROR_INVALID_ARGUMENT, "k1");
  EXPECT_REFUSED(call(h.surface.s, 1, true, n - 1), LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  EXPECT_TRUE(untouched(k1) && untouched(k2) && untouched(d1) && untouched(d2));
}

TEST(BadInputAnalysis, BSplineCurvature) {
  Handles h;
  std::vector<double> k(2, sentinel), d(6, sentinel);
  const auto call = [&](linea_bspline s, double u, double v) {
    return linea_bspline_curvature(s, u, v, &k[0], &k[1], &d[0], &d[3]);
  };
  EXPECT_REFUSED(call(nullptr, 0.5, 0.5), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.dead_bspline, 0.5, 0.5), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.wrong_bspline(), 0.5, 0.5), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_curvature(h.bspline.s, 0.5, 0.5, nullptr, nullptr, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "k1");
  EXPECT_REFUSED(call(h.bspline.s, nan, 0.5), LINEA_ERROR_INVALID_ARGUMENT, "u");
  EXPECT_REFUSED(call(h.bspline.s, 0.5, nan), LINEA_ERROR_INVALID_ARGUMENT, "v");
  EXPECT_REFUSED(call(h.bspline.s, 1.5, 0.5), LINEA_ERROR_OUT_OF_RANGE, "u");
  EXPECT_REFUSED(call(h.bspline.s, 0.5, -0.1), LINEA_ERROR_OUT_OF_RANGE, "v");
  EXPECT_REFUSED(call(h.bspline.s, 1.0, 0.5), LINEA_ERROR_INVALID_ARGUMENT, "degenerate");  // pole
  EXPECT_TRUE(untouched(k) && untouched(d));
}

TEST(BadInputAnalysis, FieldOptionsInit) {
  EXPECT_REFUSED(linea_field_options_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "options");
}

// Every way a linea_field_options can be wrong, with the parameter the message names.
struct OptionsCase {
  const char* name;
  void (*edit)(linea_field_options&);
  const char* parameter;
};
const OptionsCase option_cases[] = {
    {"struct_size 0", [](linea_field_options& o) { o.struct_size = 0; }, "options.struct_size"},
    {"struct_size huge", [](linea_field_options& o) { o.struct_size = 1u << 20; },
     "options.struct_size"},
    {"field NONE", [](linea_field_options& o) { o.field = LINEA_FIELD_NONE; }, "options.field"},
    {"field -1", [](linea_field_options& o) { set_enum(o.field, -1); }, "options.field"},
    {"field 8", [](linea_field_options& o) { set_enum(o.field, 8); }, "options.field"},
    {"light_point NaN", [](linea_field_options& o) { o.light_point[1] = nan; },
     "options.light_point[1]"},
    {"light_direction NaN", [](linea_field_options& o) { o.light_direction[2] = nan; },
     "options.light_direction[2]"},
    {"light_direction zero", [](linea_field_options& o) { o.light_direction[2] = 0.0; },
     "options.light_direction"},
    {"eye NaN", [](linea_field_options& o) { o.eye[0] = nan; }, "options.eye[0]"},
    {"deviation without reference",
     [](linea_field_options& o) { o.field = LINEA_FIELD_DEVIATION; }, "options.reference"},
};

TEST(BadInputAnalysis, SurfaceFieldValues) {
  Handles h;
  const std::size_t n = h.n;
  std::vector<double> values(n, sentinel);
  linea_field_options o = options_of(LINEA_FIELD_MEAN);
  EXPECT_REFUSED(linea_surface_field_values(nullptr, 1, &o, values.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_values(h.dead_surface, 1, &o, values.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_values(h.wrong_surface(), 1, &o, values.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 3, &o, values.data(), n),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, nullptr, values.data(), n),
                 LINEA_ERROR_INVALID_ARGUMENT, "options");
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &o, nullptr, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "values");
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &o, values.data(), n - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = options_of(LINEA_FIELD_ISOPHOTE);
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &bad, values.data(), n),
                   LINEA_ERROR_INVALID_ARGUMENT, c.parameter);
  }
  // Bad references of a deviation.
  o = options_of(LINEA_FIELD_DEVIATION);
  o.reference = h.dead_surface;
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &o, values.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "options.reference");
  o.reference = h.wrong_surface();
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &o, values.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "options.reference");
  o.reference = h.surface.s;
  o.reference_level = 2;
  EXPECT_REFUSED(linea_surface_field_values(h.surface.s, 1, &o, values.data(), n),
                 LINEA_ERROR_OUT_OF_RANGE, "options.reference_level");
  EXPECT_TRUE(untouched(values));
}

TEST(BadInputAnalysis, BSplineFieldValues) {
  Handles h;
  std::vector<double> values(16, sentinel);
  linea_field_options o = options_of(LINEA_FIELD_GAUSSIAN);
  EXPECT_REFUSED(linea_bspline_field_values(nullptr, &o, 4, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_field_values(h.dead_bspline, &o, 4, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_field_values(h.wrong_bspline(), &o, 4, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, nullptr, 4, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_ARGUMENT, "options");
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &o, 1, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_ARGUMENT, "samples_u");
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &o, 4, 4097, values.data(), 16),
                 LINEA_ERROR_INVALID_ARGUMENT, "samples_v");
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &o, 4, 4, nullptr, 16),
                 LINEA_ERROR_INVALID_ARGUMENT, "values");
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &o, 4, 4, values.data(), 15),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = options_of(LINEA_FIELD_ISOPHOTE);
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &bad, 4, 4, values.data(), 16),
                   LINEA_ERROR_INVALID_ARGUMENT, bspline_parameter(bad, c.parameter));
  }
  o = options_of(LINEA_FIELD_DEVIATION);
  o.reference = h.surface.s;
  EXPECT_REFUSED(linea_bspline_field_values(h.bspline.s, &o, 4, 4, values.data(), 16),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.field");
  EXPECT_TRUE(untouched(values));
}

TEST(BadInputAnalysis, SurfaceDeviation) {
  Handles h;
  const std::size_t n = h.n;
  std::vector<double> d(n, sentinel);
  EXPECT_REFUSED(linea_surface_deviation(nullptr, 1, h.surface.s, -1, d.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_deviation(h.dead_surface, 1, h.surface.s, -1, d.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, nullptr, -1, d.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "reference");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.dead_surface, -1, d.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "reference");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.wrong_surface(), -1, d.data(), n),
                 LINEA_ERROR_INVALID_HANDLE, "reference");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 2, h.surface.s, -1, d.data(), n),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.surface.s, 2, d.data(), n),
                 LINEA_ERROR_OUT_OF_RANGE, "reference_level");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.surface.s, -2, d.data(), n),
                 LINEA_ERROR_OUT_OF_RANGE, "reference_level");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.surface.s, -1, nullptr, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "distances");
  EXPECT_REFUSED(linea_surface_deviation(h.surface.s, 1, h.surface.s, -1, d.data(), n - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  EXPECT_TRUE(untouched(d));
}

// The polyline buffers of a light-line call, with their sentinels.
struct LineBuffers {
  size_t point_count = 99, line_count = 99;
  std::vector<double> points = std::vector<double>(3 * 4096, sentinel);
  std::vector<int32_t> sizes = std::vector<int32_t>(64, 7), closed = std::vector<int32_t>(64, 7);
  bool untouched_all() const {
    for (int32_t x : sizes)
      if (x != 7) return false;
    for (int32_t x : closed)
      if (x != 7) return false;
    return point_count == 99 && line_count == 99 && untouched(points);
  }
};

TEST(BadInputAnalysis, SurfaceLightLines) {
  Handles h;
  LineBuffers b;
  const linea_field_options o = options_of(LINEA_FIELD_ISOPHOTE);
  const auto call = [&](linea_surface s, int32_t level, const linea_field_options* opt,
                        double value, size_t point_capacity, size_t line_capacity) {
    return linea_surface_light_lines(s, level, opt, value, &b.point_count, &b.line_count,
                                     b.points.data(), point_capacity, b.sizes.data(),
                                     b.closed.data(), line_capacity);
  };
  EXPECT_REFUSED(call(nullptr, 1, &o, 0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.dead_surface, 1, &o, 0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.wrong_surface(), 1, &o, 0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE,
                 "surface");
  EXPECT_REFUSED(call(h.surface.s, 2, &o, 0.5, 4096, 64), LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(call(h.surface.s, 1, nullptr, 0.5, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT,
                 "options");
  EXPECT_REFUSED(call(h.surface.s, 1, &o, nan, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT, "value");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = o;
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(call(h.surface.s, 1, &bad, 0.5, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT,
                   c.parameter);
  }
  EXPECT_REFUSED(linea_surface_light_lines(h.surface.s, 1, &o, 0.5, nullptr, &b.line_count,
                                           nullptr, 0, nullptr, nullptr, 0),
                 LINEA_ERROR_INVALID_ARGUMENT, "point_count");
  EXPECT_REFUSED(linea_surface_light_lines(h.surface.s, 1, &o, 0.5, &b.point_count, nullptr,
                                           nullptr, 0, nullptr, nullptr, 0),
                 LINEA_ERROR_INVALID_ARGUMENT, "line_count");
  // The cube's isophote at 0.5 is one or more closed loops with many points.
  EXPECT_REFUSED(call(h.surface.s, 1, &o, 0.5, 3, 64), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "point_capacity");
  EXPECT_REFUSED(call(h.surface.s, 1, &o, 0.5, 4096, 0), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "line_capacity");
  EXPECT_TRUE(b.untouched_all());
}

TEST(BadInputAnalysis, BSplineLightLines) {
  Handles h;
  LineBuffers b;
  const linea_field_options o = options_of(LINEA_FIELD_ISOPHOTE);
  const auto call = [&](linea_bspline s, const linea_field_options* opt, int32_t samples,
                        double value, size_t point_capacity, size_t line_capacity) {
    return linea_bspline_light_lines(s, opt, samples, value, &b.point_count, &b.line_count,
                                     b.points.data(), point_capacity, b.sizes.data(),
                                     b.closed.data(), line_capacity);
  };
  EXPECT_REFUSED(call(nullptr, &o, 16, -0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.dead_bspline, &o, 16, -0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE,
                 "surface");
  EXPECT_REFUSED(call(h.wrong_bspline(), &o, 16, -0.5, 4096, 64), LINEA_ERROR_INVALID_HANDLE,
                 "surface");
  EXPECT_REFUSED(call(h.bspline.s, nullptr, 16, -0.5, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT,
                 "options");
  EXPECT_REFUSED(call(h.bspline.s, &o, 1, -0.5, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT, "samples");
  EXPECT_REFUSED(call(h.bspline.s, &o, 16, nan, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT, "value");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = o;
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(call(h.bspline.s, &bad, 16, -0.5, 4096, 64), LINEA_ERROR_INVALID_ARGUMENT,
                   bspline_parameter(bad, c.parameter));
  }
  EXPECT_REFUSED(linea_bspline_light_lines(h.bspline.s, &o, 16, -0.5, nullptr, &b.line_count,
                                           nullptr, 0, nullptr, nullptr, 0),
                 LINEA_ERROR_INVALID_ARGUMENT, "point_count");
  EXPECT_REFUSED(linea_bspline_light_lines(h.bspline.s, &o, 16, -0.5, &b.point_count, nullptr,
                                           nullptr, 0, nullptr, nullptr, 0),
                 LINEA_ERROR_INVALID_ARGUMENT, "line_count");
  // The octant's isophote at -0.5 (60 degrees from the pole) is one arc of about 16 points.
  EXPECT_REFUSED(call(h.bspline.s, &o, 16, -0.5, 2, 64), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "point_capacity");
  EXPECT_REFUSED(call(h.bspline.s, &o, 16, -0.5, 4096, 0), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "line_capacity");
  EXPECT_TRUE(b.untouched_all());
}

TEST(BadInputAnalysis, SurfaceFieldStatistics) {
  Handles h;
  const linea_field_options o = options_of(LINEA_FIELD_GAUSSIAN);
  linea_field_statistics st;
  std::memset(&st, 0x5a, sizeof(st));
  st.struct_size = sizeof(st);
  const linea_field_statistics before = st;
  const int32_t region[] = {0, 1, 2};
  EXPECT_REFUSED(linea_surface_field_statistics(nullptr, 1, &o, nullptr, 0, &st),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_statistics(h.dead_surface, 1, &o, nullptr, 0, &st),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_statistics(h.wrong_surface(), 1, &o, nullptr, 0, &st),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 4, &o, nullptr, 0, &st),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, nullptr, nullptr, 0, &st),
                 LINEA_ERROR_INVALID_ARGUMENT, "options");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = o;
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &bad, nullptr, 0, &st),
                   LINEA_ERROR_INVALID_ARGUMENT, c.parameter);
  }
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &o, nullptr, 0, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "statistics");
  linea_field_statistics small = st;
  small.struct_size = 8;
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &o, nullptr, 0, &small),
                 LINEA_ERROR_INVALID_ARGUMENT, "statistics.struct_size");
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &o, region, 0, &st),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex_count");
  const int32_t outside[] = {0, static_cast<int32_t>(h.n)};
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &o, outside, 2, &st),
                 LINEA_ERROR_OUT_OF_RANGE, "vertices[1]");
  const int32_t negative[] = {-1};
  EXPECT_REFUSED(linea_surface_field_statistics(h.surface.s, 1, &o, negative, 1, &st),
                 LINEA_ERROR_OUT_OF_RANGE, "vertices[0]");
  EXPECT_EQ(std::memcmp(&st, &before, sizeof(st)), 0);
}

TEST(BadInputAnalysis, BSplineFieldStatistics) {
  Handles h;
  const linea_field_options o = options_of(LINEA_FIELD_MEAN);
  linea_field_statistics st;
  std::memset(&st, 0x5a, sizeof(st));
  st.struct_size = sizeof(st);
  const linea_field_statistics before = st;
  const auto call = [&](linea_bspline s, const linea_field_options* opt, double u0, double u1,
                        double v0, double v1, int32_t samples, linea_field_statistics* out) {
    return linea_bspline_field_statistics(s, opt, u0, u1, v0, v1, samples, out);
  };
  EXPECT_REFUSED(call(nullptr, &o, 0, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(call(h.dead_bspline, &o, 0, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_HANDLE,
                 "surface");
  EXPECT_REFUSED(call(h.wrong_bspline(), &o, 0, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_HANDLE,
                 "surface");
  EXPECT_REFUSED(call(h.bspline.s, nullptr, 0, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_ARGUMENT,
                 "options");
  for (const OptionsCase& c : option_cases) {
    linea_field_options bad = o;
    c.edit(bad);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(call(h.bspline.s, &bad, 0, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_ARGUMENT,
                   bspline_parameter(bad, c.parameter));
  }
  EXPECT_REFUSED(call(h.bspline.s, &o, nan, 0.5, 0, 1, 4, &st), LINEA_ERROR_INVALID_ARGUMENT, "u0");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 1.5, 0, 1, 4, &st), LINEA_ERROR_OUT_OF_RANGE, "u1");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 0.5, -1, 1, 4, &st), LINEA_ERROR_OUT_OF_RANGE, "v0");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 0.5, 0, nan, 4, &st), LINEA_ERROR_INVALID_ARGUMENT, "v1");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0.5, 0.2, 0, 1, 4, &st), LINEA_ERROR_INVALID_ARGUMENT, "u1");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 0.5, 0.8, 0.2, 4, &st), LINEA_ERROR_INVALID_ARGUMENT,
                 "v1");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 0.5, 0, 1, 1, &st), LINEA_ERROR_INVALID_ARGUMENT,
                 "samples");
  EXPECT_REFUSED(call(h.bspline.s, &o, 0, 0.5, 0, 1, 4, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "statistics");
  EXPECT_EQ(std::memcmp(&st, &before, sizeof(st)), 0);
}

// Every way the new render options can be wrong, for both kinds of surface.
struct RenderCase {
  const char* name;
  void (*edit)(linea_render_options&, const Handles&);
  linea_status status;
  const char* parameter;
};
const RenderCase render_cases[] = {
    {"field 8", [](linea_render_options& o, const Handles&) { set_enum(o.field, 8); },
     LINEA_ERROR_INVALID_ARGUMENT, "options.field"},
    {"lines -1",
     [](linea_render_options& o, const Handles&) {
       o.field = LINEA_FIELD_MEAN;
       o.lines = -1;
     },
     LINEA_ERROR_INVALID_ARGUMENT, "options.lines"},
    {"lines 65",
     [](linea_render_options& o, const Handles&) {
       o.field = LINEA_FIELD_MEAN;
       o.lines = 65;
     },
     LINEA_ERROR_INVALID_ARGUMENT, "options.lines"},
    {"lines without a field", [](linea_render_options& o, const Handles&) { o.lines = 3; },
     LINEA_ERROR_INVALID_ARGUMENT, "options.lines"},
    {"highlight without light",
     [](linea_render_options& o, const Handles&) {
       o.field = LINEA_FIELD_HIGHLIGHT;
       o.light_direction[2] = 0.0;
     },
     LINEA_ERROR_INVALID_ARGUMENT, "options.light_direction"},
    {"deviation without reference",
     [](linea_render_options& o, const Handles&) { o.field = LINEA_FIELD_DEVIATION; },
     LINEA_ERROR_INVALID_ARGUMENT, "options.reference"},
    {"struct_size below the first version",
     [](linea_render_options& o, const Handles&) {
       o.struct_size = offsetof(linea_render_options, reference) - 8;
     },
     LINEA_ERROR_INVALID_ARGUMENT, "options.struct_size"},
};

TEST(BadInputAnalysis, SurfaceRenderNewOptions) {
  Handles h;
  const std::string path = absent_png("surface.png");
  for (const RenderCase& c : render_cases) {
    linea_render_options o;
    ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
    c.edit(o, h);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(linea_surface_render_png(h.surface.s, &o, path.c_str()), c.status, c.parameter);
  }
  linea_render_options o;
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  o.field = LINEA_FIELD_DEVIATION;
  o.reference = h.dead_surface;
  EXPECT_REFUSED(linea_surface_render_png(h.surface.s, &o, path.c_str()),
                 LINEA_ERROR_INVALID_HANDLE, "options.reference");
  o.reference = h.wrong_surface();
  EXPECT_REFUSED(linea_surface_render_png(h.surface.s, &o, path.c_str()),
                 LINEA_ERROR_INVALID_HANDLE, "options.reference");
  o.reference = h.surface.s;
  o.reference_level = 5;
  EXPECT_REFUSED(linea_surface_render_png(h.surface.s, &o, path.c_str()),
                 LINEA_ERROR_OUT_OF_RANGE, "options.reference_level");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(BadInputAnalysis, BSplineRender) {
  Handles h;
  const std::string path = absent_png("bspline.png");
  linea_render_options o;
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  EXPECT_REFUSED(linea_bspline_render_png(nullptr, &o, 16, path.c_str()),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_render_png(h.dead_bspline, &o, 16, path.c_str()),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_render_png(h.wrong_bspline(), &o, 16, path.c_str()),
                 LINEA_ERROR_INVALID_HANDLE, "surface");
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &o, 16, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "path");
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &o, 16, ""), LINEA_ERROR_INVALID_ARGUMENT,
                 "path");
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &o, 1, path.c_str()),
                 LINEA_ERROR_INVALID_ARGUMENT, "samples");
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &o, 4097, path.c_str()),
                 LINEA_ERROR_INVALID_ARGUMENT, "samples");
  for (const RenderCase& c : render_cases) {
    // B-splines refuse DEVIATION itself (below), reference or not.
    if (std::strcmp(c.name, "deviation without reference") == 0) continue;
    linea_render_options bad;
    ASSERT_EQ(linea_render_options_init(&bad), LINEA_OK);
    c.edit(bad, h);
    SCOPED_TRACE(c.name);
    EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &bad, 16, path.c_str()), c.status,
                   c.parameter);
  }
  o.field = LINEA_FIELD_DEVIATION;
  o.reference = h.surface.s;
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &o, 16, path.c_str()),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.field");
  linea_render_options nan_options;
  ASSERT_EQ(linea_render_options_init(&nan_options), LINEA_OK);
  nan_options.camera_target[1] = nan;
  EXPECT_REFUSED(linea_bspline_render_png(h.bspline.s, &nan_options, 16, path.c_str()),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.camera_target[1]");
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
