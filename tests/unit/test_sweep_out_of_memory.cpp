// Out of memory in the middle of a sweep insertion: std::bad_alloc and the control mesh, levels and history unchanged.
//
// This executable replaces the global operator new with one that can be told
// to fail its Nth allocation. Each test runs an edit with N = 1, 2, 3, ...
// until it no longer reaches an N-th allocation and succeeds; every failed
// attempt must throw std::bad_alloc and leave everything exactly as it was
// (the control mesh as arrays, every vertex's face list, the creases by edge,
// the refined levels, the feature history), and the edit that finally
// succeeds must give what an edit with memory to spare gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <tuple>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "core/sweep/pattern.h"
#include "support/core_meshes.h"
#include "support/failing_allocator.h"
#include "support/mesh_state.h"

namespace linea {
namespace {

using test::allocations;
using test::fail_at;
using test::LeaksIgnored;

constexpr int nx = 8, ny = 6;

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

using test::MeshState;
using test::state_of;

// Runs `edit` failing allocation 1, 2, ... until it succeeds; after every
// failure `state()` must equal what it was. Returns the allocations the
// successful run made (its last failing N), or -1 after a failure.
template <typename Edit, typename State>
long fail_every_allocation(Edit edit, State state) {
  const auto before = state();
  for (long n = 1; n < 1000000; ++n) {
    allocations = 0;
    fail_at = n;
    bool threw = false;
    try {
      edit();
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    fail_at = 0;
    if (!threw) return n - 1;
    EXPECT_TRUE(state() == before) << "allocation " << n << " failed and the state changed";
    if (::testing::Test::HasFailure()) return -1;
  }
  ADD_FAILURE() << "the edit never succeeded";
  return -1;
}

sweep::FeatureParams creased_rib() {
  sweep::FeatureParams p;
  p.section.points = {{-0.3, 0, 0}, {0, 0, 0.3}, {0.3, 0, 0}};
  for (int i = 2; i <= 5; ++i) p.directrix.vertices.push_back(grid_vertex(i, 3));
  p.crease_sharpness = 1.5;
  return p;
}

// A crease across the rib's 1-ring and one beside it: the first loses the edges
// the feature removes, the second must survive every failed attempt.
subdiv::Surface creased_grid() {
  subdiv::Surface s(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
  for (int j = 1; j < ny; ++j) s.set_edge_sharpness(grid_vertex(3, j - 1), grid_vertex(3, j), 2.0);
  s.set_edge_sharpness(grid_vertex(7, 1), grid_vertex(7, 2), 1.0);
  s.set_vertex_sharpness(grid_vertex(1, 1), 3.0);
  return s;
}

TEST(SweepOutOfMemory, ReplaceRegionWithMovesChangesNothingUntilItSucceeds) {
  // Removing the 4 faces around an interior vertex and the vertex, with one
  // octagon in their place, frees more than it adds: the last vertex and the
  // last faces move down, and a crease on the last vertex's edge is re-keyed.
  mesh::ControlMesh mesh(test::to_mesh_data(test::grid(3, 3, test::bumpy_height)));
  mesh.set_edge_sharpness(14, 15, 2.0);
  mesh.set_edge_sharpness(1, 5, 1.0);  // vanishes with the faces around 5
  mesh::RegionEdit edit;
  edit.remove_vertices = {5};
  edit.remove_faces = mesh.vertex_faces(5);
  edit.new_faces = {{0, 1, 2, 6, 10, 9, 8, 4}};
  edit.new_creases = {{0, 1, 0.5}};

  mesh::ControlMesh spare = mesh;
  const mesh::TopologyEdit expected = spare.replace_region(edit);
  ASSERT_FALSE(expected.moved_vertices.empty());
  ASSERT_FALSE(expected.moved_faces.empty());

  mesh::TopologyEdit got;
  EXPECT_GT(fail_every_allocation([&] { got = mesh.replace_region(edit); }, [&] { return state_of(mesh); }), 5);
  EXPECT_TRUE(state_of(mesh) == state_of(spare));
  EXPECT_EQ(got.moved_vertices, expected.moved_vertices);
  EXPECT_EQ(got.added_faces, expected.added_faces);
  EXPECT_EQ(mesh.edge_sharpness(14, 5), 2.0);  // vertex 15 now has index 5
  EXPECT_EQ(mesh.edge_sharpness(0, 1), 0.5);
  EXPECT_FALSE(mesh.has_edge(1, 5) && mesh.edge_sharpness(1, 5) > 0.0);
}

TEST(SweepOutOfMemory, InsertFeatureKeepsTheSurfaceAndItsLevels) {
  const LeaksIgnored ignored;  // the insertion evaluates limit normals (OpenSubdiv)
  subdiv::Surface surface = creased_grid();
  surface.refine(2);
  subdiv::Surface spare(surface);
  const sweep::InsertionResult expected = sweep::insert_feature(spare, creased_rib());
  ASSERT_TRUE(expected.diagnostics.empty());

  auto state = [&] {
    std::vector<double> level(3 * surface.level_vertex_count(surface.refined_level()));
    surface.level_positions(surface.refined_level(), level.data());
    return std::make_pair(state_of(surface.control_mesh()), level);
  };
  sweep::InsertionResult got;
  EXPECT_GT(fail_every_allocation([&] { got = sweep::insert_feature(surface, creased_rib()); }, state), 20);
  ASSERT_TRUE(got.diagnostics.empty());
  EXPECT_TRUE(state_of(surface.control_mesh()) == state_of(spare.control_mesh()));
  EXPECT_EQ(got.edit.added_vertices, expected.edit.added_vertices);
  EXPECT_EQ(got.edit.removed_faces, expected.edit.removed_faces);
}

TEST(SweepOutOfMemory, FeatureModelInsertionKeepsTheHistory) {
  const LeaksIgnored ignored;  // the insertion evaluates limit normals (OpenSubdiv)
  subdiv::Surface surface = creased_grid();
  model::FeatureModel history;
  ASSERT_TRUE(history.insert_sweep(surface, creased_rib()).diagnostics.empty());  // now recording
  sweep::FeatureParams second = creased_rib();
  second.directrix.vertices.clear();
  for (int i = 2; i <= 5; ++i) second.directrix.vertices.push_back(grid_vertex(i, 5) + 0);
  // Row 5 of the grid: its indices are unchanged by the first rib (it added more than it removed).
  auto state = [&] { return std::make_pair(state_of(surface.control_mesh()), history.size()); };
  EXPECT_GT(fail_every_allocation([&] { history.insert_sweep(surface, second); }, state), 20);
  EXPECT_EQ(history.size(), 2u);
  EXPECT_EQ(history.undo_count(), 2u);
}

// Undoing the last insertion reverts its edit in place, and redoing it
// applies it again there (as do suppressing and restoring it): a failure
// anywhere leaves the surface and the history (entries and both stacks) as
// they were.
TEST(SweepOutOfMemory, FeatureModelUndoAndRedoInPlaceKeepTheHistory) {
  const LeaksIgnored ignored;  // the redo evaluates limit normals (OpenSubdiv)
  subdiv::Surface surface = creased_grid();
  model::FeatureModel history;
  ASSERT_TRUE(history.insert_sweep(surface, creased_rib()).diagnostics.empty());
  const MeshState one = state_of(surface.control_mesh());
  sweep::FeatureParams second = creased_rib();
  second.directrix.vertices.clear();
  for (int i = 2; i <= 5; ++i) second.directrix.vertices.push_back(grid_vertex(i, 5));
  ASSERT_TRUE(history.insert_sweep(surface, second).diagnostics.empty());
  const MeshState two = state_of(surface.control_mesh());
  auto state = [&] {
    return std::make_tuple(state_of(surface.control_mesh()), history.size(), history.undo_count(),
                           history.redo_count());
  };
  EXPECT_GT(fail_every_allocation([&] { history.undo(surface); }, state), 0);
  EXPECT_TRUE(history.last_change_in_place());
  EXPECT_TRUE(state_of(surface.control_mesh()) == one);
  EXPECT_GT(fail_every_allocation([&] { history.redo(surface); }, state), 20);
  EXPECT_TRUE(history.last_change_in_place());
  EXPECT_TRUE(state_of(surface.control_mesh()) == two);
  EXPECT_EQ(history.undo_count(), 2u);
  // Suppressing and restoring the last entry go the same ways.
  EXPECT_GT(fail_every_allocation([&] { history.set_suppressed(surface, 1, true); }, state), 0);
  EXPECT_TRUE(history.last_change_in_place());
  EXPECT_TRUE(state_of(surface.control_mesh()) == one);
  EXPECT_GT(fail_every_allocation([&] { history.set_suppressed(surface, 1, false); }, state), 20);
  EXPECT_TRUE(history.last_change_in_place());
  EXPECT_TRUE(state_of(surface.control_mesh()) == two);
}

// A pattern goes in as one edit of the control mesh: all members or, when the
// memory runs out anywhere, none.
TEST(SweepOutOfMemory, PatternKeepsTheSurfaceUntilEveryMemberIsIn) {
  const LeaksIgnored ignored;  // the insertion evaluates limit normals (OpenSubdiv)
  subdiv::Surface surface = creased_grid();
  surface.refine(1);
  sweep::FeatureParams p = creased_rib();
  std::vector<sweep::DirectrixParams> members(2);
  members[0].vertices = {grid_vertex(1, 2), grid_vertex(2, 2), grid_vertex(3, 2)};
  members[1].vertices = {grid_vertex(6, 4), grid_vertex(7, 4)};  // clear of the faces the first reads
  subdiv::Surface spare(surface);
  const sweep::PatternResult expected = sweep::insert_pattern(spare, p, members);
  ASSERT_TRUE(expected.diagnostics.empty()) << expected.diagnostics.front().message;

  auto state = [&] {
    std::vector<double> level(3 * surface.level_vertex_count(surface.refined_level()));
    surface.level_positions(surface.refined_level(), level.data());
    return std::make_pair(state_of(surface.control_mesh()), level);
  };
  sweep::PatternResult got;
  EXPECT_GT(fail_every_allocation([&] { got = sweep::insert_pattern(surface, p, members); }, state), 20);
  ASSERT_TRUE(got.diagnostics.empty());
  ASSERT_EQ(got.insertions.size(), 2u);
  EXPECT_TRUE(state_of(surface.control_mesh()) == state_of(spare.control_mesh()));
}

// Once the control mesh has changed, running out of memory while the refined
// levels follow it drops them, never leaving them half updated: each attempt
// ends unchanged (it threw), without levels, or with exactly the levels an
// insertion with memory to spare gives.
TEST(SweepOutOfMemory, RefinedLevelsFollowingAnInsertionAreRightOrDropped) {
  const LeaksIgnored ignored;
  const int gx = 16, gy = 12;
  const auto at = [&](int i, int j) { return j * (gx + 1) + i; };
  subdiv::Surface original(test::to_mesh_data(test::grid(gx, gy, test::bumpy_height)), {});
  original.set_edge_sharpness(at(6, 3), at(6, 4), 1.5);
  original.refine(1);
  sweep::FeatureParams rib = creased_rib();
  rib.directrix.vertices.clear();
  for (int i = 4; i <= 9; ++i) rib.directrix.vertices.push_back(at(i, 5));
  subdiv::Surface spare(original);
  ASSERT_TRUE(sweep::insert_feature(spare, rib).diagnostics.empty());
  ASSERT_GT(spare.last_recomputed(), 0u);  // a local update, not a fresh refinement
  ASSERT_LT(spare.last_recomputed(), spare.level_vertex_count(1) / 2);
  const auto levels = [](const subdiv::Surface& s) {
    std::vector<double> out;
    for (int l = 1; l <= s.refined_level(); ++l) {
      std::vector<double> level(3 * s.level_vertex_count(l));
      s.level_positions(l, level.data());
      out.insert(out.end(), level.begin(), level.end());
    }
    return out;
  };
  const auto state = [&](const subdiv::Surface& s) { return std::make_pair(state_of(s.control_mesh()), levels(s)); };
  const auto before = state(original);
  const std::vector<double> expected = levels(spare);
  std::size_t dropped = 0, kept = 0;
  for (long n = 1; n < 1000000; ++n) {
    subdiv::Surface s(original);
    allocations = 0;
    fail_at = n;
    bool threw = false;
    try {
      sweep::insert_feature(s, rib);
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    fail_at = 0;
    if (threw) {
      EXPECT_TRUE(state(s) == before) << "allocation " << n;
    } else if (s.refined_level() == 0) {
      ++dropped;
    } else {
      EXPECT_EQ(s.refined_level(), 1) << "allocation " << n;
      const std::vector<double> got = levels(s);
      ASSERT_EQ(got.size(), expected.size()) << "allocation " << n;
      EXPECT_EQ(0, std::memcmp(got.data(), expected.data(), got.size() * sizeof(double))) << "allocation " << n;
      ++kept;
    }
    if (allocations < n || ::testing::Test::HasFailure()) break;  // the n-th allocation never came: all done
  }
  EXPECT_GT(dropped, 10u);  // the update ran out of memory in many places
  EXPECT_EQ(kept, 1u);      // and finished once, with memory to spare
}

// Level-k insertion replaces the whole control mesh and refines it again: that
// is built aside and moved in, so a failure in either leaves the surface as it was.
TEST(SweepOutOfMemory, InsertionAtALevelKeepsTheSurfaceAndItsLevels) {
  const LeaksIgnored ignored;
  subdiv::Surface surface(test::to_mesh_data(test::grid(4, 4, test::bumpy_height)), {});
  surface.refine(2);
  sweep::FeatureParams p;
  p.section.points = {{-0.15, 0, 0}, {0, 0, 0.15}, {0.15, 0, 0}};
  p.directrix.vertices = surface.level_path(1, {6, 7, 8}, false);  // row 1 of the control grid
  p.insertion_level = 1;
  subdiv::Surface spare(surface);
  ASSERT_TRUE(sweep::insert_feature(spare, p).diagnostics.empty());

  auto state = [&] {
    std::vector<double> level(3 * surface.level_vertex_count(surface.refined_level()));
    surface.level_positions(surface.refined_level(), level.data());
    return std::make_pair(state_of(surface.control_mesh()), level);
  };
  sweep::InsertionResult got;
  EXPECT_GT(fail_every_allocation([&] { got = sweep::insert_feature(surface, p); }, state), 100);
  ASSERT_TRUE(got.diagnostics.empty());
  EXPECT_EQ(surface.refined_level(), 1);
  EXPECT_TRUE(state_of(surface.control_mesh()) == state_of(spare.control_mesh()));
}

}  // namespace
}  // namespace linea
