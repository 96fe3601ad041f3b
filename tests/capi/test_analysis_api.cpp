// C API tests of surface analysis and pictures: limit curvature, render options and PNG rendering.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::TestMesh;

using linea::test::create;
using linea::test::SurfaceGuard;

std::size_t vertex_count(linea_surface s, int32_t level) {
  size_t count = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &count, nullptr, nullptr), LINEA_OK);
  return count;
}

std::string message() { return linea_last_error_message(); }

// A fresh path in the temporary directory, removed when the test ends.
struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             (std::string("linea_test_analysis_") + name)) {
    std::filesystem::remove(path);
  }
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  std::string str() const { return path.string(); }
};

std::vector<unsigned char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(LimitCurvatureApi, FlatGridIsZeroEverywhere) {
  SurfaceGuard g{create(linea::test::flat_grid(4, 3))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  for (int32_t level = 0; level <= 2; ++level) {
    const std::size_t n = vertex_count(g.s, level);
    std::vector<double> k(n, 1.0), h(n, 1.0);
    ASSERT_EQ(linea_surface_limit_curvature(g.s, level, k.data(), h.data(), n), LINEA_OK)
        << message();
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(k[i], 0.0, 1e-12) << "level " << level << " vertex " << i;
      EXPECT_NEAR(h[i], 0.0, 1e-12) << "level " << level << " vertex " << i;
    }
  }
}

TEST(LimitCurvatureApi, QuadraticHeightGridMatchesTheParaboloid) {
  // z = a x^2 + b y^2 on control points: a uniform B-spline reproduces quadratics up to a
  // constant offset, so away from the boundary the limit surface is that paraboloid, shifted.
  const double a = 0.15, b = 0.05;
  const int n = 8;
  SurfaceGuard g{create(linea::test::grid(n, n, [&](int i, int j) {
    const double x = i - n / 2, y = j - n / 2;
    return a * x * x + b * y * y;
  }))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const std::size_t count = vertex_count(g.s, 2);
  std::vector<double> p(3 * count), k(count), h(count);
  ASSERT_EQ(linea_surface_limit_points(g.s, 2, p.data(), nullptr, count), LINEA_OK);
  ASSERT_EQ(linea_surface_limit_curvature(g.s, 2, k.data(), h.data(), count), LINEA_OK)
      << message();
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double px = p[3 * i], py = p[3 * i + 1];
    if (px < 2.0 || px > n - 2.0 || py < 2.0 || py > n - 2.0) continue;  // interior only
    const double x = px - n / 2, y = py - n / 2;
    const double fx = 2 * a * x, fy = 2 * b * y, fxx = 2 * a, fyy = 2 * b;
    const double w = 1 + fx * fx + fy * fy;
    const double gaussian = fxx * fyy / (w * w);
    const double mean = ((1 + fy * fy) * fxx + (1 + fx * fx) * fyy) / (2 * std::pow(w, 1.5));
    EXPECT_NEAR(k[i], gaussian, 1e-6) << "vertex " << i << " at " << px << ", " << py;
    EXPECT_NEAR(h[i], mean, 1e-6) << "vertex " << i << " at " << px << ", " << py;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(LimitCurvatureApi, OneBufferIsEnough) {
  SurfaceGuard g{create(linea::test::cube())};
  const std::size_t n = vertex_count(g.s, 0);
  std::vector<double> k(n), h(n);
  ASSERT_EQ(linea_surface_limit_curvature(g.s, 0, k.data(), nullptr, n), LINEA_OK);
  ASSERT_EQ(linea_surface_limit_curvature(g.s, 0, nullptr, h.data(), n), LINEA_OK);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_GT(k[i], 0.0);  // a convex closed surface
    EXPECT_NE(h[i], 0.0);
  }
}

TEST(LimitCurvatureApi, BadArguments) {
  SurfaceGuard g{create(linea::test::cube())};
  const std::size_t n = vertex_count(g.s, 0);
  std::vector<double> k(n, 7.0), h(n, 7.0);
  EXPECT_EQ(linea_surface_limit_curvature(nullptr, 0, k.data(), h.data(), n),
            LINEA_ERROR_INVALID_HANDLE);
  EXPECT_NE(message().find("surface"), std::string::npos) << message();
  EXPECT_EQ(linea_surface_limit_curvature(g.s, 1, k.data(), h.data(), n), LINEA_ERROR_OUT_OF_RANGE);
  EXPECT_NE(message().find("level"), std::string::npos) << message();
  EXPECT_EQ(linea_surface_limit_curvature(g.s, -1, k.data(), h.data(), n),
            LINEA_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(linea_surface_limit_curvature(g.s, 0, nullptr, nullptr, n),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("gaussian"), std::string::npos) << message();
  EXPECT_EQ(linea_surface_limit_curvature(g.s, 0, k.data(), h.data(), n - 1),
            LINEA_ERROR_BUFFER_TOO_SMALL);
  EXPECT_NE(message().find("capacity"), std::string::npos) << message();
  for (std::size_t i = 0; i < n; ++i) {  // a failure wrote nothing
    EXPECT_EQ(k[i], 7.0);
    EXPECT_EQ(h[i], 7.0);
  }
}

TEST(RenderOptionsApi, Defaults) {
  linea_render_options o;
  std::memset(&o, 0xab, sizeof(o));
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  EXPECT_EQ(o.struct_size, sizeof(o));
  EXPECT_EQ(o.width, 800);
  EXPECT_EQ(o.height, 600);
  EXPECT_EQ(o.level, -1);
  EXPECT_EQ(o.field, LINEA_FIELD_NONE);
  EXPECT_EQ(o.range, 0.0);
  EXPECT_EQ(o.stripes, 0);
  EXPECT_EQ(o.light_direction[2], 1.0);
  EXPECT_EQ(o.wireframe, 0);
  EXPECT_NE(o.auto_frame, 0);
  EXPECT_EQ(o.field_of_view, 35.0);
  EXPECT_EQ(linea_render_options_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("options"), std::string::npos) << message();
}

TEST(RenderPngApi, CubeIsDeterministicPng) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 3), LINEA_OK);
  linea_render_options o;
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  o.width = 160;
  o.height = 120;
  o.field = LINEA_FIELD_MEAN;
  o.wireframe = 1;
  TempFile first("cube1.png"), second("cube2.png");
  ASSERT_EQ(linea_surface_render_png(g.s, &o, first.str().c_str()), LINEA_OK) << message();
  ASSERT_EQ(linea_surface_render_png(g.s, &o, second.str().c_str()), LINEA_OK) << message();
  const std::vector<unsigned char> bytes = read_bytes(first.path);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(std::memcmp(bytes.data(), signature, 8), 0);
  EXPECT_EQ(bytes, read_bytes(second.path));
}

