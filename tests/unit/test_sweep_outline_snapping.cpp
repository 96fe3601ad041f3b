// Unit tests of snapping a boss outline drawn through mesh vertices whose half-way point falls mid-edge.
#include <gtest/gtest.h>

#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "core/sweep/region_sweep.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

// A flat grid with uneven columns (x = 0, 1, 2, 3, 4.5, 6, 7, 8) and unit rows (y = 0..4).
constexpr double columns[] = {0, 1, 2, 3, 4.5, 6, 7, 8};
constexpr int nx = 7, ny = 4;
int32_t at(int i, int j) { return j * (nx + 1) + i; }

mesh::MeshData uneven_grid() {
  test::TestMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_vertex(columns[i], j, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return test::to_mesh_data(m);
}

// Drawn from (3, 1) round the faces between x = 2 and 6, y = 1 and 3: half way
// round (6 of 12) is (5, 3), 0.5 from the nearest vertex, farther than the
// snapping tolerance (a tenth of the outline's diagonal, 0.447). The vertex at
// the outline's own corner (6, 3) next to it is where the loop turns back.
FeatureParams uneven_boss() {
  FeatureParams p;
  p.feature_class = FeatureClass::boss;
  p.section.points = {{3, 1, 0}, {6, 1, 0}, {6, 3, 0}, {2, 3, 0}, {2, 1, 0}};
  p.section.closed = true;
  p.directrix.curve = {{4, 2, 0}, {4, 2, 0.5}};
  return p;
}

TEST(SweepOutlineSnapping, AnOutlineWhoseHalfWayPointIsMidEdgeSnapsOntoItsLoop) {
  const mesh::ControlMesh mesh(uneven_grid());
  const SectionRegion region = section_region(mesh, uneven_boss().section);
  EXPECT_EQ(region.loop.size(), 10u);
  EXPECT_EQ(region.faces.size(), 6u);
  EXPECT_EQ(region.interior, (std::vector<int32_t>{at(3, 2), at(4, 2)}));
}

TEST(SweepOutlineSnapping, TheBossOnItInserts) {
  subdiv::Surface surface(uneven_grid(), {});
  const InsertionResult result = insert_feature(surface, uneven_boss());
  ASSERT_TRUE(result.diagnostics.empty()) << result.diagnostics.front().message;
  EXPECT_EQ(result.edit.removed_faces.size(), 6u);
  EXPECT_EQ(result.section_loop.size(), 10u);
}

}  // namespace
}  // namespace linea::sweep
