// Unit tests of insertion at a refined level k: the level-k mesh becomes the control mesh, refined back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "core/sweep/pattern.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

// A rib along y = 2 of a 6 x 4 grid, given as a curve so that it snaps onto
// the edges of whichever level it is inserted at; 0.4 wide, 0.2 high.
FeatureParams rib_at_level(int32_t level) {
  FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.2}, {0.1, 0, 0.2}, {0.2, 0, 0}};
  p.directrix.snap_curve = {{1, 2, 0}, {5, 2, 0}};
  p.directrix.snap_tolerance = 0.1;
  p.insertion_level = level;
  return p;
}

std::set<std::array<double, 3>> positions(const mesh::ControlMesh& mesh) {
  std::set<std::array<double, 3>> out;
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v) out.insert(mesh.position(v));
  return out;
}

TEST(SweepLevelInsertion, InsertsAtLevelOneAndRefinesBackToTheWorkingLevel) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  surface.refine(2);  // the stylist works at level 2
  subdiv::Surface reference(surface);
  const mesh::ControlMesh level_one(reference.level_mesh_data(1));  // a 12 x 8 grid of half-unit quads

  const InsertionResult done = insert_feature(surface, rib_at_level(1));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  // The directrix runs along level 1's edges: 9 vertices half a unit apart.
  EXPECT_EQ(done.directrix.size(), 9u);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  EXPECT_EQ(mesh.vertex_count(), level_one.vertex_count() - 9 + 4 * 9);
  EXPECT_EQ(mesh.summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  // The whole control mesh was replaced by level 1 with the feature in it ...
  EXPECT_EQ(done.edit.vertices_before, 35u);
  EXPECT_EQ(done.edit.removed_vertices.size(), 35u);
  EXPECT_EQ(done.edit.added_vertices.size(), mesh.vertex_count());
  // ... whose vertices off the directrix are level 1's, bit for bit.
  const auto now = positions(mesh);
  std::size_t kept = 0;
  for (int32_t v = 0; v < static_cast<int32_t>(level_one.vertex_count()); ++v) {
    const auto& p = level_one.position(v);
    if (std::fabs(p[1] - 2.0) < 1e-12 && p[0] > 0.9 && p[0] < 5.1) continue;  // on the directrix
    EXPECT_TRUE(now.count(p)) << v;
    ++kept;
  }
  EXPECT_EQ(kept, level_one.vertex_count() - 9);
  // The section stands on level 1, 0.2 high, and the surface is refined back to
  // the same density: level 1 of the new control mesh is level 2 of the old one.
  double top = 0.0;
  for (const auto& p : now) top = std::max(top, p[2]);
  EXPECT_EQ(top, 0.2);
  EXPECT_EQ(surface.refined_level(), 1);
}

// The control-mesh path along y = 2 from x = 1 to 5 of the 6 x 4 grid.
std::vector<int32_t> control_path() { return {15, 16, 17, 18, 19}; }

TEST(SweepLevelInsertion, ASectionTooWideForLevelOneGoesIntoLevelZero) {
  FeatureParams wide = rib_at_level(1);
  wide.scaling.alpha = 3.0;  // 1.2 wide: more than level 1's 1-ring (half a unit each side)
  subdiv::Surface fine(to_mesh_data(test::flat_grid(6, 4)), {});
  const InsertionResult moved_down = insert_feature(fine, wide);
  ASSERT_TRUE(moved_down.diagnostics.empty()) << to_string(moved_down.diagnostics.front());
  EXPECT_EQ(moved_down.insertion_level, 0);
  EXPECT_EQ(moved_down.directrix.size(), 5u);  // level 0's edges, a unit apart
  // The same feature as one asked for at level 0, bit for bit.
  wide.insertion_level = 0;
  subdiv::Surface coarse(to_mesh_data(test::flat_grid(6, 4)), {});
  const InsertionResult asked = insert_feature(coarse, wide);
  ASSERT_TRUE(asked.diagnostics.empty());
  EXPECT_EQ(asked.insertion_level, 0);
  const mesh::MeshData a = fine.control_mesh().to_mesh_data(), b = coarse.control_mesh().to_mesh_data();
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.face_sizes, b.face_sizes);
  EXPECT_EQ(a.face_vertices, b.face_vertices);
}

TEST(SweepLevelInsertion, ASectionTooWideForEveryLevelIsRefusedAndChangesNothing) {
  FeatureParams wide = rib_at_level(1);
  wide.scaling.alpha = 12.0;  // 4.8 wide: more than level 0's 2-ring too (two units each side)
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const InsertionResult refused = insert_feature(surface, wide);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_EQ(refused.diagnostics[0].parameter, "section");
  EXPECT_EQ(surface.control_mesh().to_mesh_data().positions, before.positions);
  EXPECT_EQ(surface.control_mesh().to_mesh_data().face_vertices, before.face_vertices);
}

TEST(SweepLevelInsertion, AVertexPathIsCarriedDownToTheLevelThatHoldsTheSection) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  surface.refine(2);  // the stylist works at level 2 and selects level 2's edges
  FeatureParams wide = rib_at_level(2);
  wide.directrix.snap_curve.clear();
  wide.directrix.vertices = surface.level_path(2, control_path(), false);
  ASSERT_EQ(wide.directrix.vertices.size(), 17u);
  wide.scaling.alpha = 3.0;  // too wide for levels 2 (a quarter unit) and 1 (half a unit)
  const InsertionResult done = insert_feature(surface, wide);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.insertion_level, 0);
  EXPECT_EQ(done.directrix, control_path());
  // Level 0 with the feature is the control mesh, refined back to the same density.
  EXPECT_EQ(surface.control_mesh().vertex_count(), 35u - 5u + 4u * 5u);
  EXPECT_EQ(surface.refined_level(), 2);
}