TEST(RenderPngApi, EveryFieldRenders) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const linea_field fields[] = {LINEA_FIELD_NONE, LINEA_FIELD_GAUSSIAN, LINEA_FIELD_MEAN,
                                LINEA_FIELD_ISOPHOTE, LINEA_FIELD_REFLECTION,
                                LINEA_FIELD_HIGHLIGHT, LINEA_FIELD_SILHOUETTE};
  for (const linea_field field : fields) {
    for (int32_t stripes = 0; stripes <= (field == LINEA_FIELD_NONE ? 0 : 1); ++stripes) {
      linea_render_options o;
      ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
      o.width = 64;
      o.height = 48;
      o.level = 1;
      o.field = field;
      o.stripes = stripes;
      o.light_direction[0] = 0.3;
      TempFile file("field.png");
      EXPECT_EQ(linea_surface_render_png(g.s, &o, file.str().c_str()), LINEA_OK)
          << "field " << field << " stripes " << stripes << ": " << message();
      EXPECT_TRUE(std::filesystem::exists(file.path));
    }
  }
  TempFile file("defaults.png");
  EXPECT_EQ(linea_surface_render_png(g.s, nullptr, file.str().c_str()), LINEA_OK) << message();
}

TEST(RenderPngApi, BadArgumentsWriteNoFile) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  TempFile file("bad.png");
  const std::string path = file.str();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  struct Case {
    const char* name;
    void (*edit)(linea_render_options&);
    linea_status status;
    const char* parameter;
  };
  const Case cases[] = {
      {"width 0", [](linea_render_options& o) { o.width = 0; }, LINEA_ERROR_INVALID_ARGUMENT,
       "options.width"},
      {"width 8193", [](linea_render_options& o) { o.width = 8193; }, LINEA_ERROR_INVALID_ARGUMENT,
       "options.width"},
      {"height -1", [](linea_render_options& o) { o.height = -1; }, LINEA_ERROR_INVALID_ARGUMENT,
       "options.height"},
      {"level 2", [](linea_render_options& o) { o.level = 2; }, LINEA_ERROR_OUT_OF_RANGE,
       "options.level"},
      {"level -2", [](linea_render_options& o) { o.level = -2; }, LINEA_ERROR_OUT_OF_RANGE,
       "options.level"},
      {"field 8",
       [](linea_render_options& o) {
         const int32_t bad = 8;
         std::memcpy(&o.field, &bad, sizeof(bad));
       },
       LINEA_ERROR_INVALID_ARGUMENT, "options.field"},
      {"field -1",
       [](linea_render_options& o) {
         const int32_t bad = -1;
         std::memcpy(&o.field, &bad, sizeof(bad));
       },
       LINEA_ERROR_INVALID_ARGUMENT, "options.field"},
      {"stripes without field", [](linea_render_options& o) { o.stripes = 1; },
       LINEA_ERROR_INVALID_ARGUMENT, "options.stripes"},
      {"struct_size", [](linea_render_options& o) { o.struct_size = 8; },
       LINEA_ERROR_INVALID_ARGUMENT, "options.struct_size"},
      {"zero light",
       [](linea_render_options& o) {
         o.field = LINEA_FIELD_ISOPHOTE;
         o.light_direction[2] = 0.0;
       },
       LINEA_ERROR_INVALID_ARGUMENT, "options.light_direction"},
      {"field of view 0", [](linea_render_options& o) { o.field_of_view = 0.0; },
       LINEA_ERROR_INVALID_ARGUMENT, "options.field_of_view"},
      {"field of view 180", [](linea_render_options& o) { o.field_of_view = 180.0; },
       LINEA_ERROR_INVALID_ARGUMENT, "options.field_of_view"},
      {"camera at target",
       [](linea_render_options& o) {
         for (int i = 0; i < 3; ++i) o.camera_position[i] = o.camera_target[i];
       },
       LINEA_ERROR_INVALID_ARGUMENT, "options.camera_position"},
      {"zero up",
       [](linea_render_options& o) {
         for (double& c : o.camera_up) c = 0.0;
       },
       LINEA_ERROR_INVALID_ARGUMENT, "options.camera_up"},
  };
  for (const Case& c : cases) {
    linea_render_options o;
    ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
    c.edit(o);
    EXPECT_EQ(linea_surface_render_png(g.s, &o, path.c_str()), c.status) << c.name;
    EXPECT_NE(message().find(c.parameter), std::string::npos) << c.name << ": " << message();
    EXPECT_FALSE(std::filesystem::exists(file.path)) << c.name;
  }

  // NaN in every double of the options.
  linea_render_options defaults;
  ASSERT_EQ(linea_render_options_init(&defaults), LINEA_OK);
  const std::pair<const char*, double linea_render_options::*> scalars[] = {
      {"options.range", &linea_render_options::range},
      {"options.field_of_view", &linea_render_options::field_of_view}};
  for (const auto& [name, member] : scalars) {
    linea_render_options o = defaults;
    o.*member = nan;
    EXPECT_EQ(linea_surface_render_png(g.s, &o, path.c_str()), LINEA_ERROR_INVALID_ARGUMENT) << name;
    EXPECT_NE(message().find(name), std::string::npos) << message();
    EXPECT_FALSE(std::filesystem::exists(file.path)) << name;
  }
  const std::pair<const char*, double (linea_render_options::*)[3]> vectors[] = {
      {"options.light_direction", &linea_render_options::light_direction},
      {"options.light_point", &linea_render_options::light_point},
      {"options.camera_position", &linea_render_options::camera_position},
      {"options.camera_target", &linea_render_options::camera_target},
      {"options.camera_up", &linea_render_options::camera_up}};
  for (const auto& [name, member] : vectors) {
    for (int i = 0; i < 3; ++i) {
      linea_render_options o = defaults;
      (o.*member)[i] = nan;
      EXPECT_EQ(linea_surface_render_png(g.s, &o, path.c_str()), LINEA_ERROR_INVALID_ARGUMENT)
          << name << "[" << i << "]";
      EXPECT_NE(message().find(name), std::string::npos) << message();
      EXPECT_FALSE(std::filesystem::exists(file.path)) << name;
    }
  }

  EXPECT_EQ(linea_surface_render_png(nullptr, &defaults, path.c_str()), LINEA_ERROR_INVALID_HANDLE);
  EXPECT_NE(message().find("surface"), std::string::npos) << message();
  EXPECT_EQ(linea_surface_render_png(g.s, &defaults, nullptr), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("path"), std::string::npos) << message();
  EXPECT_EQ(linea_surface_render_png(g.s, &defaults, ""), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("path"), std::string::npos) << message();
  EXPECT_FALSE(std::filesystem::exists(file.path));

  // An unwritable path is an I/O error.
  const std::string missing_dir =
      (std::filesystem::temp_directory_path() / "linea_no_such_dir" / "x.png").string();
  EXPECT_EQ(linea_surface_render_png(g.s, &defaults, missing_dir.c_str()), LINEA_ERROR_IO);
}

}  // namespace
