// Unit tests of a recorded character line re-applied without a new solve when an edit does not reach what it read.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/surface_snapshot.h"

namespace linea::model {
namespace {

// A flat 24 x 14 grid of unit squares: the line lies at the left, the far
// edits at the right.
constexpr int nx = 24, ny = 14;

subdiv::Surface flat_surface() { return subdiv::Surface(test::to_mesh_data(test::flat_grid(nx, ny)), {}); }

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

std::vector<bspline_model::Vec3> circle(double cx, double cy, double r, int count) {
  std::vector<bspline_model::Vec3> line;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * M_PI * k / count;
    line.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0.0});
  }
  line.push_back(line.front());
  return line;
}

// A slanted line lifted over (6, 4), inside a circle of radius 2.5; two
// adaptive steps, so that the trial surfaces' searches are recorded too.
bspline_model::CharlineParams line(double lift = 0.3) {
  bspline_model::CharlineParams p;
  p.targets.push_back({{{4.8, 3.6, lift}, {7.2, 4.4, 1.5 * lift}}, {}});
  p.limiting.push_back(circle(6, 4, 2.5, 36));
  p.target_points = 6;
  p.limiting_points = 20;
  p.max_steps = 2;
  return p;
}

// A rib along column `i` from row 3 to row 9: far from the line at i >= 16.
sweep::FeatureParams rib(int i, double k) {
  sweep::FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int j = 3; j <= 9; ++j) p.directrix.vertices.push_back(grid_vertex(i, j));
  p.scaling.k = k;
  return p;
}

using test::Snapshot;
using test::snapshot;
using test::expect_identical;

// The history built from scratch on a fresh grid.
Snapshot from_scratch(const std::function<void(subdiv::Surface&, FeatureModel&)>& build) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  build(s, model);
  return snapshot(s);
}

// A far vertex moved in the plane keeps the bounding box (and so the
// diagonal the solve scales with).
const mesh::Point3 far_shift{20.3, 7.2, 0.0};

TEST(ModelCharlineReuse, SuppressingAFarMoveReappliesTheLineBitForBit) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.move_vertex(s, grid_vertex(20, 7), far_shift);
  model.apply_character_line(s, line());
  const Snapshot applied = snapshot(s);
  ASSERT_EQ(model.applied(1).state, EntryState::active);

  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.last_reapplied(), 2u);
  EXPECT_EQ(model.last_charline_solves(), 0u);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  EXPECT_TRUE(model.applied(1).reused);
  const Snapshot suppressed = snapshot(s);
  expect_identical(suppressed, from_scratch([](subdiv::Surface& t, FeatureModel& m) { m.apply_character_line(t, line()); }));

  model.set_suppressed(s, 0, false);
  EXPECT_EQ(model.last_charline_solves(), 0u);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  expect_identical(snapshot(s), applied);

  model.undo(s);
  expect_identical(snapshot(s), suppressed);
  model.undo(s);
  expect_identical(snapshot(s), applied);
  model.redo(s);
  expect_identical(snapshot(s), suppressed);
  EXPECT_EQ(model.last_charline_solves(), 0u);
}

TEST(ModelCharlineReuse, AMoveInsideTheAreaSolvesTheLineAgain) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.move_vertex(s, grid_vertex(6, 4), {6.2, 4.1, 0.0});  // in the plane: the same diagonal
  model.apply_character_line(s, line());
  const Snapshot applied = snapshot(s);

  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
  EXPECT_FALSE(model.applied(1).reused);
  expect_identical(snapshot(s), from_scratch([](subdiv::Surface& t, FeatureModel& m) { m.apply_character_line(t, line()); }));
  model.undo(s);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  expect_identical(snapshot(s), applied);
}

TEST(ModelCharlineReuse, AMoveJustOutsideTheLimitingLineStillReachesTheLine) {
  // (9, 4) lies outside the limiting circle, but the limit patches of the
  // area's faces hold it: the solve reads it.
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.move_vertex(s, grid_vertex(9, 4), {9.1, 4.2, 0.0});
  model.apply_character_line(s, line());
  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  expect_identical(snapshot(s), from_scratch([](subdiv::Surface& t, FeatureModel& m) { m.apply_character_line(t, line()); }));
}

