// Unit tests of a directrix given at a refined insertion level in the feature history: kept through regenerations.
#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"
#include "core/model/feature_model.h"
#include "core/sweep/insertion.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/surface_snapshot.h"

namespace linea::model {
namespace {

constexpr int nx = 12, ny = 10;

subdiv::Surface bumpy_surface() {
  return subdiv::Surface(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
}

// Control vertices (from, row) .. (to, row).
std::vector<int32_t> row_path(int row, int from = 2, int to = 8) {
  std::vector<int32_t> path;
  for (int i = from; i <= to; ++i) path.push_back(row * (nx + 1) + i);
  return path;
}

sweep::FeatureParams coarse_rib(int row, double k = 1.0) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  p.directrix.vertices = row_path(row);
  p.scaling.k = k;
  return p;
}

// A narrow rib at level 1 along the refinement of control row `row`, as a
// host names it: through linea_surface_level_path on `surface`.
sweep::FeatureParams fine_rib(const subdiv::Surface& surface, int row) {
  subdiv::Surface levels(surface);
  if (levels.refined_level() < 1) levels.refine(1);
  sweep::FeatureParams p;
  p.section.points = {{-0.05, 0, 0}, {-0.02, 0, 0.1}, {0.02, 0, 0.1}, {0.05, 0, 0}};
  p.directrix.vertices = levels.level_path(1, row_path(row), false);
  p.insertion_level = 1;
  return p;
}

using test::expect_identical;
using test::Snapshot;
using test::snapshot;

TEST(ModelLevelDirectrix, ARefinedPathIsKeptAsTheControlPathItRefinesFrom) {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  const sweep::FeatureParams rib = fine_rib(surface, 5);
  ASSERT_EQ(rib.directrix.vertices.size(), 13u);  // 2 (7 - 1) + 1 level-1 vertices
  ASSERT_TRUE(model.insert_sweep(surface, rib).diagnostics.empty());
  // The 7 control vertices of row 5, as persistent ids of the base mesh.
  const std::vector<int32_t> row = row_path(5);
  ASSERT_EQ(model.entry(0).vertices.size(), row.size());
  for (std::size_t k = 0; k < row.size(); ++k) {
    EXPECT_EQ(model.entry(0).vertices[k].owner, 0) << k;  // the base mesh's
    EXPECT_EQ(model.entry(0).vertices[k].local, row[k]) << k;
  }
  EXPECT_TRUE(model.entry(0).params.directrix.vertices.empty());

  subdiv::Surface direct = bumpy_surface();
  ASSERT_TRUE(sweep::insert_feature(direct, rib).diagnostics.empty());
  const Snapshot inserted = snapshot(surface);
  expect_identical(inserted, snapshot(direct));
  // A regeneration (undo and redo) inserts it again where it was.
  model.undo(surface);
  expect_identical(snapshot(surface), snapshot(bumpy_surface()));
  model.redo(surface);
  EXPECT_EQ(model.applied(0).state, EntryState::active);
  expect_identical(snapshot(surface), inserted);
}

TEST(ModelLevelDirectrix, AnEditBeforeItRenumbersTheLevelAndTheRibFollows) {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, coarse_rib(2)).diagnostics.empty());
  ASSERT_TRUE(model.insert_sweep(surface, fine_rib(surface, 7)).diagnostics.empty());
  // A higher first rib: the level-1 mesh the second one goes into is made
  // afresh, its vertices numbered anew.
  sweep::FeatureParams higher = coarse_rib(2, 1.5);
  ASSERT_TRUE(model.set_params(surface, 0, higher).empty());
  ASSERT_EQ(model.applied(1).state, EntryState::active);

  subdiv::Surface scratch = bumpy_surface();
  ASSERT_TRUE(sweep::insert_feature(scratch, higher).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, fine_rib(scratch, 7)).diagnostics.empty());
  expect_identical(snapshot(surface), snapshot(scratch));
}

TEST(ModelLevelDirectrix, OnLevelsUpdatedInPlaceUndoAndRedoGiveTheSameBits) {
  subdiv::Surface surface = bumpy_surface();
  surface.refine(1);
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, coarse_rib(2)).diagnostics.empty());
  ASSERT_EQ(surface.refined_level(), 1);  // updated where the rib went, numbered by slot
  const sweep::FeatureParams rib = fine_rib(surface, 7);
  ASSERT_TRUE(model.insert_sweep(surface, rib).diagnostics.empty());
  EXPECT_EQ(model.entry(1).vertices.size(), 7u);
  const Snapshot inserted = snapshot(surface);
  model.undo(surface);
  model.redo(surface);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  expect_identical(snapshot(surface), inserted);
}

TEST(ModelLevelDirectrix, APathOffTheRefinedControlEdgesIsRefusedAndNothingChanges) {
  subdiv::Surface surface = bumpy_surface();
  surface.refine(1);
  FeatureModel model;
  // Level-1 vertices of row 5 from its second level-1 vertex on: an edge
  // path of level 1 that starts on an edge child, which no control path
  // refines to.
  sweep::FeatureParams rib = fine_rib(surface, 5);
  rib.directrix.vertices.erase(rib.directrix.vertices.begin());
  const Snapshot before = snapshot(surface);
  try {
    model.insert_sweep(surface, rib);
    FAIL() << "expected a refusal";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("params.directrix"), std::string::npos) << e.what();
  }
  expect_identical(snapshot(surface), before);
  EXPECT_EQ(model.size(), 0u);
}

}  // namespace
}  // namespace linea::model
