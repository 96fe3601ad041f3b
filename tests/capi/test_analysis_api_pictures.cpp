// C API tests of the new pictures: deviation maps, light lines over a map, B-spline renders,
// and render options from an older, smaller header.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/capi_bsplines.h"
#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

// stb is header-only on Debian (libstb-dev): these tests decode the PNGs with it.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace {

using linea::test::BSplineGuard;
using linea::test::create;
using linea::test::SurfaceGuard;

std::string message() { return linea_last_error_message(); }

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[3 * (y * width + x)]; }
  int count_dark() const {
    int dark = 0;
    for (std::size_t i = 0; i < rgb.size(); i += 3)
      if (rgb[i] < 40 && rgb[i + 1] < 40 && rgb[i + 2] < 40) ++dark;
    return dark;
  }
};

std::vector<unsigned char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Renders through `call` into a temporary file and decodes it.
template <typename Call>
Picture render(const std::string& name, Call call, std::vector<unsigned char>* bytes = nullptr) {
  const auto path =
      std::filesystem::temp_directory_path() / ("linea_test_analysis_pictures_" + name);
  std::filesystem::remove(path);
  EXPECT_EQ(call(path.string().c_str()), LINEA_OK) << message();
  const std::vector<unsigned char> png = read_bytes(path);
  std::filesystem::remove(path);
  if (bytes) *bytes = png;
  Picture p;
  int channels = 0;
  unsigned char* decoded = stbi_load_from_memory(png.data(), static_cast<int>(png.size()),
                                                 &p.width, &p.height, &channels, 3);
  EXPECT_NE(decoded, nullptr) << name;
  if (decoded) {
    p.rgb.assign(decoded, decoded + 3 * p.width * p.height);
    stbi_image_free(decoded);
  }
  return p;
}

// Looking straight down at the 4 x 3 flat grid, auto framed.
linea_render_options top_view(linea_field field) {
  linea_render_options o;
  EXPECT_EQ(linea_render_options_init(&o), LINEA_OK);
  o.width = 80;
  o.height = 60;
  o.field = field;
  const double eye[3] = {2.0, 1.5, 10.0}, target[3] = {2.0, 1.5, 0.0}, up[3] = {0.0, 1.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    o.camera_position[i] = eye[i];
    o.camera_target[i] = target[i];
    o.camera_up[i] = up[i];
  }
  return o;
}

TEST(DeviationPicture, ItselfIsGreenATranslatedCopyIsRed) {
  SurfaceGuard plane{create(linea::test::flat_grid(4, 3))};
  linea::test::TestMesh moved_mesh = linea::test::flat_grid(4, 3);
  for (std::size_t i = 2; i < moved_mesh.positions.size(); i += 3) moved_mesh.positions[i] += 0.3;
  SurfaceGuard moved{create(moved_mesh)};
  linea_render_options o = top_view(LINEA_FIELD_DEVIATION);
  o.range = 0.3;
  o.reference = plane.s;
  const Picture same = render("same.png", [&](const char* path) {
    return linea_surface_render_png(plane.s, &o, path);
  });
  const unsigned char* c = same.at(40, 30);
  EXPECT_GT(c[1], 100) << "green";
  EXPECT_LT(c[0], 20);
  EXPECT_LT(c[2], 20);
  const Picture apart = render("apart.png", [&](const char* path) {
    return linea_surface_render_png(moved.s, &o, path);
  });
  c = apart.at(40, 30);
  EXPECT_GT(c[0], 100) << "red: 0.3 away, the top of the range";
  EXPECT_LT(c[1], 20);
  EXPECT_LT(c[2], 20);
}

TEST(LightLinesPicture, LinesAreDrawnOnlyWhenAsked) {
  SurfaceGuard plane{create(linea::test::flat_grid(4, 3))};
  linea_render_options o = top_view(LINEA_FIELD_HIGHLIGHT);
  // B = x through (0, 1.5, 0): the highlight field is y - 1.5, its zero line y = 1.5.
  o.light_direction[0] = 1.0;
  o.light_direction[2] = 0.0;
  o.light_point[1] = 1.5;
  const Picture plain = render("plain.png", [&](const char* path) {
    return linea_surface_render_png(plane.s, &o, path);
  });
  o.lines = 1;
  const Picture lined = render("lined.png", [&](const char* path) {
    return linea_surface_render_png(plane.s, &o, path);
  });
  EXPECT_EQ(plain.count_dark(), 0);
  EXPECT_GT(lined.count_dark(), 20);  // one line across the picture
  // It crosses the middle row of the picture (y = 1.5 is the picture's centre line).
  int dark_in_middle = 0;
  for (int y = 28; y <= 32; ++y) {
    const unsigned char* c = lined.at(40, y);
    if (c[0] < 40 && c[1] < 40 && c[2] < 40) ++dark_in_middle;
  }
  EXPECT_GT(dark_in_middle, 0);
}

TEST(BSplinePicture, SphereOctantGaussianIsRedAndDeterministic) {
  BSplineGuard g{linea::test::sphere_octant(1.0)};
  linea_render_options o;
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  o.width = 80;
  o.height = 80;
  o.field = LINEA_FIELD_GAUSSIAN;
  o.range = 1.0;  // K = 1 everywhere: the top of the range
  const double eye[3] = {3.0, 3.0, 3.0};
  for (int i = 0; i < 3; ++i) o.camera_position[i] = eye[i];
  const Picture p = render("octant.png", [&](const char* path) {
    return linea_bspline_render_png(g.s, &o, 32, path);
  });
  const unsigned char* c = p.at(40, 40);  // the octant's middle, looking along (1, 1, 1)
  EXPECT_GT(c[0], 100) << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
  EXPECT_LT(c[1], 20);
  EXPECT_LT(c[2], 20);
  EXPECT_EQ(p.count_dark(), 0);
  // The control net drawn over it, twice: dark edges, the same bytes.
  o.wireframe = 1;
  std::vector<unsigned char> first, second;
  const Picture net = render("octant1.png", [&](const char* path) {
    return linea_bspline_render_png(g.s, &o, 32, path);
  }, &first);
  render("octant2.png", [&](const char* path) {
    return linea_bspline_render_png(g.s, &o, 32, path);
  }, &second);
  EXPECT_EQ(first, second);
  EXPECT_GT(net.count_dark(), 20);
}

TEST(RenderOptionsGrowth, AnOlderSmallerStructIsAccepted) {
  SurfaceGuard g{create(linea::test::cube())};
  linea_render_options o;
  ASSERT_EQ(linea_render_options_init(&o), LINEA_OK);
  o.width = 32;
  o.height = 24;
  o.field = LINEA_FIELD_MEAN;
  // The first version of the struct ended before `reference`: the rest is not read.
  o.struct_size = offsetof(linea_render_options, reference);
  o.lines = 99;
  const Picture p = render("old.png", [&](const char* path) {
    return linea_surface_render_png(g.s, &o, path);
  });
  EXPECT_EQ(p.width, 32);
  EXPECT_EQ(p.height, 24);
}

}  // namespace
