// Unit tests of undo and redo done in place: the last insertion reverted or applied again, a local rebuild both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/level_correspondence.h"
#include "support/lifted_line.h"
#include "support/mesh_state.h"
#include "support/surface_levels.h"

namespace linea::model {
namespace {

constexpr int nx = 14, ny = 10;

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

// A bumpy grid with a crease crossing rows 4 to 6 and a corner: the ribs
// below cut through both, so their edits remove creased edges.
subdiv::Surface creased_surface() {
  subdiv::Surface s(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
  for (int j = 3; j < 7; ++j) s.set_edge_sharpness(grid_vertex(5, j), grid_vertex(5, j + 1), 2.0);
  s.set_vertex_sharpness(grid_vertex(9, 5), 1.5);
  return s;
}

sweep::FeatureParams rib(int row, int from, int to, double k = 1.0) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int i = from; i <= to; ++i) p.directrix.vertices.push_back(grid_vertex(i, row));
  p.scaling.k = k;
  return p;
}

test::MeshState state(const subdiv::Surface& s) { return test::state_of(s.control_mesh()); }

// The history as it stands, built again from the base by a regeneration.
std::unique_ptr<subdiv::Surface> rebuilt(const FeatureModel& model) {
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < model.size(); ++i) entries.push_back(model.entry(i));
  std::unique_ptr<subdiv::Surface> surface;
  FeatureModel::rebuild(std::make_shared<const subdiv::Surface>(*model.base()), entries, model.next_id(), surface);
  return surface;
}

TEST(ModelUndoInPlace, TheLastRibsAreRevertedAndAppliedAgainBitForBit) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  std::vector<test::MeshState> states{state(surface)};
  for (int row : {2, 5, 8}) {
    ASSERT_TRUE(model.insert_sweep(surface, rib(row, 3, 10)).diagnostics.empty());
    states.push_back(state(surface));
  }
  for (std::size_t back = states.size() - 1; back > 0; --back) {
    model.undo(surface);
    EXPECT_TRUE(model.last_change_in_place()) << "undo " << back;
    EXPECT_TRUE(state(surface) == states[back - 1]) << "undo " << back;
  }
  EXPECT_EQ(model.size(), 0u);
  for (std::size_t forward = 1; forward < states.size(); ++forward) {
    model.redo(surface);
    EXPECT_TRUE(model.last_change_in_place()) << "redo " << forward;
    EXPECT_TRUE(state(surface) == states[forward]) << "redo " << forward;
  }
  EXPECT_TRUE(state(*rebuilt(model)) == states.back());
}

// The ids follow the revert: a move of a vertex the rib added, undone with
// the rib and both redone, lands on the same vertex; a new rib along the row
// the undone one took equals the history built from scratch.
TEST(ModelUndoInPlace, VertexIdsFollowTheRevertedEdit) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(2, 3, 10)).diagnostics.empty());
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 3, 10)).diagnostics.empty());
  const int32_t added = model.applied(1).edit.added_vertices.at(3);
  model.move_vertex(surface, added, {6.0, 5.0, 1.2});
  const test::MeshState all = state(surface);
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  model.redo(surface);
  model.redo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == all);
  EXPECT_EQ(surface.control_mesh().position(added)[2], 1.2);

  model.undo(surface);
  model.undo(surface);
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 4, 11, 0.7)).diagnostics.empty());
  EXPECT_EQ(model.redo_count(), 0u);
  // An edit of the first rib regenerates the history through the ids.
  sweep::FeatureParams higher = rib(2, 3, 10, 1.4);
  EXPECT_TRUE(model.set_params(surface, 0, higher).empty());
  subdiv::Surface scratch = creased_surface();
  ASSERT_TRUE(sweep::insert_feature(scratch, higher).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(5, 4, 11, 0.7)).diagnostics.empty());
  EXPECT_TRUE(state(surface) == state(scratch));
  EXPECT_TRUE(state(*rebuilt(model)) == state(surface));
}

TEST(ModelUndoInPlace, AMoveAndACharacterLineAreTakenBackAndSolvedAgain) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(2, 3, 10)).diagnostics.empty());
  const test::MeshState with_rib = state(surface);
  model.move_vertex(surface, grid_vertex(1, 8), {1.0, 8.0, 0.9});
  const test::MeshState with_move = state(surface);
  model.apply_character_line(surface, test::lifted_line(11.0, 7.0, 0.2));
  const test::MeshState with_line = state(surface);
  ASSERT_FALSE(state(surface) == with_move);  // the line moved vertices
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == with_move);
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == with_rib);
  model.redo(surface);
  model.redo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.applied(2).state, EntryState::active);
  EXPECT_TRUE(state(surface) == with_line);
}

