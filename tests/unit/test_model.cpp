// Unit tests of the feature model: regeneration equals a fresh build, undo/redo bit-identity, ids, random edits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "core/error.h"
#include "core/model/feature_model.h"
#include "core/model/vertex_move.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/lifted_line.h"
#include "support/surface_snapshot.h"

namespace linea::model {
namespace {

constexpr int nx = 12, ny = 10;

subdiv::Surface bumpy_surface() {
  return subdiv::Surface(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
}

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

sweep::FeatureParams rib(int row, int from, int to, double k = 1.0) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int i = from; i <= to; ++i) p.directrix.vertices.push_back(grid_vertex(i, row));
  p.scaling.k = k;
  return p;
}

using test::Snapshot;
using test::snapshot;
using test::expect_identical;
using test::expect_close;

// Three ribs on separate rows, inserted through the model.
struct Modelled {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  Modelled() {
    for (int row : {2, 5, 8}) EXPECT_TRUE(model.insert_sweep(surface, rib(row, 2, 8)).diagnostics.empty());
  }
};

TEST(FeatureModel, RecordsEveryInsertionWithItsEditAndPersistentDirectrix) {
  Modelled m;
  ASSERT_EQ(m.model.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.model.entry(i).kind, EntryKind::sweep);
    EXPECT_EQ(m.model.applied(i).state, EntryState::active);
    EXPECT_EQ(m.model.entry(i).vertices.size(), 7u);
    EXPECT_EQ(m.model.entry(i).vertices[0], (VertexId{0, grid_vertex(2, 2 + 3 * static_cast<int>(i))}));
    EXPECT_EQ(m.model.applied(i).edit.removed_vertices.size(), 7u);
  }
  EXPECT_EQ(m.model.undo_count(), 3u);
  EXPECT_THROW(m.model.entry(3), Error);
}

TEST(FeatureModel, EditingAScaleEqualsBuildingTheEditedHistoryFromScratch) {
  Modelled m;
  sweep::FeatureParams edited = rib(2, 2, 8, 1.7);
  EXPECT_TRUE(m.model.set_params(m.surface, 0, edited).empty());
  EXPECT_TRUE(m.model.last_edit_local());  // no later rib reads the first one's vertices
  subdiv::Surface scratch = bumpy_surface();
  ASSERT_TRUE(sweep::insert_feature(scratch, edited).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(5, 2, 8)).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(8, 2, 8)).diagnostics.empty());
  expect_close(snapshot(m.surface), snapshot(scratch), 1e-12);
}

TEST(FeatureModel, AnEditOfAFeatureALaterEntryReadsRegeneratesAndStillEqualsScratch) {
  Modelled m;
  const int32_t added = m.model.applied(0).edit.added_vertices.at(1);
  const mesh::Point3 moved{3.0, 2.0, 0.9};
  m.model.move_vertex(m.surface, added, moved);
  sweep::FeatureParams edited = rib(2, 2, 8, 1.3);
  EXPECT_TRUE(m.model.set_params(m.surface, 0, edited).empty());
  EXPECT_FALSE(m.model.last_edit_local());
  subdiv::Surface scratch = bumpy_surface();
  const sweep::InsertionResult first = sweep::insert_feature(scratch, edited);
  ASSERT_TRUE(first.diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(5, 2, 8)).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(8, 2, 8)).diagnostics.empty());
  move_control_vertex(scratch, first.edit.added_vertices.at(1), moved);
  expect_close(snapshot(m.surface), snapshot(scratch), 1e-12);
}

TEST(FeatureModel, ALocalEditMatchesAFullRegeneration) {
  Modelled local, full;
  EXPECT_TRUE(local.model.set_params(local.surface, 1, rib(5, 2, 8, 0.4)).empty());
  EXPECT_TRUE(local.model.last_edit_local());
  // A section of another shape changes the topology: regenerated.
  sweep::FeatureParams other = rib(5, 2, 8, 0.4);
  other.section.points.insert(other.section.points.begin() + 2, {0.0, 0, 0.35});
  EXPECT_TRUE(local.model.set_params(local.surface, 1, other).empty());
  EXPECT_FALSE(local.model.last_edit_local());
  local.model.undo(local.surface);  // back to the local result, by a full regeneration
  full.model.set_suppressed(full.surface, 1, true);
  full.model.remove(full.surface, 1);
  ASSERT_TRUE(full.model.insert_sweep(full.surface, rib(5, 2, 8, 0.4)).diagnostics.empty());
  full.model.reorder(full.surface, 2, 1);
  EXPECT_EQ(snapshot(local.surface).positions.size(), snapshot(full.surface).positions.size());
  expect_close(snapshot(local.surface), snapshot(full.surface), 1e-12);
}