TEST(SweepLevelInsertion, APathOffTheCoarserLevelsEdgesStaysRefused) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  surface.refine(1);
  // Level 1's vertices along y = 2.5, x = 1 .. 5: edge and face children, no level-0 edge under them.
  const mesh::MeshData level_one = surface.level_mesh_data(1);
  std::vector<int32_t> path;
  for (double x = 1.0; x <= 5.0; x += 0.5)
    for (std::size_t v = 0; v < level_one.vertex_count(); ++v)
      if (level_one.positions[3 * v] == x && level_one.positions[3 * v + 1] == 2.5) path.push_back(static_cast<int32_t>(v));
  ASSERT_EQ(path.size(), 9u);
  EXPECT_FALSE(surface.parent_level_path(1, path, false).has_value());
  FeatureParams wide = rib_at_level(1);
  wide.directrix.snap_curve.clear();
  wide.directrix.vertices = path;
  wide.scaling.alpha = 6.0;  // 2.4 wide: more than level 1's 2-ring (a unit each side)
  const InsertionResult refused = insert_feature(surface, wide);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_EQ(surface.control_mesh().vertex_count(), 35u);
}

TEST(SweepLevelInsertion, AClosedPathStartingAtAnEdgeChildMapsToItsParentLoop) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  surface.refine(1);
  const std::vector<int32_t> loop = {8, 9, 16, 15};  // around face (1, 1)
  std::vector<int32_t> fine = surface.level_path(1, loop, true);
  ASSERT_EQ(fine.size(), 8u);
  std::rotate(fine.begin(), fine.begin() + 1, fine.end());  // starts at the child of edge 8-9
  EXPECT_EQ(surface.parent_level_path(1, fine, true), (std::vector<int32_t>{9, 16, 15, 8}));
  fine.pop_back();  // no longer a refined loop
  EXPECT_FALSE(surface.parent_level_path(1, fine, true).has_value());
}

TEST(SweepLevelInsertion, HolesStayHolesAtTheNewControlMesh) {
  mesh::MeshData with_hole = to_mesh_data(test::flat_grid(6, 4));
  with_hole.holes = {23};  // face (5, 3): x in [5, 6], y in [3, 4], far from the rib
  subdiv::Surface surface(with_hole, {});
  const InsertionResult done = insert_feature(surface, rib_at_level(1));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  const mesh::ControlMesh& mesh = surface.control_mesh();
  const std::vector<int32_t> holes = mesh.holes();
  ASSERT_EQ(holes.size(), 4u);  // the hole's four children at level 1
  for (int32_t f : holes)
    for (int32_t v : mesh.face(f)) {
      EXPECT_GE(mesh.position(v)[0], 5.0);
      EXPECT_GE(mesh.position(v)[1], 3.0);
    }
}

TEST(SweepLevelInsertion, APatternGoesIntoLevelOneAsAPatternOfThatLevel) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 8)), {});
  surface.refine(1);
  // Two ribs along y = 2 and y = 6, selected on level 1's edges.
  const std::vector<DirectrixParams> selections = {
      {surface.level_path(1, {15, 16, 17, 18, 19}, false)}, {surface.level_path(1, {43, 44, 45, 46, 47}, false)}};
  FeatureParams rib = rib_at_level(1);
  rib.directrix.snap_curve.clear();
  const PatternResult done = insert_pattern(surface, rib, selections);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  ASSERT_EQ(done.insertions.size(), 2u);
  // The same as the two ribs inserted in turn into level 1 as a mesh of its own.
  subdiv::Surface reference = level_surface(subdiv::Surface(to_mesh_data(test::flat_grid(6, 8)), {}), 1);
  const std::size_t level_one_vertices = reference.control_mesh().vertex_count();
  FeatureParams at_level = rib;
  at_level.insertion_level = 0;
  for (const auto& selection : selections) {
    at_level.directrix = selection;
    ASSERT_TRUE(insert_feature(reference, at_level).diagnostics.empty());
  }
  const mesh::MeshData got = surface.control_mesh().to_mesh_data(), want = reference.control_mesh().to_mesh_data();
  EXPECT_EQ(got.positions, want.positions);
  EXPECT_EQ(got.face_vertices, want.face_vertices);
  EXPECT_EQ(surface.refined_level(), 0);  // it worked at level 1: level 1 is the control mesh now
  // The first member's edit replaces the whole control mesh (63 vertices) by
  // level 1 with that rib; the second is a local edit of the mesh after it.
  EXPECT_EQ(done.insertions[0].edit.removed_vertices.size(), 63u);
  EXPECT_EQ(done.insertions[0].edit.added_vertices.size(), level_one_vertices - 9 + 4 * 9);
  EXPECT_EQ(done.insertions[1].edit.vertices_before, level_one_vertices - 9 + 4 * 9);
  EXPECT_EQ(done.insertions[1].edit.removed_vertices.size(), 9u);
  EXPECT_EQ(done.insertions[1].edit.vertices_after, got.vertex_count());
  for (const auto& insertion : done.insertions) EXPECT_EQ(insertion.insertion_level, 1);
}

TEST(SweepLevelInsertion, LevelsBeyondTheLastAreRefused) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  const InsertionResult result = insert_feature(surface, rib_at_level(subdiv::Surface::max_level + 1));
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].code, DiagnosticCode::insertion_level_invalid);
  EXPECT_EQ(result.diagnostics[0].parameter, "insertion_level");
  EXPECT_EQ(surface.control_mesh().vertex_count(), 35u);
}

}  // namespace
}  // namespace linea::sweep
