// Unit tests of surface interrogation: limit curvature, light lines and level sets, deviation, statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/analysis/deviation.h"
#include "core/analysis/light_lines.h"
#include "core/analysis/limit_curvature.h"
#include "core/analysis/statistics.h"
#include "core/error.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"

namespace linea::analysis {
namespace {

constexpr double pi = 3.14159265358979323846;

double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(dot3(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// Expects `f()` to throw linea::Error whose message starts with `name`.
template <typename F>
void expect_error_naming(F f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no Error thrown, expected one naming " << name;
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();
  }
}

// A (2k+1) x (2k+1)-vertex grid centred on the origin with z = height(x, y).
template <typename Height>
subdiv::Surface centred_grid(int k, Height height) {
  const int n = 2 * k;
  auto m = test::grid(n, n, [&](int i, int j) { return height(i - k, j - k); });
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    m.positions[3 * v] -= k;
    m.positions[3 * v + 1] -= k;
  }
  return subdiv::Surface(test::to_mesh_data(m), {});
}

// Faces of an n x n grid whose one-ring stays off the boundary: there the
// limit is an exact bicubic B-spline patch.
std::vector<int32_t> interior_faces(int n) {
  std::vector<int32_t> faces;
  for (int j = 2; j < n - 2; ++j)
    for (int i = 2; i < n - 2; ++i) faces.push_back(j * n + i);
  return faces;
}

// Curvature of the graph z = f(x, y) from its derivatives, with the upward normal.
struct GraphCurvature {
  double gaussian;
  double mean;
};
GraphCurvature graph_curvature(double fx, double fy, double fxx, double fxy, double fyy) {
  const double w = 1.0 + fx * fx + fy * fy;
  return {(fxx * fyy - fxy * fxy) / (w * w),
          ((1.0 + fy * fy) * fxx - 2.0 * fx * fy * fxy + (1.0 + fx * fx) * fyy) / (2.0 * std::pow(w, 1.5))};
}

TEST(LimitCurvature, PlanarGridIsFlat) {
  const subdiv::Surface s = centred_grid(4, [](int, int) { return 0.0; });
  const LimitCurvature curvature(s);
  for (int32_t face = 0; face < 64; ++face) {
    for (double u : {0.0, 0.3, 1.0}) {
      const CurvatureSample c = curvature.at(face, u, 0.7);
      ASSERT_TRUE(c.regular);
      EXPECT_NEAR(c.gaussian, 0.0, 1e-12);
      EXPECT_NEAR(c.mean, 0.0, 1e-12);
      EXPECT_NEAR(std::abs(c.normal[2]), 1.0, 1e-12);
    }
  }
}

// Bicubic B-splines reproduce quadratics: control points on z = a x^2 + b y^2
// give the limit z = a x^2 + b y^2 + (a + b) / 3 in the interior, whose
// curvature does not depend on the shift.
TEST(LimitCurvature, QuadraticGridMatchesParaboloidExactly) {
  const double a = 0.15, b = 0.05;
  const subdiv::Surface s = centred_grid(4, [&](int x, int y) { return a * x * x + b * y * y; });
  const LimitCurvature curvature(s);
  for (int32_t face : interior_faces(8)) {
    for (double u : {0.0, 0.25, 0.8})
      for (double v : {0.1, 0.5, 1.0}) {
        const CurvatureSample c = curvature.at(face, u, v);
        const double x = c.position[0], y = c.position[1];
        const GraphCurvature expected = graph_curvature(2 * a * x, 2 * b * y, 2 * a, 0.0, 2 * b);
        const double side = c.normal[2] > 0.0 ? 1.0 : -1.0;
        EXPECT_NEAR(c.gaussian, expected.gaussian, 1e-9);
        EXPECT_NEAR(c.mean, side * expected.mean, 1e-9);
        EXPECT_NEAR(c.k1 * c.k2, c.gaussian, 1e-12);
        EXPECT_NEAR(c.position[2], a * x * x + b * y * y + (a + b) / 3.0, 1e-9);
      }
  }
  // At the apex the principal directions are the axes: 2a along x, 2b along y.
  const std::vector<CurvatureSample> vertices = curvature.at_vertices();
  ASSERT_EQ(vertices.size(), 81u);
  const CurvatureSample& apex = vertices[4 * 9 + 4];
  EXPECT_NEAR(apex.gaussian, 4 * a * b, 1e-9);
  const bool up = apex.normal[2] > 0.0;
  const Vec3& along_x = up ? apex.direction1 : apex.direction2;
  EXPECT_NEAR(std::abs(along_x[0]), 1.0, 1e-9);
  EXPECT_NEAR(up ? apex.k1 : -apex.k2, 2 * a, 1e-9);
  EXPECT_NEAR(std::abs(dot3(apex.direction1, apex.direction2)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(dot3(apex.direction1, apex.normal)), 0.0, 1e-12);
}

TEST(LimitCurvature, SaddleGridMatchesExactly) {
  const subdiv::Surface s = centred_grid(4, [](int x, int y) { return 1.0 * x * y; });
  const LimitCurvature curvature(s);
  for (int32_t face : interior_faces(8)) {
    for (double u : {0.2, 0.9})
      for (double v : {0.0, 0.6}) {
        const CurvatureSample c = curvature.at(face, u, v);
        const double x = c.position[0], y = c.position[1];
        EXPECT_NEAR(c.position[2], x * y, 1e-9);
        const double w = 1.0 + x * x + y * y;
        EXPECT_NEAR(c.gaussian, -1.0 / (w * w), 1e-9);
        const double side = c.normal[2] > 0.0 ? 1.0 : -1.0;
        EXPECT_NEAR(c.mean, side * graph_curvature(y, x, 0.0, 1.0, 0.0).mean, 1e-9);
      }
  }
}

TEST(LimitCurvature, RefinedLevelVerticesKeepTheLimitCurvature) {
  const double a = 0.1, b = -0.07;
  subdiv::Surface s = centred_grid(4, [&](int x, int y) { return a * x * x + b * y * y; });
  s.refine(2);
  const LimitCurvature curvature(s, 2);
  const std::vector<CurvatureSample> samples = curvature.at_vertices();
  ASSERT_EQ(samples.size(), s.level_vertex_count(2));
  int checked = 0;
  for (const CurvatureSample& c : samples) {
    const double x = c.position[0], y = c.position[1];
    if (std::abs(x) > 1.5 || std::abs(y) > 1.5) continue;  // the exact interior only
    const GraphCurvature expected = graph_curvature(2 * a * x, 2 * b * y, 2 * a, 0.0, 2 * b);
    EXPECT_NEAR(c.gaussian, expected.gaussian, 1e-9);
    EXPECT_NEAR(std::abs(c.mean), std::abs(expected.mean), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// Control points on a cylinder of radius R about the x axis: the limit is a
// slightly thinner tube (a cubic B-spline circle approximation), straight
// along x, so K = 0 and |H| ~ 1 / (2 R) within a few per cent.
TEST(LimitCurvature, CylinderGridIsNearlyACylinder) {
  const double radius = 2.0;
  const int nx = 8, around = 16;
  test::TestMesh m;
  for (int j = 0; j < around; ++j) {
    const double t = 2 * pi * j / around;
    for (int i = 0; i <= nx; ++i) m.add_vertex(i, radius * std::cos(t), radius * std::sin(t));
  }
  for (int j = 0; j < around; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int32_t a = j * (nx + 1) + i, b = ((j + 1) % around) * (nx + 1) + i;
      m.add_face({a, a + 1, b + 1, b});
    }
  }
  const subdiv::Surface s(test::to_mesh_data(m), {});
  const LimitCurvature curvature(s);
  for (int j = 0; j < around; ++j) {
    for (int i = 2; i < nx - 2; ++i) {
      const CurvatureSample c = curvature.at(j * nx + i, 0.5, 0.3);
      EXPECT_NEAR(c.gaussian, 0.0, 1e-9);
      EXPECT_NEAR(std::abs(c.mean), 1.0 / (2.0 * radius), 0.05 / (2.0 * radius));
      // The curved direction goes around the tube, the straight one along it.
      const Vec3& straight = std::abs(c.k1) < std::abs(c.k2) ? c.direction1 : c.direction2;
      EXPECT_NEAR(std::abs(straight[0]), 1.0, 1e-9);
    }
  }
}

TEST(LimitCurvature, RejectsBadLevelFaceAndParameters) {
  const subdiv::Surface s = centred_grid(2, [](int, int) { return 0.0; });
  expect_error_naming([&] { LimitCurvature(s, 1); }, "level");
  const LimitCurvature curvature(s);
  expect_error_naming([&] { curvature.at(99, 0.5, 0.5); }, "face");
  expect_error_naming([&] { curvature.at(0, 1.5, 0.5); }, "u, v");
  expect_error_naming([&] { curvature.at(0, NAN, 0.5); }, "u, v");
}

// A unit UV sphere as core mesh data.
mesh::MeshData uv_sphere(int rings, int segments) { return test::to_mesh_data(test::uv_sphere(rings, segments)); }

TEST(LightLines, IsophotesOfASphereAreCirclesAtTheRightAngle) {
  const mesh::MeshData sphere = uv_sphere(64, 128);
  const Vec3 light = unit({1.0, 2.0, 3.0});
  std::vector<double> field(sphere.vertex_count());
  for (std::size_t v = 0; v < field.size(); ++v) {
    const Vec3 normal{sphere.positions[3 * v], sphere.positions[3 * v + 1], sphere.positions[3 * v + 2]};
    field[v] = isophote_value(normal, {1.0, 2.0, 3.0});
  }
  for (double c : {-0.6, 0.0, 0.5, 0.9}) {
    const std::vector<LevelPolyline> lines = level_set(sphere, field, c);
    ASSERT_EQ(lines.size(), 1u) << "level " << c;
    EXPECT_TRUE(lines[0].closed);
    EXPECT_GT(lines[0].points.size(), 50u);
    for (const Vec3& p : lines[0].points) {
      // Points lie on chords, just inside the sphere; their direction is what matters.
      EXPECT_NEAR(std::acos(dot3(unit(p), light)), std::acos(c), 2e-3) << "level " << c;
    }
  }
  EXPECT_TRUE(level_set(sphere, field, 1.5).empty());
}

TEST(LightLines, LevelSetOfALinearFieldOnAGridIsAStraightOpenLine) {
  const mesh::MeshData grid = test::to_mesh_data(test::flat_grid(5, 4));
  std::vector<double> field(grid.vertex_count());
  for (std::size_t v = 0; v < field.size(); ++v) field[v] = grid.positions[3 * v];
  const std::vector<LevelPolyline> lines = level_set(grid, field, 2.5);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  for (const Vec3& p : lines[0].points) EXPECT_NEAR(p[0], 2.5, 1e-12);
  const double y0 = lines[0].points.front()[1], y1 = lines[0].points.back()[1];
  EXPECT_NEAR(std::min(y0, y1), 0.0, 1e-12);
  EXPECT_NEAR(std::max(y0, y1), 4.0, 1e-12);
  for (std::size_t k = 1; k < lines[0].points.size(); ++k) {
    EXPECT_NE(lines[0].points[k][1], lines[0].points[k - 1][1]);  // no repeated points
  }
  expect_error_naming([&] { level_set(grid, std::vector<double>(3, 0.0), 0.5); }, "field");
  expect_error_naming([&] { level_set(mesh::MeshData{}, {}, 0.5); }, "mesh");
  expect_error_naming([&] { level_set(grid, field, NAN); }, "level");
}

TEST(LightLines, HighlightReflectionAndSilhouetteValues) {
  const Vec3 origin{0, 0, 0}, up{0, 0, 1};
  // The normal line at the origin (the z axis) meets L through (0, 0, 5) but misses it through (1, 0, 5).
  EXPECT_NEAR(highlight_value(origin, up, {{0, 0, 5}, {0, 1, 0}}), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(highlight_value(origin, up, {{1, 0, 5}, {0, 3, 0}})), 1.0, 1e-15);
  // Eye at (-1, 0, 1): the reflected ray goes along (1, 0, 1) through (2, 0, 2).
  const Vec3 eye{-1, 0, 1};
  EXPECT_NEAR(reflection_value(origin, up, {{2, -3, 2}, {0, 1, 0}}, eye), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(reflection_value(origin, up, {{2, -3, 3}, {0, 1, 0}}, eye)), std::sqrt(0.5), 1e-12);
  // A light line parallel to the reflected ray: the distance between them.
  EXPECT_NEAR(reflection_value(origin, up, {{0, 2, 0}, {1, 0, 1}}, eye), 2.0, 1e-12);
  EXPECT_NEAR(silhouette_value(up, {1, 0, 0}), 0.0, 1e-15);
  EXPECT_NEAR(isophote_value(up, {0, 0, 2}), 1.0, 1e-15);
}

TEST(Deviation, ClosestPointOnTriangleRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const auto near = [](const Vec3& p, const Vec3& q) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], q[k], 1e-15);
  };
  near(closest_point_on_triangle({0.2, 0.3, 1.0}, a, b, c), {0.2, 0.3, 0.0});  // face
  near(closest_point_on_triangle({-1, -1, 0.5}, a, b, c), a);                   // vertex
  near(closest_point_on_triangle({0.5, -2, 0}, a, b, c), {0.5, 0, 0});          // edge ab
  near(closest_point_on_triangle({1, 1, 0}, a, b, c), {0.5, 0.5, 0});           // edge bc
  near(closest_point_on_triangle({2, 0, 0}, a, a, a), a);                       // degenerate
}

TEST(Deviation, OffsetGridIsAtTheOffset) {
  const mesh::MeshData base = test::to_mesh_data(test::flat_grid(4, 4));
  mesh::MeshData lifted = base;
  for (std::size_t v = 0; v < lifted.vertex_count(); ++v) lifted.positions[3 * v + 2] = 0.5;
  lifted.positions[0] = -3.0;  // vertex 0 moved off to the side: 3 from the grid's corner edge, 0.5 up
  const std::vector<double> d = vertex_deviation(lifted, base);
  ASSERT_EQ(d.size(), lifted.vertex_count());
  EXPECT_NEAR(d[0], std::sqrt(9.0 + 0.25), 1e-12);
  for (std::size_t v = 1; v < d.size(); ++v) EXPECT_NEAR(d[v], 0.5, 1e-12);
  expect_error_naming([&] { vertex_deviation(mesh::MeshData{}, base); }, "from");
  mesh::MeshData bad = base;
  bad.positions[4] = NAN;
  expect_error_naming([&] { vertex_deviation(base, bad); }, "to.positions");
}

// The grid only prunes: distances equal the brute-force minimum over all triangles.
TEST(Deviation, GridSearchMatchesBruteForce) {
  const mesh::MeshData sphere = uv_sphere(12, 24);
  mesh::MeshData probe = test::to_mesh_data(test::grid(6, 6, test::bumpy_height));
  for (std::size_t v = 0; v < probe.vertex_count(); ++v) {
    for (int k = 0; k < 3; ++k) probe.positions[3 * v + k] = 0.4 * probe.positions[3 * v + k] - 1.2;
  }
  std::vector<std::array<Vec3, 3>> triangles;
  std::size_t offset = 0;
  const auto at = [&](int32_t v) {
    const auto i = 3 * static_cast<std::size_t>(v);
    return Vec3{sphere.positions[i], sphere.positions[i + 1], sphere.positions[i + 2]};
  };
  for (int32_t size : sphere.face_sizes) {
    for (int32_t k = 1; k + 1 < size; ++k) {
      triangles.push_back({at(sphere.face_vertices[offset]), at(sphere.face_vertices[offset + k]),
                           at(sphere.face_vertices[offset + k + 1])});
    }
    offset += static_cast<std::size_t>(size);
  }
  const std::vector<double> d = vertex_deviation(probe, sphere);
  for (std::size_t v = 0; v < probe.vertex_count(); ++v) {
    const Vec3 p{probe.positions[3 * v], probe.positions[3 * v + 1], probe.positions[3 * v + 2]};
    double best = INFINITY;
    for (const auto& t : triangles) {
      const Vec3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
      best = std::min(best, std::sqrt(dot3({p[0] - q[0], p[1] - q[1], p[2] - q[2]},
                                            {p[0] - q[0], p[1] - q[1], p[2] - q[2]})));
    }
    EXPECT_DOUBLE_EQ(d[v], best) << "vertex " << v;
  }
  // A flat target (zero extent along z) and a probe far outside its box.
  const mesh::MeshData flat = test::to_mesh_data(test::flat_grid(3, 3));
  mesh::MeshData far = flat;
  for (std::size_t v = 0; v < far.vertex_count(); ++v) far.positions[3 * v + 2] = 1e6;
  for (double x : vertex_deviation(far, flat)) EXPECT_DOUBLE_EQ(x, 1e6);
}

TEST(Statistics, MinMaxMeanRms) {
  const FieldStatistics s = field_statistics({1.0, 2.0, 3.0, -2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.min, -2.0);
  EXPECT_EQ(s.max, 3.0);
  EXPECT_DOUBLE_EQ(s.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(4.5));
  expect_error_naming([] { field_statistics({}); }, "values");
  expect_error_naming([] { field_statistics({1.0, INFINITY}); }, "values");
}

}  // namespace
}  // namespace linea::analysis