TEST(FeatureModel, EditingTheDirectrixEqualsBuildingFromScratch) {
  Modelled m;
  // Start the middle rib one edge later; the directrix is read in the mesh before it.
  sweep::FeatureParams later = rib(5, 3, 8);
  EXPECT_TRUE(m.model.set_params(m.surface, 1, later).empty());
  subdiv::Surface scratch = bumpy_surface();
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(2, 2, 8)).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, later).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(8, 2, 8)).diagnostics.empty());
  expect_close(snapshot(m.surface), snapshot(scratch), 1e-12);
  EXPECT_EQ(m.model.applied(1).vertices.front(), grid_vertex(3, 5));
}

TEST(FeatureModel, AnEditThatDoesNotFitChangesNothingAndReportsWhy) {
  Modelled m;
  const Snapshot before = snapshot(m.surface);
  const auto found = m.model.set_params(m.surface, 0, rib(2, 2, 8, -1.0));
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().code, sweep::DiagnosticCode::negative_scale);
  expect_identical(before, snapshot(m.surface));
  EXPECT_EQ(m.model.undo_count(), 3u);
  EXPECT_THROW(m.model.set_params(m.surface, 0, rib(2, 2, 500)), Error);  // vertex beyond the mesh
  expect_identical(before, snapshot(m.surface));
}

TEST(FeatureModel, SuppressingEqualsTheHistoryWithoutTheFeature) {
  Modelled m;
  m.model.set_suppressed(m.surface, 1, true);
  EXPECT_EQ(m.model.applied(1).state, EntryState::suppressed);
  subdiv::Surface scratch = bumpy_surface();
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(2, 2, 8)).diagnostics.empty());
  ASSERT_TRUE(sweep::insert_feature(scratch, rib(8, 2, 8)).diagnostics.empty());
  expect_close(snapshot(m.surface), snapshot(scratch), 1e-12);
  m.model.set_suppressed(m.surface, 1, false);
  EXPECT_EQ(m.model.applied(1).state, EntryState::active);
}

TEST(FeatureModel, UndoRestoresBitIdenticallyAndRedoReapplies) {
  Modelled m;
  std::vector<Snapshot> states{snapshot(m.surface)};
  EXPECT_TRUE(m.model.set_params(m.surface, 0, rib(2, 2, 8, 0.6)).empty());
  states.push_back(snapshot(m.surface));
  m.model.set_suppressed(m.surface, 2, true);
  states.push_back(snapshot(m.surface));
  m.model.remove(m.surface, 1);
  states.push_back(snapshot(m.surface));
  m.model.move_vertex(m.surface, grid_vertex(1, 1), {1.0, 1.0, 0.75});
  states.push_back(snapshot(m.surface));
  m.model.reorder(m.surface, 0, 2);
  states.push_back(snapshot(m.surface));
  for (std::size_t back = states.size() - 1; back > 0; --back) {
    m.model.undo(m.surface);
    expect_identical(states[back - 1], snapshot(m.surface));
  }
  for (std::size_t forward = 1; forward < states.size(); ++forward) {
    m.model.redo(m.surface);
    expect_identical(states[forward], snapshot(m.surface));
  }
  EXPECT_THROW(m.model.redo(m.surface), Error);
}

TEST(FeatureModel, UndoingEveryInsertionGivesBackTheBaseMesh) {
  Modelled m;
  const Snapshot base = snapshot(bumpy_surface());
  for (int i = 0; i < 3; ++i) m.model.undo(m.surface);
  expect_identical(base, snapshot(m.surface));
  EXPECT_EQ(m.model.size(), 0u);
  EXPECT_THROW(m.model.undo(m.surface), Error);
}