TEST(ModelCharlineReuse, AMoveThatChangesTheBoundingBoxSolvesTheLineAgain) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.move_vertex(s, grid_vertex(20, 7), {20.0, 7.0, 0.5});  // far, but the diagonal grows
  model.apply_character_line(s, line());
  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
  expect_identical(snapshot(s), from_scratch([](subdiv::Surface& t, FeatureModel& m) { m.apply_character_line(t, line()); }));
}

TEST(ModelCharlineReuse, AFarSweepIsRebuiltLocallyAndTheLineKeepsItsResult) {
  // A corner raised higher than the rib keeps the bounding box while the rib's scale changes.
  const auto build = [](double k) {
    return [k](subdiv::Surface& t, FeatureModel& m) {
      m.move_vertex(t, grid_vertex(nx, ny), {double(nx), double(ny), 1.0});
      ASSERT_TRUE(m.insert_sweep(t, rib(19, k)).diagnostics.empty());
      m.apply_character_line(t, line());
    };
  };
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  build(1.0)(s, model);
  const Snapshot before = snapshot(s);

  ASSERT_TRUE(model.set_params(s, 1, rib(19, 1.5)).empty());
  EXPECT_TRUE(model.last_edit_local());
  EXPECT_EQ(model.last_charline_solves(), 0u);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  const Snapshot edited = snapshot(s);
  expect_identical(edited, from_scratch(build(1.5)));

  model.undo(s);
  expect_identical(snapshot(s), before);
  EXPECT_EQ(model.last_charline_solves(), 0u);  // the undo regenerates: the line is re-applied
  model.redo(s);
  expect_identical(snapshot(s), edited);

  // A second local edit reads the records the first one left.
  ASSERT_TRUE(model.set_params(s, 1, rib(19, 0.8)).empty());
  EXPECT_TRUE(model.last_edit_local());
  expect_identical(snapshot(s), from_scratch(build(0.8)));
}

TEST(ModelCharlineReuse, ASweepUnderTheLineIsRegeneratedAndTheLineSolvedAgain) {
  const auto build = [](double k) {
    return [k](subdiv::Surface& t, FeatureModel& m) {
      m.move_vertex(t, grid_vertex(nx, ny), {double(nx), double(ny), 1.0});
      ASSERT_TRUE(m.insert_sweep(t, rib(8, k)).diagnostics.empty());  // its 2-ring reaches the area
      m.apply_character_line(t, line());
    };
  };
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  build(1.0)(s, model);
  ASSERT_EQ(model.applied(2).state, EntryState::active);
  ASSERT_TRUE(model.set_params(s, 1, rib(8, 1.5)).empty());
  EXPECT_FALSE(model.last_edit_local());
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
  expect_identical(snapshot(s), from_scratch(build(1.5)));
}

TEST(ModelCharlineReuse, AFarSweepMovedToAnotherColumnRenumbersTheMeshAndTheLineIsReapplied) {
  const auto build = [](int column) {
    return [column](subdiv::Surface& t, FeatureModel& m) {
      m.move_vertex(t, grid_vertex(nx, ny), {double(nx), double(ny), 1.0});
      ASSERT_TRUE(m.insert_sweep(t, rib(column, 1.0)).diagnostics.empty());
      m.apply_character_line(t, line());
    };
  };
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  build(18)(s, model);
  const Snapshot before = snapshot(s);
  ASSERT_TRUE(model.set_params(s, 1, rib(20, 1.0)).empty());  // another directrix: a new topology
  EXPECT_FALSE(model.last_edit_local());
  EXPECT_EQ(model.last_charline_solves(), 0u);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  expect_identical(snapshot(s), from_scratch(build(20)));
  model.undo(s);
  expect_identical(snapshot(s), before);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
}

TEST(ModelCharlineReuse, AnEditedLineIsSolvedAgain) {
  subdiv::Surface s = flat_surface();
  FeatureModel model;
  model.move_vertex(s, grid_vertex(20, 7), far_shift);
  model.apply_character_line(s, line());
  ASSERT_TRUE(model.set_charline_params(s, 1, line(0.4)).empty());
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
  expect_identical(snapshot(s), from_scratch([](subdiv::Surface& t, FeatureModel& m) {
                     m.move_vertex(t, grid_vertex(20, 7), far_shift);
                     m.apply_character_line(t, line(0.4));
                   }));
}

}  // namespace
}  // namespace linea::model
