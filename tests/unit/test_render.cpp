// Unit tests of the software rasteriser and PNG output: coverage, colours, determinism, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/render/colour_map.h"
#include "core/render/png_writer.h"
#include "core/render/rasteriser.h"
#include "support/core_meshes.h"

// stb is header-only on Debian (libstb-dev): this test decodes PNGs with it.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace linea::render {
namespace {

constexpr double pi = 3.14159265358979323846;

template <typename F>
void expect_error_naming(F f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no Error thrown, expected one naming " << name;
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();
  }
}

// A unit UV sphere as core mesh data.
mesh::MeshData uv_sphere(int rings, int segments) { return test::to_mesh_data(test::uv_sphere(rings, segments)); }

// The flat 4 x 4 grid z = 0 seen from straight above, framed automatically.
RenderOptions top_view(int width, int height) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.camera.position = {2, 2, 10};
  options.camera.target = {2, 2, 0};
  options.camera.up = {0, 1, 0};
  return options;
}

Scene flat_plane() {
  Scene scene;
  scene.mesh = test::to_mesh_data(test::flat_grid(4, 4));
  return scene;
}

TEST(Render, SphereCoversTheProjectedDisc) {
  Scene scene;
  scene.mesh = uv_sphere(96, 192);
  RenderOptions options;
  options.width = 400;
  options.height = 400;
  options.auto_frame = false;
  options.camera = {{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40.0};
  const Image image = render(scene, options);
  const Rgb background{255, 255, 255};
  int covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) covered += image.at(x, y) != background;
  // The tangent cone of half-angle asin(1/4) meets the image plane in a circle.
  const double focal = 200.0 / std::tan(20.0 * pi / 180.0);
  const double radius = focal * std::tan(std::asin(0.25));
  const double disc = pi * radius * radius;
  EXPECT_NEAR(covered, disc, 0.02 * disc);
  // The centre faces the headlight: full Lambert, the surface colour itself.
  const Rgb centre = image.at(200, 200);
  EXPECT_EQ(centre.r, 204);
  EXPECT_EQ(centre.g, 204);
  EXPECT_EQ(centre.b, 204);
}

TEST(Render, AutomaticFramingFitsTheBoundingSphere) {
  Scene scene;
  scene.mesh = uv_sphere(32, 64);
  for (double& c : scene.mesh.positions) c = 5.0 + 3.0 * c;  // radius 3 about (5, 5, 5)
  RenderOptions options;
  options.width = 300;
  options.height = 200;
  const Image image = render(scene, options);
  const Rgb background{255, 255, 255};
  EXPECT_NE(image.at(150, 100), background);  // centred
  for (int y = 0; y < image.height; ++y) {      // with a free margin on every side
    EXPECT_EQ(image.at(0, y), background);
    EXPECT_EQ(image.at(image.width - 1, y), background);
  }
  for (int x = 0; x < image.width; ++x) {
    EXPECT_EQ(image.at(x, 0), background);
    EXPECT_EQ(image.at(x, image.height - 1), background);
  }
}

TEST(Render, ZeroFieldIsGreenAndTheSignsAreBlueAndRed) {
  Scene scene = flat_plane();
  scene.shading = Shading::field;
  scene.field.assign(scene.mesh.vertex_count(), 0.0);
  const Image zero = render(scene, top_view(101, 81));
  EXPECT_EQ(zero.at(50, 40), (Rgb{0, 255, 0}));
  EXPECT_EQ(diverging_colour(0.0, 1.0), (Colour{0.0, 1.0, 0.0}));
  EXPECT_EQ(diverging_colour(-2.0, 1.0), (Colour{0.0, 0.0, 1.0}));
  EXPECT_EQ(diverging_colour(1.0, 1.0), (Colour{1.0, 0.0, 0.0}));

  for (std::size_t v = 0; v < scene.field.size(); ++v) scene.field[v] = scene.mesh.positions[3 * v] - 2.0;
  const Image signed_field = render(scene, top_view(101, 81));
  const Rgb right = signed_field.at(65, 40), left = signed_field.at(35, 40);  // +x is to the right
  EXPECT_GT(right.r, 100);
  EXPECT_EQ(right.b, 0);
  EXPECT_GT(left.b, 100);
  EXPECT_EQ(left.r, 0);
}