TEST(FeatureModel, AControlPointMoveKeepsEveryIndexAndItsVertexIdentity) {
  Modelled m;
  const Snapshot before = snapshot(m.surface);
  const int32_t v = grid_vertex(10, 9);
  m.model.move_vertex(m.surface, v, {10.0, 9.0, 2.0});
  const Snapshot after = snapshot(m.surface);
  EXPECT_EQ(before.loops, after.loops);
  for (std::size_t i = 0; i < before.positions.size(); ++i)
    if (i / 3 != static_cast<std::size_t>(v)) EXPECT_EQ(before.positions[i], after.positions[i]);
  EXPECT_EQ(m.surface.control_mesh().position(v)[2], 2.0);
  EXPECT_EQ(m.model.entry(3).vertices.front(), (VertexId{0, v}));
  EXPECT_THROW(m.model.move_vertex(m.surface, -1, {0, 0, 0}), Error);
  EXPECT_THROW(m.model.move_vertex(m.surface, v, {0, std::nan(""), 0}), Error);
  EXPECT_EQ(m.model.size(), 4u);
}

TEST(FeatureModel, AFeatureWhoseVerticesAreGoneFailsWithDiagnosticsInsteadOfCorrupting) {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 2, 8)).diagnostics.empty());
  // Move a vertex the rib added, then delete the rib: the move has nothing to stand on.
  const int32_t added = model.applied(0).edit.added_vertices.at(1);
  model.move_vertex(surface, added, {3.0, 5.0, 1.0});
  EXPECT_EQ(model.entry(1).vertices.front().owner, model.entry(0).id);
  const Snapshot with_both = snapshot(surface);
  model.remove(surface, 0);
  ASSERT_EQ(model.size(), 1u);
  EXPECT_EQ(model.applied(0).state, EntryState::failed);
  ASSERT_EQ(model.applied(0).diagnostics.size(), 1u);
  EXPECT_EQ(model.applied(0).diagnostics[0].parameter, "vertex[0]");
  expect_identical(snapshot(bumpy_surface()), snapshot(surface));
  model.undo(surface);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  expect_identical(with_both, snapshot(surface));
}

TEST(FeatureModel, AReorderThatWouldBreakAFeatureIsRefused) {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  ASSERT_TRUE(model.insert_sweep(surface, rib(5, 2, 8)).diagnostics.empty());
  model.move_vertex(surface, model.applied(0).edit.added_vertices.at(1), {3.0, 5.0, 1.0});
  const Snapshot before = snapshot(surface);
  EXPECT_THROW(model.reorder(surface, 1, 0), Error);
  expect_identical(before, snapshot(surface));
  EXPECT_EQ(model.undo_count(), 2u);
}

TEST(FeatureModel, CreasesAfterTheFirstFeatureAreHistoryEntries) {
  Modelled m;
  const int32_t a = grid_vertex(10, 1), b = grid_vertex(11, 1);
  m.model.set_edge_crease(m.surface, a, b, 2.5);
  ASSERT_EQ(m.model.size(), 4u);
  EXPECT_EQ(m.model.entry(3).kind, EntryKind::crease);
  m.model.set_suppressed(m.surface, 0, true);  // regenerates: the crease is applied again
  EXPECT_EQ(m.surface.edge_sharpness(a, b), 2.5);
  m.model.undo(m.surface);
  m.model.undo(m.surface);
  EXPECT_EQ(m.surface.edge_sharpness(a, b), 0.0);
}

using test::lifted_line;

