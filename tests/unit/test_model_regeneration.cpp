// Unit tests of regeneration from the first affected entry: late edits of a long history equal a fresh build.
#include <gtest/gtest.h>

#include <cstring>

#include "core/model/feature_model.h"
#include "core/model/vertex_move.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/surface_snapshot.h"

namespace linea::model {
namespace {

constexpr int nx = 16, ny = 26;
constexpr std::size_t ribs = 12;

subdiv::Surface bumpy_surface() {
  return subdiv::Surface(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
}

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

// Rib r lies on row 2 + 2r: two rows apart, so each reads its neighbours' vertices.
sweep::FeatureParams rib(std::size_t r, double k = 1.0, bool five_points = false) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  if (five_points) p.section.points.insert(p.section.points.begin() + 2, {0.0, 0, 0.35});
  const int row = 2 + 2 * static_cast<int>(r);
  for (int i = 3; i <= 12; ++i) p.directrix.vertices.push_back(grid_vertex(i, row));
  p.scaling.k = k;
  return p;
}

using test::Snapshot;
using test::snapshot;
using test::expect_identical;
using test::expect_close;

// The ribs built one after the other with no model at all.
Snapshot scratch(const std::vector<sweep::FeatureParams>& features) {
  subdiv::Surface s = bumpy_surface();
  for (const auto& p : features) EXPECT_TRUE(sweep::insert_feature(s, p).diagnostics.empty());
  return snapshot(s);
}

std::vector<sweep::FeatureParams> all_ribs() {
  std::vector<sweep::FeatureParams> out;
  for (std::size_t r = 0; r < ribs; ++r) out.push_back(rib(r));
  return out;
}

struct Modelled {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  Modelled() {
    for (std::size_t r = 0; r < ribs; ++r) EXPECT_TRUE(model.insert_sweep(surface, rib(r)).diagnostics.empty());
  }
};

TEST(ModelRegeneration, ALateEditEqualsAFreshBuildAndTheNextOneThereReappliesNothingBeforeIt) {
  Modelled m;
  const Snapshot original = snapshot(m.surface);
  const std::size_t late = ribs - 3;
  // A section with another number of points changes the topology: regenerated.
  sweep::FeatureParams edited = rib(late, 1.0, true);
  ASSERT_TRUE(m.model.set_params(m.surface, late, edited).empty());
  EXPECT_FALSE(m.model.last_edit_local());
  std::vector<sweep::FeatureParams> expected = all_ribs();
  expected[late] = edited;
  expect_close(snapshot(m.surface), scratch(expected));
  // The first edit there started from the base and kept the state before it.
  EXPECT_EQ(m.model.last_regeneration_start(), 0u);
  EXPECT_EQ(m.model.last_reapplied(), ribs);
  EXPECT_EQ(m.model.checkpoint_index(), late);

  // Every later change there re-applies only the entries from it on.
  const Snapshot after_edit = snapshot(m.surface);
  m.model.set_suppressed(m.surface, late, true);
  EXPECT_EQ(m.model.last_regeneration_start(), late);
  EXPECT_EQ(m.model.last_reapplied(), ribs - late);
  expected.erase(expected.begin() + static_cast<std::ptrdiff_t>(late));
  expect_close(snapshot(m.surface), scratch(expected));
  m.model.undo(m.surface);
  EXPECT_EQ(m.model.last_reapplied(), ribs - late);
  expect_identical(after_edit, snapshot(m.surface));
  m.model.undo(m.surface);
  EXPECT_EQ(m.model.last_reapplied(), ribs - late);
  expect_identical(original, snapshot(m.surface));
  m.model.redo(m.surface);
  expect_identical(after_edit, snapshot(m.surface));
  EXPECT_EQ(m.model.last_regeneration_start(), late);
}

TEST(ModelRegeneration, DeletingAndReorderingLateEntriesEqualFreshBuilds) {
  Modelled m;
  const Snapshot original = snapshot(m.surface);
  m.model.remove(m.surface, ribs - 2);
  std::vector<sweep::FeatureParams> expected = all_ribs();
  expected.erase(expected.end() - 2);
  expect_close(snapshot(m.surface), scratch(expected));
  EXPECT_EQ(m.model.checkpoint_index(), ribs - 2);
  m.model.undo(m.surface);
  expect_identical(original, snapshot(m.surface));
  EXPECT_EQ(m.model.last_reapplied(), 2u);

  // A reorder affects the history from the earlier of its two positions.
  m.model.reorder(m.surface, ribs - 1, ribs - 2);
  EXPECT_EQ(m.model.last_regeneration_start(), ribs - 2);
  EXPECT_EQ(m.model.last_reapplied(), 2u);
  expected = all_ribs();
  std::swap(expected[ribs - 1], expected[ribs - 2]);
  expect_close(snapshot(m.surface), scratch(expected));
  m.model.undo(m.surface);
  expect_identical(original, snapshot(m.surface));
}

TEST(ModelRegeneration, AnEditBeforeTheCheckpointStartsEarlierAndStillEqualsAFreshBuild) {
  Modelled m;
  // A control-point move on a vertex the fourth rib added: the fourth rib is
  // now read by a later entry, so editing it regenerates.
  const int32_t added = m.model.applied(3).edit.added_vertices.at(4);
  const mesh::Point3 moved{7.0, 8.0, 1.1};
  m.model.move_vertex(m.surface, added, moved);
  // The last rib, no longer the last entry, suppressed by a regeneration.
  m.model.set_suppressed(m.surface, ribs - 1, true);
  ASSERT_FALSE(m.model.last_change_in_place());
  ASSERT_EQ(m.model.checkpoint_index(), ribs - 1);
  sweep::FeatureParams edited = rib(3, 1.4);
  ASSERT_TRUE(m.model.set_params(m.surface, 3, edited).empty());
  EXPECT_FALSE(m.model.last_edit_local());
  EXPECT_EQ(m.model.last_regeneration_start(), 0u);  // the checkpoint lay after entry 3
  EXPECT_EQ(m.model.checkpoint_index(), 3u);
  subdiv::Surface s = bumpy_surface();
  int32_t moved_index = -1;
  for (std::size_t r = 0; r + 1 < ribs; ++r) {
    const sweep::InsertionResult result = sweep::insert_feature(s, r == 3 ? edited : rib(r));
    ASSERT_TRUE(result.diagnostics.empty());
    if (r == 3) moved_index = result.edit.added_vertices.at(4);
  }
  // The later ribs renumber nothing of the fourth rib's vertices here (they
  // reuse the slots they free), so the moved vertex keeps its index.
  move_control_vertex(s, moved_index, moved);
  expect_close(snapshot(m.surface), snapshot(s));
  // A local edit of an entry before the checkpoint makes it stale: it is
  // dropped, and the next regeneration starts from the base again.
  ASSERT_TRUE(m.model.set_params(m.surface, ribs - 1, rib(ribs - 1, 0.9)).empty());  // suppressed: regenerated
  ASSERT_EQ(m.model.checkpoint_index(), ribs - 1);
  ASSERT_TRUE(m.model.set_params(m.surface, ribs - 2, rib(ribs - 2, 0.7)).empty());
  EXPECT_TRUE(m.model.last_edit_local());
  EXPECT_EQ(m.model.checkpoint_index(), 0u);
  m.model.set_suppressed(m.surface, ribs - 1, false);
  EXPECT_EQ(m.model.last_regeneration_start(), 0u);
}

}  // namespace
}  // namespace linea::model
