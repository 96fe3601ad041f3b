// Unit tests of insertion at a refined level k: the level-k mesh becomes the control mesh, refined back.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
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

TEST(SweepLevelInsertion, ASectionTooWideForLevelOneFitsAtLevelZero) {
  FeatureParams wide = rib_at_level(1);
  wide.scaling.alpha = 3.0;  // 1.2 wide: more than level 1's 1-ring (half a unit each side)
  subdiv::Surface fine(to_mesh_data(test::flat_grid(6, 4)), {});
  const InsertionResult refused = insert_feature(fine, wide);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_EQ(fine.control_mesh().vertex_count(), 35u);  // nothing changed
  wide.insertion_level = 0;
  subdiv::Surface coarse(to_mesh_data(test::flat_grid(6, 4)), {});
  EXPECT_TRUE(insert_feature(coarse, wide).diagnostics.empty());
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