TEST(Render, StripesAndWireframe) {
  Scene scene = flat_plane();
  scene.shading = Shading::stripes;
  scene.stripe_period = 1.0;
  for (std::size_t v = 0; v < scene.mesh.vertex_count(); ++v) scene.field.push_back(scene.mesh.positions[3 * v]);
  // A wire across the middle of the plane, slightly above it, along y.
  scene.wireframe.positions = {2.5, -1.0, 0.01, 2.5, 5.0, 0.01};
  scene.wireframe.edges = {0, 1};
  scene.wireframe.colour = {1.0, 0.0, 0.0};
  const RenderOptions options = top_view(200, 200);
  const Image image = render(scene, options);
  // x in [2, 3) is an even band (white), [1, 2) odd (black); the wire is red at x = 2.5.
  const Rgb black{0, 0, 0}, red{255, 0, 0};
  int reds = 0, columns_found = 0;
  for (int x = 0; x < image.width; ++x) reds += image.at(x, 100) == red;
  EXPECT_GE(reds, 1);
  EXPECT_LE(reds, 2);
  for (int x = 0; x < image.width; ++x) {
    if (image.at(x, 100) == black) ++columns_found;
  }
  EXPECT_GT(columns_found, 20);
  // A wire below the plane is hidden.
  scene.wireframe.positions = {2.5, -1.0, -1.0, 2.5, 5.0, -1.0};
  const Image hidden = render(scene, options);
  for (int x = 0; x < hidden.width; ++x) EXPECT_NE(hidden.at(x, 100), red);
  EXPECT_EQ(stripe_colour(2.5, 1.0), (Colour{1, 1, 1}));
  EXPECT_EQ(stripe_colour(1.5, 1.0), (Colour{0, 0, 0}));
  EXPECT_EQ(stripe_colour(-0.5, 1.0), (Colour{0, 0, 0}));
}

TEST(Render, SameSceneGivesTheSameBytesAndThePngRoundTrips) {
  Scene scene;
  scene.mesh = uv_sphere(24, 48);
  scene.shading = Shading::field;
  for (std::size_t v = 0; v < scene.mesh.vertex_count(); ++v) scene.field.push_back(scene.mesh.positions[3 * v + 2]);
  RenderOptions options;
  options.width = 120;
  options.height = 90;
  const Image first = render(scene, options);
  const Image second = render(scene, options);
  EXPECT_EQ(first.rgb, second.rgb);
  const std::vector<uint8_t> png = encode_png(first);
  EXPECT_EQ(png, encode_png(second));
  const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GT(png.size(), 8u);
  EXPECT_TRUE(std::equal(signature, signature + 8, png.begin()));

  int w = 0, h = 0, channels = 0;
  unsigned char* decoded = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &channels, 3);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(w, 120);
  EXPECT_EQ(h, 90);
  EXPECT_TRUE(std::equal(first.rgb.begin(), first.rgb.end(), decoded));
  stbi_image_free(decoded);
}

TEST(Render, RejectsBadInputNamingTheParameter) {
  const Scene plane = flat_plane();
  expect_error_naming([] { render(Scene{}, RenderOptions{}); }, "mesh");
  Scene nan = plane;
  nan.mesh.positions[7] = NAN;
  expect_error_naming([&] { render(nan, RenderOptions{}); }, "mesh.positions");
  RenderOptions options;
  options.width = 0;
  expect_error_naming([&] { render(plane, options); }, "width");
  options.width = 10;
  options.height = 0;
  expect_error_naming([&] { render(plane, options); }, "height");
  Scene short_field = plane;
  short_field.shading = Shading::field;
  short_field.field = {1.0, 2.0};
  expect_error_naming([&] { render(short_field, RenderOptions{}); }, "field");
  RenderOptions camera;
  camera.auto_frame = false;
  camera.camera.target = camera.camera.position;
  expect_error_naming([&] { render(plane, camera); }, "camera");
  Scene wire = plane;
  wire.wireframe.positions = {0, 0, 0};
  wire.wireframe.edges = {0, 1};
  expect_error_naming([&] { render(wire, RenderOptions{}); }, "wireframe.edges");
  expect_error_naming([] { encode_png(Image{}); }, "image");
  expect_error_naming([&] { write_png(render(plane, top_view(4, 4)), "/nonexistent-dir/x.png"); }, "path");
}

}  // namespace
}  // namespace linea::render
