// Unit tests of refinement and limit evaluation: counts, B-spline equality, creases, limit points.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"

namespace linea::subdiv {
namespace {

using test::to_mesh_data;
using Point = std::array<double, 3>;

Surface make_surface(const test::TestMesh& m, SurfaceOptions options = {}) {
  return Surface(to_mesh_data(m), options);
}

std::vector<Point> level_points(const Surface& s, int level) {
  std::vector<double> flat(3 * s.level_vertex_count(level));
  s.level_positions(level, flat.data());
  std::vector<Point> points(flat.size() / 3);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return points;
}

double distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double nearest(const std::vector<Point>& points, const Point& p) {
  double best = INFINITY;
  for (const auto& q : points) best = std::min(best, distance(p, q));
  return best;
}

// Uniform cubic B-spline basis functions.
std::array<double, 4> bspline_basis(double t) {
  const double s = 1.0 - t;
  return {s * s * s / 6.0, (3 * t * t * t - 6 * t * t + 4) / 6.0,
          (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6.0, t * t * t / 6.0};
}

TEST(Refinement, CountsPerLevelOfClosedAndOpenMeshes) {
  Surface cube = make_surface(test::cube());
  cube.refine(3);
  EXPECT_EQ(cube.refined_level(), 3);
  for (int level = 0; level <= 3; ++level) {
    const std::size_t faces = 6u << (2 * level);
    EXPECT_EQ(cube.level_face_count(level), faces);
    EXPECT_EQ(cube.level_vertex_count(level), faces + 2);  // Euler: V - E + F = 2, E = 2F
    EXPECT_EQ(cube.level_face_vertex_count(level), 4 * faces);
  }
  Surface torus = make_surface(test::torus(8, 6));
  torus.refine(2);
  EXPECT_EQ(torus.level_face_count(2), 48u * 16u);
  EXPECT_EQ(torus.level_vertex_count(2), 48u * 16u);

  Surface mixed = make_surface(test::mixed_polygons());
  mixed.refine(1);
  EXPECT_EQ(mixed.level_face_count(1), 4u + 3u + 5u);  // one quad per corner

  SurfaceOptions loop;
  loop.scheme = mesh::Scheme::loop;
  Surface octa = make_surface(test::octahedron(), loop);
  octa.refine(2);
  EXPECT_EQ(octa.level_face_count(2), 8u * 16u);
  EXPECT_EQ(octa.level_vertex_count(2), 8u * 16u / 2 + 2);
  EXPECT_EQ(octa.level_face_vertex_count(2), 3u * 8u * 16u);
}

TEST(Refinement, RefineDownAndRejectBadLevels) {
  Surface cube = make_surface(test::cube());
  cube.refine(2);
  cube.refine(1);
  EXPECT_EQ(cube.refined_level(), 1);
  EXPECT_THROW(cube.level_vertex_count(2), Error);
  EXPECT_THROW(cube.refine(-1), Error);
  EXPECT_THROW(cube.refine(Surface::max_level + 1), Error);
  EXPECT_EQ(cube.refined_level(), 1);  // failed calls changed nothing
  cube.refine(0);
  EXPECT_EQ(cube.refined_level(), 0);
}

TEST(Refinement, LoopNeedsTriangles) {
  SurfaceOptions loop;
  loop.scheme = mesh::Scheme::loop;
  try {
    make_surface(test::cube(), loop);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("options.scheme"), std::string::npos);
  }
}

TEST(Refinement, BilinearLevelOneIsMidpoints) {
  SurfaceOptions bilinear;
  bilinear.scheme = mesh::Scheme::bilinear;
  Surface s = make_surface(test::grid(2, 2, test::bumpy_height), bilinear);
  s.refine(1);
  const auto points = level_points(s, 1);
  EXPECT_EQ(points.size(), 9u + 12u + 4u);
  // The midpoint of the edge between vertices (0,0) and (1,0) is a level-1 vertex.
  const Point mid{0.5, 0.0, 0.5 * (test::bumpy_height(0, 0) + test::bumpy_height(1, 0))};
  EXPECT_LT(nearest(points, mid), 1e-15);
}

// Away from extraordinary vertices, Catmull-Clark is the uniform bicubic B-spline.
TEST(Limit, RegularGridEqualsBicubicBSpline) {
  const int n = 6;
  const test::TestMesh m = test::grid(n, n, test::bumpy_height);
  const Surface s = make_surface(m);
  auto control = [&](int i, int j) {
    const std::size_t k = 3 * static_cast<std::size_t>(j * (n + 1) + i);
    return Point{m.positions[k], m.positions[k + 1], m.positions[k + 2]};
  };
  double worst = 0.0;
  for (int j = 1; j <= n - 2; ++j) {
    for (int i = 1; i <= n - 2; ++i) {
      for (double u : {0.0, 0.25, 0.5, 0.9, 1.0}) {
        for (double v : {0.0, 0.3, 0.75, 1.0}) {
          const auto bu = bspline_basis(u), bv = bspline_basis(v);
          Point expected{0, 0, 0};
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
              for (int c = 0; c < 3; ++c) expected[c] += bu[a] * bv[b] * control(i - 1 + a, j - 1 + b)[c];
          const LimitSample sample = s.evaluate_limit(j * n + i, u, v);
          worst = std::max(worst, distance(sample.position, expected));
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// One refinement step of a regular grid is B-spline knot insertion: face,
// edge and vertex points follow the tensor masks (1,1)/2 and (1,6,1)/8.
TEST(Refinement, RegularGridLevelOneFollowsBSplineMasks) {
  const int n = 5;
  const test::TestMesh m = test::grid(n, n, test::bumpy_height);
  Surface s = make_surface(m);
  s.refine(1);
  const auto refined = level_points(s, 1);
  auto z = [&](int i, int j) { return test::bumpy_height(i, j); };
  const double edge[2] = {0.5, 0.5};
  const double vert[3] = {1.0 / 8, 6.0 / 8, 1.0 / 8};
  double worst = 0.0;
  for (int j = 1; j < n; ++j) {
    for (int i = 1; i < n; ++i) {
      double vz = 0, ez = 0, fz = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) vz += vert[a] * vert[b] * z(i - 1 + a, j - 1 + b);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 3; ++b) ez += edge[a] * vert[b] * z(i + a, j - 1 + b);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) fz += edge[a] * edge[b] * z(i + a, j + b);
      worst = std::max(worst, nearest(refined, {double(i), double(j), vz}));
      if (i < n - 1) worst = std::max(worst, nearest(refined, {i + 0.5, double(j), ez}));
      if (i < n - 1 && j < n - 1) worst = std::max(worst, nearest(refined, {i + 0.5, j + 0.5, fz}));
    }
  }
  EXPECT_LT(worst, 1e-14);
}

// An infinitely sharp crease along a straight control polyline stays on it.
TEST(Creases, InfinitelySharpEdgeStaysOnItsPolyline) {
  const int nx = 8, ny = 6, row = 3;
  auto height = [&](int i, int j) { return j == row ? 0.0 : 0.4 + test::bumpy_height(i, j); };
  const test::TestMesh m = test::grid(nx, ny, height);
  mesh::MeshData data = to_mesh_data(m);
  for (int i = 0; i < nx; ++i) data.creases.push_back({row * (nx + 1) + i, row * (nx + 1) + i + 1, 10.0});
  Surface sharp(data, {});
  Surface smooth = make_surface(m);
  sharp.refine(3);
  smooth.refine(3);

  std::vector<mesh::CreaseEdge> creases;
  sharp.level_creases(3, creases);
  ASSERT_EQ(creases.size(), static_cast<std::size_t>(nx * 8));
  const auto sharp_points = level_points(sharp, 3);
  const auto smooth_points = level_points(smooth, 3);
  double off_line_sharp = 0.0, off_line_smooth = 0.0;
  for (const auto& crease : creases) {
    for (int32_t v : {crease.v0, crease.v1}) {
      EXPECT_DOUBLE_EQ(sharp_points[v][1], double(row));
      off_line_sharp = std::max(off_line_sharp, std::fabs(sharp_points[v][2]));
      off_line_smooth = std::max(off_line_smooth, std::fabs(smooth_points[v][2]));
    }
  }
  EXPECT_LT(off_line_sharp, 1e-14);
  EXPECT_GT(off_line_smooth, 1e-2);  // without the crease the surface leaves the line
  // The limit surface keeps the crease too.
  std::vector<double> limit(3 * sharp.level_vertex_count(3));
  sharp.limit_points(3, limit.data(), nullptr);
  for (const auto& crease : creases) EXPECT_LT(std::fabs(limit[3 * crease.v0 + 2]), 1e-12);
}

TEST(Creases, SemiSharpnessDecaysOneUnitPerLevel) {
  mesh::MeshData data = to_mesh_data(test::cube());
  data.creases = {{0, 1, 2.0}};
  data.corners = {{7, 3.0}};
  Surface s(data, {});
  s.refine(3);
  std::vector<mesh::CreaseEdge> creases;
  std::vector<mesh::CornerVertex> corners;
  s.level_creases(1, creases);
  ASSERT_EQ(creases.size(), 2u);
  EXPECT_DOUBLE_EQ(creases[0].sharpness, 1.0);
  s.level_creases(2, creases);
  EXPECT_TRUE(creases.empty());
  s.level_corners(2, corners);
  ASSERT_EQ(corners.size(), 1u);
  EXPECT_DOUBLE_EQ(corners[0].sharpness, 1.0);
  s.level_corners(3, corners);
  EXPECT_TRUE(corners.empty());
}

TEST(Creases, EditingSharpnessRecomputesHeldLevels) {
  Surface s = make_surface(test::cube());
  s.refine(2);
  const auto before = level_points(s, 2);
  s.set_edge_sharpness(0, 1, 10.0);
  EXPECT_EQ(s.refined_level(), 2);
  const auto after = level_points(s, 2);
  ASSERT_EQ(before.size(), after.size());
  EXPECT_NE(before, after);
  EXPECT_THROW(s.set_edge_sharpness(0, 7, 1.0), Error);  // not an edge
  EXPECT_EQ(level_points(s, 2), after);                  // the failed edit changed nothing
}

TEST(Limit, LimitPointsAgreeAcrossLevelsAndWithEvaluation) {
  Surface s = make_surface(test::cube());
  s.refine(2);
  std::vector<double> l0(3 * 8), n0(3 * 8);
  s.limit_points(0, l0.data(), n0.data());
  std::vector<double> l2(3 * s.level_vertex_count(2));
  s.limit_points(2, l2.data(), nullptr);
  std::vector<Point> level2;
  for (std::size_t i = 0; i < l2.size(); i += 3) level2.push_back({l2[i], l2[i + 1], l2[i + 2]});
  for (int v = 0; v < 8; ++v) {
    const Point p{l0[3 * v], l0[3 * v + 1], l0[3 * v + 2]};
    EXPECT_LT(nearest(level2, p), 1e-12);  // a vertex's limit point is the same at every level
    const Point normal{n0[3 * v], n0[3 * v + 1], n0[3 * v + 2]};
    EXPECT_GT(normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2], 0.9 * distance(p, {0, 0, 0}));
  }
  // Face 0 = (0, 2, 3, 1): its corner (u, v) = (0, 0) is vertex 0.
  const LimitSample corner = s.evaluate_limit(0, 0.0, 0.0);
  EXPECT_LT(distance(corner.position, {l0[0], l0[1], l0[2]}), 1e-13);
  // Bfr's evaluation at a face centre is the limit point of the level-1 face vertex.
  std::vector<double> l1(3 * s.level_vertex_count(1));
  s.limit_points(1, l1.data(), nullptr);
  std::vector<Point> level1;
  for (std::size_t i = 0; i < l1.size(); i += 3) level1.push_back({l1[i], l1[i + 1], l1[i + 2]});
  const LimitSample centre = s.evaluate_limit(1, 0.5, 0.5);
  EXPECT_LT(nearest(level1, centre.position), 1e-13);
  EXPECT_LT(centre.position[2], 1.0);          // inside the control hull
  EXPECT_NEAR(centre.normal[2], 1.0, 1e-12);  // by symmetry the face centre normal is +z
}

TEST(Limit, FlatGridStaysFlatWithUnitNormals) {
  Surface s = make_surface(test::flat_grid(4, 4));
  s.refine(1);
  std::vector<double> p(3 * s.level_vertex_count(1)), n(3 * s.level_vertex_count(1));
  s.limit_points(1, p.data(), n.data());
  for (std::size_t i = 0; i < p.size(); i += 3) {
    EXPECT_EQ(p[i + 2], 0.0);
    EXPECT_NEAR(n[i + 2], 1.0, 1e-12);
  }
}

TEST(Limit, RejectsBadFacesAndParameters) {
  const Surface s = make_surface(test::mixed_polygons());
  EXPECT_THROW(s.evaluate_limit(-1, 0.5, 0.5), Error);
  EXPECT_THROW(s.evaluate_limit(3, 0.5, 0.5), Error);
  EXPECT_THROW(s.evaluate_limit(0, 1.5, 0.5), Error);
  EXPECT_THROW(s.evaluate_limit(0, std::nan(""), 0.5), Error);
  EXPECT_NO_THROW(s.evaluate_limit(1, 0.25, 0.25));  // a triangle, quadrangulated
  EXPECT_NO_THROW(s.evaluate_limit(2, 0.25, 0.25));  // a pentagon
}

TEST(Surface, CopyHoldsTheSameLevels) {
  Surface a = make_surface(test::torus(6, 4));
  a.refine(2);
  const Surface b(a);
  EXPECT_EQ(b.refined_level(), 2);
  EXPECT_EQ(level_points(a, 2), level_points(b, 2));
}

}  // namespace
}  // namespace linea::subdiv

namespace linea::subdiv {
namespace {

TEST(Holes, HoleFacesLeaveTheRefinedSurface) {
  mesh::MeshData data = to_mesh_data(test::cube());
  data.holes = {0};
  Surface s(data, {});
  s.refine(1);
  EXPECT_EQ(s.level_face_count(0), 6u);       // the control mesh keeps the tagged face
  EXPECT_EQ(s.level_face_count(1), 5u * 4u);  // the surface has a hole where it was
  EXPECT_THROW(s.evaluate_limit(0, 0.5, 0.5), Error);
  EXPECT_NO_THROW(s.evaluate_limit(1, 0.5, 0.5));
  EXPECT_EQ(s.level_mesh_data(0).holes, std::vector<int32_t>{0});
}

}  // namespace
}  // namespace linea::subdiv

namespace linea::subdiv {
namespace {

TEST(Limit, BoundaryRuleNoneLeavesBoundaryFacesWithoutLimit) {
  SurfaceOptions none;
  none.boundary = mesh::BoundaryInterpolation::none;
  const Surface s = make_surface(test::grid(3, 3, test::bumpy_height), none);
  EXPECT_THROW(s.evaluate_limit(0, 0.5, 0.5), Error);       // a boundary face
  EXPECT_NO_THROW(s.evaluate_limit(4, 0.5, 0.5));           // the inner face
  std::vector<double> p(3 * 16);
  ASSERT_NO_THROW(s.limit_points(0, p.data(), nullptr));
  // Corner (0, 0) is on no face with a limit: it keeps its position.
  EXPECT_EQ(p[2], test::bumpy_height(0, 0));
  // Inner vertex (1, 1) is regular: its limit is the B-spline mask (1, 4, 1)/6 squared.
  const double w[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
  double z = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) z += w[a] * w[b] * test::bumpy_height(a, b);
  EXPECT_NEAR(p[3 * 5 + 2], z, 1e-14);
}

}  // namespace
}  // namespace linea::subdiv

namespace linea::subdiv {
namespace {

// Normals from the local patch around the vertices equal those of the whole surface.
TEST(Limit, VertexNormalsFromALocalPatchMatchTheWholeSurface) {
  mesh::MeshData data = to_mesh_data(test::torus(10, 7));
  for (std::size_t i = 0; i < data.positions.size(); ++i) data.positions[i] += 0.05 * std::sin(3.0 * i);
  data.creases = {{0, 1, 2.0}, {1, 2, 10.0}};
  data.corners = {{11, 1.5}};
  const Surface s(data, {});
  std::vector<double> p(3 * 70), n(3 * 70);
  s.limit_points(0, p.data(), n.data());
  const std::vector<int32_t> vertices = {0, 1, 2, 11, 35, 69};
  const auto local = s.vertex_limit_normals(vertices);
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(local[i][c], n[3 * vertices[i] + c], 1e-13) << vertices[i];
  EXPECT_THROW(s.vertex_limit_normals({70}), Error);
}

}  // namespace
}  // namespace linea::subdiv
