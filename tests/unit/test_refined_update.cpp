// Unit tests of the local update of refined levels: a moved control point or a local rebuild equals a full re-refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/model/feature_model.h"
#include "core/model/vertex_move.h"
#include "core/subdiv/refined_levels.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"

namespace linea::model {
namespace {

constexpr int nx = 12, ny = 10, levels = 3;

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

// A bumpy grid (a boundary all round) whose quad (5, 5) is split into two
// triangles, which makes the two ends of the diagonal valence-5 vertices,
// with a semi-sharp crease (1.5, decaying over two levels) through one of
// them, an infinitely sharp one elsewhere and a sharp corner vertex.
subdiv::Surface creased_surface() {
  const test::TestMesh grid = test::grid(nx, ny, test::bumpy_height);
  test::TestMesh m;
  m.positions = grid.positions;
  const int split = 5 * nx + 5;
  for (std::size_t f = 0; f < grid.face_sizes.size(); ++f) {
    const int32_t* q = grid.face_vertices.data() + 4 * f;
    if (static_cast<int>(f) == split) {
      m.add_face({q[0], q[1], q[2]});
      m.add_face({q[0], q[2], q[3]});
    } else {
      m.add_face({q[0], q[1], q[2], q[3]});
    }
  }
  subdiv::Surface s(test::to_mesh_data(m), {});
  for (int i = 3; i < 8; ++i) s.set_edge_sharpness(grid_vertex(i, 5), grid_vertex(i + 1, 5), 1.5);
  for (int j = 1; j < 4; ++j) s.set_edge_sharpness(grid_vertex(9, j), grid_vertex(9, j + 1), 10.0);
  s.set_vertex_sharpness(grid_vertex(2, 8), 2.0);
  return s;
}

std::vector<double> level_positions(const subdiv::Surface& s, int level) {
  std::vector<double> out(3 * s.level_vertex_count(level));
  s.level_positions(level, out.data());
  return out;
}

std::vector<double> limit_positions(const subdiv::Surface& s, int level) {
  std::vector<double> out(3 * s.level_vertex_count(level));
  s.limit_points(level, out.data(), nullptr);
  return out;
}

// Every level and the limit points of `s` against a surface refined afresh from its control mesh.
void expect_as_refined_afresh(const subdiv::Surface& s) {
  ASSERT_EQ(s.refined_level(), levels);
  subdiv::Surface fresh(s.control_mesh().to_mesh_data(), s.options());
  fresh.refine(levels);
  for (int l = 1; l <= levels; ++l) {
    const std::vector<double> a = level_positions(s, l), b = level_positions(fresh, l);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-12) << "level " << l << " coordinate " << i;
  }
  const std::vector<double> a = limit_positions(s, levels), b = limit_positions(fresh, levels);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-12) << "limit coordinate " << i;
}

// Refined vertices of the last level farther than `radius` (in the xy plane) from `centre` kept their bits.
std::size_t expect_far_vertices_untouched(const std::vector<double>& before, const std::vector<double>& after,
                                          const mesh::Point3& centre, double radius) {
  std::size_t far = 0;
  for (std::size_t v = 0; v < before.size() / 3; ++v) {
    if (std::hypot(before[3 * v] - centre[0], before[3 * v + 1] - centre[1]) <= radius) continue;
    ++far;
    EXPECT_EQ(0, std::memcmp(&before[3 * v], &after[3 * v], 3 * sizeof(double))) << "vertex " << v;
  }
  return far;
}

