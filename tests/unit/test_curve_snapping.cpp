// Unit tests of snapping a directrix curve onto an edge path of the control mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/sweep/curve_snapping.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

curves::Polyline polyline(std::vector<Vec3> points, bool closed = false) { return {std::move(points), closed}; }

TEST(CurveSnapping, CurveAlongARowSnapsToThatRow) {
  const int nx = 10;
  const mesh::ControlMesh mesh(to_mesh_data(test::grid(nx, 6, test::bumpy_height)));
  std::vector<Vec3> points;
  for (double x = 1.2; x <= 8.85; x += 0.5) points.push_back({x, 3.1, test::bumpy_height(int(x + 0.5), 3) + 0.05});
  points.push_back({8.8, 3.1, test::bumpy_height(9, 3)});
  const SnappedPath path = snap_curve_to_edges(mesh, polyline(points), 0.45);
  ASSERT_EQ(path.vertices.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(path.vertices[i], 3 * (nx + 1) + 1 + i);
  EXPECT_LT(path.max_distance, 0.45);
  EXPECT_FALSE(path.closed);
}

TEST(CurveSnapping, DiagonalCurveGivesAStaircaseInsideTheTube) {
  const int nx = 8;
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, nx)));
  const SnappedPath path = snap_curve_to_edges(mesh, polyline({{1, 1, 0}, {5, 5, 0}}), 0.75);
  EXPECT_EQ(path.vertices.front(), 1 * (nx + 1) + 1);
  EXPECT_EQ(path.vertices.back(), 5 * (nx + 1) + 5);
  EXPECT_EQ(path.vertices.size(), 9u);  // 8 unit edges: the shortest way along edges
  for (std::size_t k = 0; k + 1 < path.vertices.size(); ++k)
    EXPECT_TRUE(mesh.has_edge(path.vertices[k], path.vertices[k + 1]));
  EXPECT_LE(path.max_distance, 0.75);
}

TEST(CurveSnapping, ClosedCurveAroundATorus) {
  const int nu = 12;
  const mesh::ControlMesh mesh(to_mesh_data(test::torus(nu, 8)));
  std::vector<Vec3> circle;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * std::acos(-1.0) * (k + 0.3) / 48;
    circle.push_back({4.05 * std::cos(a), 4.05 * std::sin(a), 0.02});
  }
  const SnappedPath path = snap_curve_to_edges(mesh, polyline(circle, true), 0.3);
  EXPECT_TRUE(path.closed);
  ASSERT_EQ(path.vertices.size(), static_cast<std::size_t>(nu));
  std::vector<int32_t> sorted = path.vertices;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < nu; ++i) EXPECT_EQ(sorted[i], i);  // the outer equator, j = 0
  for (std::size_t k = 0; k < path.vertices.size(); ++k)
    EXPECT_TRUE(mesh.has_edge(path.vertices[k], path.vertices[(k + 1) % path.vertices.size()]));
}

TEST(CurveSnapping, RefusesCurvesTooFarOrMalformed) {
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(6, 6)));
  auto expect_refused = [&](const curves::Polyline& curve, double tolerance, const std::string& needle) {
    try {
      snap_curve_to_edges(mesh, curve, tolerance);
      FAIL() << needle;
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::invalid_argument);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_refused(polyline({{1, 1, 3}, {4, 1, 3}}), 0.5, "within the tolerance of the curve's start");
  expect_refused(polyline({{1, 1, 0}, {4, 1, 0}}), 0.0, "positive");
  expect_refused(polyline({{1, 1, 0}}), 0.5, "at least 2 points");
  expect_refused(polyline({{1, 1, 0}, {NAN, 1, 0}}), 0.5, "not finite");
  // Start and end are close to vertices but the curve between them bulges away from every edge.
  expect_refused(polyline({{1, 1, 0}, {2.5, 1, 2}, {4, 1, 0}}), 0.3, "no path of mesh edges");
}

}  // namespace
}  // namespace linea::sweep