// 200 random operations, character lines among them: the surface stays a
// valid 2-manifold with the grid's Euler characteristic, each recorded
// change undoes to the state before it and redoes to the state after it
// bit for bit, every 25 steps the history built from scratch gives the
// same surface, and undoing them all gives back the base.
TEST(FeatureModel, TwoHundredRandomOperationsKeepTheSurfaceValid) {
  subdiv::Surface surface = bumpy_surface();
  FeatureModel model;
  std::mt19937 random(7);
  const auto pick = [&](int n) { return static_cast<int>(random() % static_cast<unsigned>(n)); };
  std::size_t done = 0, lines = 0, total_solves = 0, total_reuses = 0;
  for (int step = 0; step < 200; ++step) {
    const std::size_t n = model.size();
    const Snapshot before = snapshot(surface);
    const std::size_t undo_before = model.undo_count();
    try {
      switch (pick(9)) {
        case 0:
        case 1: {
          const int row = 1 + pick(ny - 1), from = 1 + pick(5);
          if (model.insert_sweep(surface, rib(row, from, from + 2 + pick(4), 0.5 + 0.1 * pick(10))).diagnostics.empty())
            ++done;
          break;
        }
        case 2:
          if (n == 0) break;
          if (model.set_params(surface, static_cast<std::size_t>(pick(int(n))), rib(1 + pick(ny - 1), 2, 6, 0.8)).empty())
            ++done;
          break;
        case 3:
          if (n == 0) break;
          model.set_suppressed(surface, static_cast<std::size_t>(pick(int(n))), pick(2) == 0);
          ++done;
          break;
        case 4:
          if (n == 0) break;
          model.remove(surface, static_cast<std::size_t>(pick(int(n))));
          ++done;
          break;
        case 5:
          if (model.undo_count() > 0) model.undo(surface);
          break;
        case 6:
          model.move_vertex(surface, pick(int(surface.control_mesh().vertex_count())),
                            {double(pick(12)), double(pick(10)), 0.1 * pick(5)});
          ++done;
          break;
        case 7: {  // a character line (at most three): one that does not fit throws and changes nothing
          std::size_t count = 0;
          for (std::size_t i = 0; i < n; ++i) count += model.entry(i).kind == EntryKind::character_line;
          if (count >= 3) break;
          model.apply_character_line(surface, lifted_line(3.0 + pick(7), 3.0 + pick(5), 0.1 + 0.05 * pick(4)));
          ++lines;
          ++done;
          break;
        }
        case 8: {  // a character line's parameters edited
          std::vector<std::size_t> found;
          for (std::size_t i = 0; i < n; ++i)
            if (model.entry(i).kind == EntryKind::character_line) found.push_back(i);
          if (found.empty()) break;
          if (model.set_charline_params(surface, found[static_cast<std::size_t>(pick(int(found.size())))],
                                        lifted_line(3.0 + pick(7), 3.0 + pick(5), 0.1 + 0.05 * pick(4)))
                  .empty())
            ++done;
          break;
        }
      }
    } catch (const Error& error) {
      // Refused operations (a directrix vertex beyond the mesh before that entry, ...) change nothing.
      EXPECT_NE(error.status(), Status::internal_error) << error.what();
    }
    total_solves += model.last_charline_solves();
    total_reuses += model.last_charline_reuses();
    if (model.undo_count() == undo_before + 1) {  // a recorded change: undo and redo it once
      const Snapshot after = snapshot(surface);
      model.undo(surface);
      expect_identical(before, snapshot(surface));
      model.redo(surface);
      expect_identical(after, snapshot(surface));
    }
    if (step % 25 == 24) {  // the history built from scratch gives the same surface
      std::vector<Entry> entries;
      for (std::size_t i = 0; i < model.size(); ++i) entries.push_back(model.entry(i));
      std::unique_ptr<subdiv::Surface> scratch;
      if (model.base()) {
        FeatureModel::rebuild(std::make_shared<const subdiv::Surface>(*model.base()), entries, model.next_id(),
                              scratch);
        expect_identical(snapshot(*scratch), snapshot(surface));
      }
    }
    ASSERT_NO_THROW(mesh::ControlMesh(surface.control_mesh().to_mesh_data())) << "step " << step;
    EXPECT_EQ(surface.control_mesh().summary(mesh::Scheme::catmull_clark).euler_characteristic, 1) << step;
    ASSERT_EQ(surface.control_mesh().summary(mesh::Scheme::catmull_clark).components, 1u) << step;
  }
  EXPECT_GT(done, 50u);
  EXPECT_GE(lines, 5u);
  // Both ways of applying a line again ran, and gave the from-scratch bits above.
  EXPECT_GT(total_solves, 0u);
  EXPECT_GT(total_reuses, 0u);
  while (model.undo_count() > 0) model.undo(surface);
  expect_identical(snapshot(bumpy_surface()), snapshot(surface));
}

}  // namespace
}  // namespace linea::model