TEST(RefinedUpdate, MovingControlPointsKeepsTheLevelsAndEqualsAFullRefinement) {
  // Next to the valence-5 vertex on the semi-sharp crease, on the boundary,
  // and the sharp corner vertex itself.
  for (const int32_t v : {grid_vertex(6, 5), grid_vertex(4, 0), grid_vertex(2, 8)}) {
    subdiv::Surface s = creased_surface();
    s.refine(levels);
    const std::vector<double> before = level_positions(s, levels);
    const mesh::Point3 at = s.control_mesh().position(v);
    std::unique_ptr<subdiv::RefinedLevels> held = s.release_refined_levels();
    move_control_vertex(s, v, {at[0] + 0.3, at[1] - 0.2, at[2] + 0.7});
    const std::size_t recomputed = s.restore_refined_levels(std::move(held), {v});
    expect_as_refined_afresh(s);
    EXPECT_GT(recomputed, 0u);
    EXPECT_LT(recomputed, s.level_vertex_count(levels) / 4);  // over all levels
    // A refined vertex depends on the faces sharing a vertex with its face: beyond two cells nothing moves.
    EXPECT_GT(expect_far_vertices_untouched(before, level_positions(s, levels), at, 2.5),
              s.level_vertex_count(levels) / 2);
    // The move itself keeps the levels it finds.
    const std::vector<double> once = level_positions(s, levels);
    move_control_vertex(s, v, {at[0] - 0.1, at[1] + 0.2, at[2] - 0.4});
    expect_as_refined_afresh(s);
    expect_far_vertices_untouched(once, level_positions(s, levels), at, 2.5);
  }
}

TEST(RefinedUpdate, MovingMostControlPointsInterpolatesEveryLevelAgain) {
  subdiv::Surface s = creased_surface();
  s.refine(levels);
  std::vector<int32_t> vertices;
  std::vector<mesh::Point3> positions;
  for (int32_t v = 0; v < static_cast<int32_t>(s.control_mesh().vertex_count()) / 2; ++v) {
    vertices.push_back(v);
    mesh::Point3 p = s.control_mesh().position(v);
    p[2] += 0.1 * (v % 3);
    positions.push_back(p);
  }
  std::unique_ptr<subdiv::RefinedLevels> held = s.release_refined_levels();
  move_control_vertices(s, vertices, positions);
  const std::size_t recomputed = s.restore_refined_levels(std::move(held), vertices);
  std::size_t refined = 0;
  for (int l = 1; l <= levels; ++l) refined += s.level_vertex_count(l);
  EXPECT_EQ(recomputed, refined);  // half the mesh moved: every level again, on the kept topology
  expect_as_refined_afresh(s);
}

TEST(RefinedUpdate, ALocalRebuildAndTheUndoOfAMoveKeepTheLevels) {
  subdiv::Surface s = creased_surface();
  FeatureModel model;
  sweep::FeatureParams rib;
  rib.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int i = 2; i <= 9; ++i) rib.directrix.vertices.push_back(grid_vertex(i, 2));
  ASSERT_TRUE(model.insert_sweep(s, rib).diagnostics.empty());
  s.refine(levels);

  // The scale of the rib: rebuilt locally, its vertices move, the levels stay.
  std::vector<double> before = level_positions(s, levels);
  rib.scaling.k = 1.6;
  ASSERT_TRUE(model.set_params(s, 0, rib).empty());
  ASSERT_TRUE(model.last_edit_local());
  expect_as_refined_afresh(s);
  EXPECT_GT(expect_far_vertices_untouched(before, level_positions(s, levels), {5.5, 2.0, 0.0}, 6.0), 0u);

  // A control-point move, then its undo and redo (regenerations that give back the topology).
  const std::vector<double> with_rib = level_positions(s, levels);
  const int32_t v = grid_vertex(7, 7);
  model.move_vertex(s, v, {7.2, 7.1, 1.4});
  expect_as_refined_afresh(s);
  model.undo(s);
  expect_as_refined_afresh(s);
  const std::vector<double> undone = level_positions(s, levels);
  ASSERT_EQ(undone.size(), with_rib.size());
  for (std::size_t i = 0; i < undone.size(); ++i) ASSERT_NEAR(undone[i], with_rib[i], 1e-12) << i;
  EXPECT_GT(expect_far_vertices_untouched(with_rib, undone, {7.0, 7.0, 0.0}, 2.5), s.level_vertex_count(levels) / 2);
  model.redo(s);
  expect_as_refined_afresh(s);
  model.undo(s);  // the move
  model.undo(s);  // the scale: a regeneration with the same topology
  expect_as_refined_afresh(s);

  // A change of topology keeps them too, renumbered (test_refined_topology).
  model.set_suppressed(s, 0, true);
  EXPECT_EQ(s.refined_level(), levels);
}

}  // namespace
}  // namespace linea::model
