// Unit tests of Surface::level_path: a control-mesh path carried to the same edges at level k.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"

namespace linea::subdiv {
namespace {

std::set<std::pair<int32_t, int32_t>> level_edges(const Surface& s, int level) {
  std::vector<int32_t> sizes(s.level_face_count(level)), verts(s.level_face_vertex_count(level));
  s.level_faces(level, sizes.data(), verts.data());
  std::set<std::pair<int32_t, int32_t>> edges;
  std::size_t offset = 0;
  for (int32_t size : sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int32_t a = verts[offset + k], b = verts[offset + (k + 1) % size];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    offset += static_cast<std::size_t>(size);
  }
  return edges;
}

// Bilinear refinement splits edges at their midpoints, so the level-2 path of
// a cube edge samples it every quarter.
TEST(LevelPath, BilinearCubeEdgeIsSampledEveryQuarter) {
  SurfaceOptions bilinear;
  bilinear.scheme = mesh::Scheme::bilinear;
  Surface s(test::to_mesh_data(test::cube()), bilinear);
  s.refine(2);
  const std::vector<int32_t> path = s.level_path(2, {0, 1}, false);  // (-1,-1,-1) to (1,-1,-1)
  ASSERT_EQ(path.size(), 5u);
  std::vector<double> p(3 * s.level_vertex_count(2));
  s.level_positions(2, p.data());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto v = static_cast<std::size_t>(path[i]);
    EXPECT_DOUBLE_EQ(p[3 * v], -1.0 + 0.5 * static_cast<double>(i)) << i;
    EXPECT_DOUBLE_EQ(p[3 * v + 1], -1.0) << i;
    EXPECT_DOUBLE_EQ(p[3 * v + 2], -1.0) << i;
  }
}

// Around a face of the cube (extraordinary corners) the closed loop keeps
// closing and every step stays an edge of its level.
TEST(LevelPath, ClosedLoopOnACubeStaysAnEdgeLoop) {
  Surface s(test::to_mesh_data(test::cube()), {});
  s.refine(3);
  const std::vector<int32_t> loop = {0, 2, 3, 1};
  for (int level = 0; level <= 3; ++level) {
    const std::vector<int32_t> path = s.level_path(level, loop, true);
    ASSERT_EQ(path.size(), loop.size() << level);
    EXPECT_EQ(std::set<int32_t>(path.begin(), path.end()).size(), path.size());
    const auto edges = level_edges(s, level);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const int32_t a = path[i], b = path[(i + 1) % path.size()];
      EXPECT_TRUE(edges.count({std::min(a, b), std::max(a, b)})) << "level " << level << " step " << i;
    }
  }
}

void expect_error(const std::function<void()>& call, Status status, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "no error; expected one naming " << needle;
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), status) << error.what();
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

TEST(LevelPath, RefusesLevelsNotHeldAndPathsOffTheEdges) {
  Surface s(test::to_mesh_data(test::cube()), {});
  s.refine(1);
  expect_error([&] { s.level_path(2, {0, 1}, false); }, Status::out_of_range, "level");
  expect_error([&] { s.level_path(-1, {0, 1}, false); }, Status::out_of_range, "level");
  expect_error([&] { s.level_path(1, {0, 3}, false); }, Status::invalid_argument, "path[1]");  // a diagonal
  expect_error([&] { s.level_path(1, {0, 1, 8}, false); }, Status::out_of_range, "path[2]");
  expect_error([&] { s.level_path(1, {0, 2, 3, 1, 5}, true); }, Status::invalid_argument, "path[0]");
  expect_error([&] { s.level_path(1, {0, 1}, true); }, Status::invalid_argument, "closed");
}

}  // namespace
}  // namespace linea::subdiv
