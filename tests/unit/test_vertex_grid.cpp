// Unit tests of the control mesh's vertex grid: nearest-vertex answers equal a walk over all vertices, through edits.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "core/mesh/control_mesh.h"
#include "support/core_meshes.h"

namespace linea::mesh {
namespace {

using test::to_mesh_data;

// The answer the grid stands in for: the lowest-index vertex on a face at the
// smallest squared distance.
int32_t nearest_by_walk(const ControlMesh& mesh, const Point3& p) {
  int32_t best = -1;
  double best_squared = INFINITY;
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v) {
    const Point3& q = mesh.position(v);
    const double squared = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
    if (squared < best_squared && !mesh.is_isolated(v)) {
      best_squared = squared;
      best = v;
    }
  }
  return best;
}

// Queries near the mesh (on it, above it, on vertices exactly) and far from it.
void expect_grid_answers_like_the_walk(const ControlMesh& mesh, std::mt19937& random, const char* when) {
  std::uniform_real_distribution<double> near(-1.0, 21.0), height(-2.0, 2.0), far(-1e4, 1e4);
  for (int k = 0; k < 150; ++k) {
    const Point3 p{near(random), near(random), height(random)};
    ASSERT_EQ(mesh.nearest_vertex(p), nearest_by_walk(mesh, p)) << when << ", query " << k;
  }
  for (int k = 0; k < 10; ++k) {
    const Point3 p{far(random), far(random), far(random)};
    ASSERT_EQ(mesh.nearest_vertex(p), nearest_by_walk(mesh, p)) << when << ", far query " << k;
  }
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); v += 7)
    ASSERT_EQ(mesh.nearest_vertex(mesh.position(v)), nearest_by_walk(mesh, mesh.position(v))) << when;
}

// Moves vertex v to p by replacing its faces (as a control-point move does).
TopologyEdit move_by_replacement(ControlMesh& mesh, int32_t v, const Point3& p) {
  RegionEdit edit;
  edit.remove_vertices = {v};
  edit.remove_faces = mesh.vertex_faces(v);
  edit.new_vertices = {p};
  const auto added = static_cast<int32_t>(mesh.vertex_count());
  for (int32_t f : edit.remove_faces) {
    std::vector<int32_t> loop = mesh.face(f);
    for (int32_t& w : loop)
      if (w == v) w = added;
    edit.new_faces.push_back(loop);
  }
  return mesh.replace_region(edit);
}

// Removes interior vertex v and merges its faces into one polygon: the
// last vertices move down into the freed slot.
TopologyEdit merge_fan(ControlMesh& mesh, int32_t v) {
  RegionEdit edit;
  edit.remove_vertices = {v};
  edit.remove_faces = mesh.vertex_faces(v);
  std::map<int32_t, int32_t> next;  // the fan's outer edges, as the faces run them
  for (int32_t f : edit.remove_faces) {
    const auto& loop = mesh.face(f);
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
      if (a != v && b != v) next[a] = b;
    }
  }
  std::vector<int32_t> polygon{next.begin()->first};
  while (next.at(polygon.back()) != polygon.front()) polygon.push_back(next.at(polygon.back()));
  edit.new_faces = {polygon};
  return mesh.replace_region(edit);
}

TEST(VertexGrid, NearestVertexEqualsTheWalkThroughEdits) {
  ControlMesh mesh(to_mesh_data(test::grid(20, 20, test::bumpy_height)));
  std::mt19937 random(7);
  expect_grid_answers_like_the_walk(mesh, random, "as built");

  std::uniform_int_distribution<int32_t> vertex(0, static_cast<int32_t>(mesh.vertex_count()) - 1);
  std::uniform_real_distribution<double> coordinate(0.0, 20.0);
  for (int k = 0; k < 40; ++k) {  // vertices moved across the grid's cells
    const int32_t v = vertex(random);
    move_by_replacement(mesh, v, {coordinate(random), coordinate(random), coordinate(random) - 10.0});
  }
  expect_grid_answers_like_the_walk(mesh, random, "after moves");

  int merges = 0, renamed = 0;
  for (int32_t v : {22, 66, 130, 204, 288, 350}) {  // interior vertices of distinct fans
    const TopologyEdit report = merge_fan(mesh, v);
    renamed += static_cast<int>(report.moved_vertices.size());
    ++merges;
    expect_grid_answers_like_the_walk(mesh, random, "after a merge");
  }
  EXPECT_EQ(merges, 6);
  EXPECT_GT(renamed, 0);  // the compaction renamed vertices the grid holds

  const ControlMesh copy = mesh;  // a copy makes its own grid
  expect_grid_answers_like_the_walk(copy, random, "in a copy");
}

TEST(VertexGrid, AMeshWithOneVertexPositionAnswersForEveryPoint) {
  // Every vertex of a degenerate mesh at one point: a zero-sized box.
  ControlMesh mesh(to_mesh_data(test::flat_grid(2, 2)));
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v)
    move_by_replacement(mesh, v, {1.0, 1.0, 0.0});
  EXPECT_EQ(mesh.nearest_vertex({5.0, -3.0, 2.0}), nearest_by_walk(mesh, {5.0, -3.0, 2.0}));
  EXPECT_EQ(mesh.nearest_vertex({1.0, 1.0, 0.0}), nearest_by_walk(mesh, {1.0, 1.0, 0.0}));
}

TEST(VertexGrid, PointsOutOfTheGridsRangeAreAnsweredByTheWalk) {
  ControlMesh mesh(to_mesh_data(test::grid(6, 6, test::bumpy_height)));
  EXPECT_EQ(mesh.nearest_vertex({1e300, 0.0, 0.0}), nearest_by_walk(mesh, {1e300, 0.0, 0.0}));
  EXPECT_EQ(mesh.nearest_vertex({1e200, 1e200, 1e200}), -1);  // no vertex at a finite distance
  EXPECT_EQ(mesh.nearest_vertex({NAN, 0.0, 0.0}), -1);
  move_by_replacement(mesh, 3, {1e250, 0.0, 0.0});  // a vertex no cell takes
  EXPECT_EQ(mesh.nearest_vertex({2.0, 2.0, 0.0}), nearest_by_walk(mesh, {2.0, 2.0, 0.0}));
  EXPECT_EQ(mesh.nearest_vertex({1e250, 1.0, 0.0}), 3);
}

}  // namespace
}  // namespace linea::mesh