TEST(ModelUndoInPlace, TheUndoAndRedoOfALocalScaleEditAreLocalToo) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  for (int row : {2, 5, 8}) ASSERT_TRUE(model.insert_sweep(surface, rib(row, 3, 10)).diagnostics.empty());
  const test::MeshState before = state(surface);
  EXPECT_TRUE(model.set_params(surface, 1, rib(5, 3, 10, 1.6)).empty());
  ASSERT_TRUE(model.last_edit_local());
  const test::MeshState after = state(surface);
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == before);
  EXPECT_EQ(model.entry(1).params.scaling.k, 1.0);
  model.redo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == after);
  EXPECT_EQ(model.entry(1).params.scaling.k, 1.6);
  EXPECT_TRUE(state(*rebuilt(model)) == after);
}

// Suppressing, restoring and deleting the last entry, and the undo and
// redo of each, change it alone: done in place, each state equal to the
// history built from scratch.
TEST(ModelUndoInPlace, TheLastEntrySuppressedRestoredAndDeletedInPlace) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(2, 3, 10)).diagnostics.empty());
  const test::MeshState one = state(surface);
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 3, 10)).diagnostics.empty());
  const test::MeshState two = state(surface);
  const std::vector<int32_t> directrix = model.applied(1).vertices;
  model.set_suppressed(surface, 1, true);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_EQ(model.applied(1).state, EntryState::suppressed);
  EXPECT_EQ(model.applied(1).vertices, directrix);  // as a regeneration resolves them
  EXPECT_TRUE(state(surface) == one);
  EXPECT_TRUE(state(*rebuilt(model)) == one);
  model.set_suppressed(surface, 1, false);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_TRUE(state(surface) == two);
  model.undo(surface);  // the restore
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == one);
  model.undo(surface);  // the suppression
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
  model.remove(surface, 1);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_EQ(model.size(), 1u);
  EXPECT_TRUE(state(surface) == one);
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
  model.redo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == one);
  // Not the last entry: a regeneration.
  ASSERT_TRUE(model.insert_sweep(surface, rib(8, 3, 10)).diagnostics.empty());
  model.set_suppressed(surface, 0, true);
  EXPECT_FALSE(model.last_change_in_place());
  EXPECT_TRUE(state(*rebuilt(model)) == state(surface));
}

TEST(ModelUndoInPlace, StepsThatCannotBeDoneInPlaceRegenerate) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  for (int row : {2, 5}) ASSERT_TRUE(model.insert_sweep(surface, rib(row, 3, 10)).diagnostics.empty());
  const test::MeshState two = state(surface);
  model.set_suppressed(surface, 0, true);
  model.undo(surface);  // a suppression: the entries after it are applied again
  EXPECT_FALSE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
  model.set_edge_crease(surface, grid_vertex(12, 1), grid_vertex(13, 1), 3.0);
  model.undo(surface);  // a crease edit copies the control mesh anyway
  EXPECT_FALSE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
  model.reorder(surface, 1, 0);
  model.insert_sweep(surface, rib(8, 3, 10));
  model.undo(surface);  // the last insertion, in place
  EXPECT_TRUE(model.last_change_in_place());
  model.undo(surface);  // the reorder
  EXPECT_FALSE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
}

// Refined levels held follow the revert as they follow an insertion: each
// equals a fresh refinement of the control mesh up to its numbering.
TEST(ModelUndoInPlace, RefinedLevelsFollowTheRevertedEdit) {
  subdiv::Surface surface = creased_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(2, 3, 10)).diagnostics.empty());
  surface.refine(2);
  const test::MeshState one = state(surface);
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 3, 10)).diagnostics.empty());
  const test::MeshState two = state(surface);
  const auto expect_as_refined_afresh = [&](const char* when) {
    ASSERT_EQ(surface.refined_level(), 2) << when;
    subdiv::Surface fresh(surface.control_mesh().to_mesh_data(), surface.options());
    fresh.refine(2);
    for (int l = 1; l <= 2; ++l) {
      const std::string what = std::string(when) + ", level " + std::to_string(l);
      test::expect_same_level(test::level_arrays(surface, l), test::level_arrays(fresh, l), what.c_str());
    }
  };
  model.undo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == one);
  expect_as_refined_afresh("after the undo");
  EXPECT_GT(surface.last_recomputed(), 0u);
  model.redo(surface);
  EXPECT_TRUE(model.last_change_in_place());
  EXPECT_TRUE(state(surface) == two);
  expect_as_refined_afresh("after the redo");
}

}  // namespace
}  // namespace linea::model
