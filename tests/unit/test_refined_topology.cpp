// Unit tests of refined levels kept through topology edits: each level equals a fresh refinement up to a renumbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "core/model/feature_model.h"
#include "core/model/vertex_move.h"
#include "core/sweep/insertion.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"
#include "support/level_correspondence.h"
#include "support/surface_levels.h"

namespace linea::model {
namespace {

constexpr int nx = 30, ny = 16;

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }
int32_t grid_face(int i, int j) { return j * nx + i; }

// A bumpy grid with a semi-sharp crease (1.5) crossing row 4 and
// running along row 6, an infinitely sharp one, and a sharp corner vertex:
// the ribs below cut through the creases.
subdiv::Surface creased_surface(mesh::Scheme scheme = mesh::Scheme::catmull_clark) {
  subdiv::SurfaceOptions options;
  options.scheme = scheme;
  subdiv::Surface s(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), options);
  for (int j = 2; j < 8; ++j) s.set_edge_sharpness(grid_vertex(6, j), grid_vertex(6, j + 1), 1.5);
  for (int i = 3; i < 13; ++i) s.set_edge_sharpness(grid_vertex(i, 6), grid_vertex(i + 1, 6), 10.0);
  s.set_vertex_sharpness(grid_vertex(9, 3), 2.0);
  return s;
}

using test::level_arrays;

// Every level of `s` against a surface refined afresh from its control mesh;
// the vertex maps of each level. The path of level l along `path` maps onto
// the fresh one, and back to level l - 1.
std::vector<std::vector<int32_t>> expect_as_refined_afresh(const subdiv::Surface& s, int levels,
                                                           const std::vector<int32_t>& path) {
  EXPECT_EQ(s.refined_level(), levels);
  subdiv::Surface fresh(s.control_mesh().to_mesh_data(), s.options());
  fresh.refine(levels);
  std::vector<std::vector<int32_t>> maps(static_cast<std::size_t>(levels) + 1);
  for (int l = 1; l <= levels; ++l) {
    const std::string what = "level " + std::to_string(l);
    maps[l] = test::expect_same_level(level_arrays(s, l), level_arrays(fresh, l), what.c_str());
    std::vector<int32_t> kept = s.level_path(l, path, false);
    for (int32_t& v : kept) v = maps[l][static_cast<std::size_t>(v)];
    EXPECT_EQ(kept, fresh.level_path(l, path, false)) << what;
    const auto parent = s.parent_level_path(l, s.level_path(l, path, false), false);
    EXPECT_TRUE(parent.has_value()) << what;
    if (!parent) continue;
    EXPECT_EQ(*parent, s.level_path(l - 1, path, false)) << what;
  }
  return maps;
}

std::vector<double> positions(const subdiv::Surface& s, int level) {
  std::vector<double> out(3 * s.level_vertex_count(level));
  s.level_positions(level, out.data());
  return out;
}

// Distance in the xy plane from p to the segment a-b.
double distance_to_segment(const double* p, const mesh::Point3& a, const mesh::Point3& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double t = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

// Vertices of `before` farther than `radius` (in the xy plane) from the
// directrix a-b are at the same index of `after` with the same bits (a level
// that only grew).
std::size_t expect_far_vertices_kept(const std::vector<double>& before, const std::vector<double>& after,
                                     const mesh::Point3& a, const mesh::Point3& b, double radius) {
  std::size_t far = 0;
  for (std::size_t v = 0; v < before.size() / 3; ++v) {
    if (distance_to_segment(&before[3 * v], a, b) <= radius) continue;
    ++far;
    EXPECT_EQ(0, std::memcmp(&before[3 * v], &after[3 * v], 3 * sizeof(double))) << "vertex " << v;
  }
  return far;
}

// How many vertices of `before` farther than `radius` from `centre` are in `after` with the same bits.
std::size_t far_vertices_found(const std::vector<double>& before, const std::vector<double>& after,
                               const mesh::Point3& centre, double radius, std::size_t& far) {
  std::set<std::array<double, 3>> kept;
  for (std::size_t v = 0; v < after.size() / 3; ++v) kept.insert({after[3 * v], after[3 * v + 1], after[3 * v + 2]});
  std::size_t found = 0;
  far = 0;
  for (std::size_t v = 0; v < before.size() / 3; ++v) {
    if (std::hypot(before[3 * v] - centre[0], before[3 * v + 1] - centre[1]) <= radius) continue;
    ++far;
    found += kept.count({before[3 * v], before[3 * v + 1], before[3 * v + 2]});
  }
  return found;
}

sweep::FeatureParams rib_along_row(int j, int from, int to) {
  sweep::FeatureParams rib;
  rib.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.2, 0, 0}};
  for (int i = from; i <= to; ++i) rib.directrix.vertices.push_back(grid_vertex(i, j));
  return rib;
}

TEST(RefinedTopology, ASweepInsertionKeepsTheLevelsAndEqualsAFreshRefinement) {
  for (const int levels : {1, 2, 3}) {
    SCOPED_TRACE("levels " + std::to_string(levels));
    subdiv::Surface s = creased_surface();
    s.refine(levels);
    const std::vector<int32_t> path = {grid_vertex(1, 1), grid_vertex(2, 1), grid_vertex(3, 1), grid_vertex(4, 1),
                                       grid_vertex(5, 1), grid_vertex(6, 1), grid_vertex(7, 1)};
    const std::vector<double> before = positions(s, levels);
    FeatureModel model;
    // Along row 4, across the semi-sharp crease; the path below runs into it.
    ASSERT_TRUE(model.insert_sweep(s, rib_along_row(4, 4, 10)).diagnostics.empty());
    EXPECT_GT(s.last_recomputed(), 0u);  // updated in place, not refined afresh
    EXPECT_LT(s.last_recomputed(), s.level_vertex_count(levels) / 4);
    expect_as_refined_afresh(s, levels, {grid_vertex(0, 4), grid_vertex(1, 4), grid_vertex(2, 4), grid_vertex(3, 4)});
    EXPECT_GT(expect_far_vertices_kept(before, positions(s, levels), {4.0, 4.0, 0.0}, {10.0, 4.0, 0.0}, 2.5),
              s.level_vertex_count(levels) / 3);
    // A second one on the updated levels, across the infinitely sharp crease.
    const std::vector<double> once = positions(s, levels);
    sweep::FeatureParams cross;
    cross.section.points = {{-0.2, 0, 0}, {0, 0, 0.25}, {0.2, 0, 0}};
    for (int j = 2; j <= 8; ++j) cross.directrix.vertices.push_back(grid_vertex(12, j));
    ASSERT_TRUE(model.insert_sweep(s, cross).diagnostics.empty());
    expect_as_refined_afresh(s, levels, path);
    EXPECT_GT(expect_far_vertices_kept(once, positions(s, levels), {12.0, 2.0, 0.0}, {12.0, 8.0, 0.0}, 2.5),
              s.level_vertex_count(levels) / 3);
  }
}

// An edit that removes more than it adds frees slots: the public indices
// close up, the kept vertices keep their bits.
TEST(RefinedTopology, RemovedFacesAndVerticesLeaveTheLevelsRight) {
  for (const mesh::Scheme scheme : {mesh::Scheme::catmull_clark, mesh::Scheme::bilinear}) {
    subdiv::Surface s = creased_surface(scheme);
    s.refine(2);
    const std::vector<double> before = positions(s, 2);
    // The 2 x 2 block of quads round vertex (3, 7) becomes three quads, without it.
    mesh::RegionEdit block;
    block.remove_faces = {grid_face(2, 6), grid_face(3, 6), grid_face(2, 7), grid_face(3, 7)};
    block.remove_vertices = {grid_vertex(3, 7)};
    const int32_t p[8] = {grid_vertex(2, 6), grid_vertex(3, 6), grid_vertex(4, 6), grid_vertex(4, 7),
                          grid_vertex(4, 8), grid_vertex(3, 8), grid_vertex(2, 8), grid_vertex(2, 7)};
    block.new_faces = {{p[0], p[1], p[2], p[3]}, {p[0], p[3], p[4], p[7]}, {p[4], p[5], p[6], p[7]}};
    const mesh::TopologyEdit edit = s.replace_region(block);
    // The last vertex moved into the removed one's slot.
    ASSERT_EQ(edit.moved_vertices.size(), 1u);
    EXPECT_GT(s.last_recomputed(), 0u);
    EXPECT_LT(s.last_recomputed(), s.level_vertex_count(2) / 4);
    const std::vector<int32_t> path = {grid_vertex(1, 2), grid_vertex(2, 2), grid_vertex(3, 2)};
    expect_as_refined_afresh(s, 2, path);
    std::size_t far = 0;
    EXPECT_EQ(far_vertices_found(before, positions(s, 2), {3.0, 7.0, 0.0}, 3.5, far), far);
    EXPECT_GT(far, s.level_vertex_count(2) / 2);

    // A hole: a face removed, nothing added (the boundary grows round it).
    mesh::RegionEdit hole;
    hole.remove_faces = {grid_face(10, 3)};
    s.replace_region(hole);
    expect_as_refined_afresh(s, 2, path);

    // A copy keeps the updated numbering; a control-point move next to the hole updates it in place.
    const subdiv::Surface copy(s);
    EXPECT_EQ(positions(copy, 2), positions(s, 2));
    move_control_vertex(s, grid_vertex(11, 4), {11.2, 4.1, 0.9});
    expect_as_refined_afresh(s, 2, path);
    // The block filled in again with four quads round a new vertex.
    mesh::RegionEdit refill;
    const auto& now = s.control_mesh();
    for (int32_t f = 0; f < static_cast<int32_t>(now.face_count()); ++f) {
      const auto& loop = now.face(f);
      if (loop.size() == 4 && loop[0] == p[0] && (loop[1] == p[1] || loop[1] == p[3])) refill.remove_faces.push_back(f);
      if (loop.size() == 4 && loop[0] == p[4] && loop[1] == p[5]) refill.remove_faces.push_back(f);
    }
    ASSERT_EQ(refill.remove_faces.size(), 3u);
    const auto centre = static_cast<int32_t>(now.vertex_count());
    refill.new_vertices = {{3.0, 7.0, 0.4}};
    refill.new_faces = {{p[0], p[1], centre, p[7]}, {p[1], p[2], p[3], centre},
                        {centre, p[3], p[4], p[5]}, {p[7], centre, p[5], p[6]}};
    s.replace_region(refill);
    expect_as_refined_afresh(s, 2, path);
  }
}

// Every topology change of the feature model (a deletion, a suppression,
// a reorder, undo and redo of each) is a regeneration: the levels are carried
// across it through the persistent vertex ids and updated where it changed.
TEST(RefinedTopology, FeatureModelEditsKeepTheLevels) {
  for (const int levels : {1, 2}) {
    SCOPED_TRACE("levels " + std::to_string(levels));
    subdiv::Surface s = creased_surface();
    s.refine(levels);
    const std::vector<int32_t> path = {grid_vertex(1, 1), grid_vertex(2, 1), grid_vertex(3, 1)};
    FeatureModel model;
    ASSERT_TRUE(model.insert_sweep(s, rib_along_row(4, 4, 10)).diagnostics.empty());
    ASSERT_TRUE(model.insert_sweep(s, rib_along_row(11, 16, 24)).diagnostics.empty());
    const auto local = [&](const char* what, bool moves_vertices = true) {
      SCOPED_TRACE(what);
      EXPECT_EQ(s.last_recomputed() > 0, moves_vertices);
      std::size_t refined = 0;
      for (int l = 1; l <= levels; ++l) refined += s.level_vertex_count(l);
      EXPECT_LT(s.last_recomputed(), refined / 4);
      expect_as_refined_afresh(s, levels, path);
    };
    // A scale edit on the updated levels: a local rebuild, positions only.
    sweep::FeatureParams higher = rib_along_row(11, 16, 24);
    higher.scaling.k = 1.5;
    ASSERT_TRUE(model.set_params(s, 1, higher).empty());
    ASSERT_TRUE(model.last_edit_local());
    expect_as_refined_afresh(s, levels, path);
    model.undo(s);
    expect_as_refined_afresh(s, levels, path);
    const std::vector<double> both = positions(s, levels);
    model.remove(s, 0);
    local("deleted");
    std::size_t far = 0;
    EXPECT_EQ(far_vertices_found(both, positions(s, levels), {7.0, 4.0, 0.0}, 6.5, far), far);
    EXPECT_GT(far, s.level_vertex_count(levels) / 2);
    model.undo(s);
    local("deletion undone");
    model.redo(s);
    local("deletion redone");
    model.undo(s);
    model.set_suppressed(s, 1, true);
    local("suppressed");
    model.set_suppressed(s, 1, false);
    local("unsuppressed");
    model.reorder(s, 1, 0);
    local("reordered", false);  // the same faces, renumbered
    model.undo(s);
    local("reorder undone", false);
    model.undo(s);
    model.undo(s);
    local("suppression undone");
    model.undo(s);  // the second insertion
    local("insertion undone");
    model.redo(s);
    local("insertion redone");
    // A crease set refines afresh; its undo is a regeneration that changes only a crease.
    model.set_edge_crease(s, grid_vertex(20, 3), grid_vertex(21, 3), 2.5);
    expect_as_refined_afresh(s, levels, path);
    model.undo(s);
    local("crease undone");
    model.redo(s);
    local("crease redone");
  }
}

// Loop subdivision: every quad of the grid split into two triangles; two
// of them have their diagonal flipped, and one pair is removed (a hole).
TEST(RefinedTopology, LoopTrianglesFlippedAndRemoved) {
  test::TestMesh m;
  const test::TestMesh grid = test::grid(nx, ny, test::bumpy_height);
  m.positions = grid.positions;
  for (std::size_t f = 0; f < grid.face_sizes.size(); ++f) {
    const int32_t* q = grid.face_vertices.data() + 4 * f;
    m.add_face({q[0], q[1], q[2]});
    m.add_face({q[0], q[2], q[3]});
  }
  mesh::MeshData data = test::to_mesh_data(m);
  data.scheme = mesh::Scheme::loop;
  subdiv::Surface s(data, {});
  s.set_edge_sharpness(grid_vertex(5, 5), grid_vertex(6, 5), 2.0);
  s.refine(2);
  const std::vector<int32_t> path = {grid_vertex(1, 1), grid_vertex(2, 1), grid_vertex(3, 1)};
  // A control-point move on OpenSubdiv's levels first, then one on the updated ones.
  move_control_vertex(s, grid_vertex(8, 8), {8.1, 8.2, 0.7});
  expect_as_refined_afresh(s, 2, path);
  const int32_t a = grid_vertex(5, 5), b = grid_vertex(6, 5), c = grid_vertex(6, 6), d = grid_vertex(5, 6);
  mesh::RegionEdit flip;
  flip.remove_faces = {2 * grid_face(5, 5), 2 * grid_face(5, 5) + 1};
  flip.new_faces = {{a, b, d}, {b, c, d}};
  s.replace_region(flip);
  EXPECT_GT(s.last_recomputed(), 0u);
  EXPECT_LT(s.last_recomputed(), s.level_vertex_count(2) / 4);
  expect_as_refined_afresh(s, 2, path);
  mesh::RegionEdit hole;
  hole.remove_faces = {2 * grid_face(12, 8), 2 * grid_face(12, 8) + 1};
  s.replace_region(hole);
  expect_as_refined_afresh(s, 2, path);
  move_control_vertex(s, grid_vertex(12, 7), {12.1, 7.2, 0.5});
  expect_as_refined_afresh(s, 2, path);
}

// An insertion at level 1 names level-1 vertices as the surface numbers
// them: after a topology edit that is the updated level's numbering.
TEST(RefinedTopology, AnInsertionAtAnUpdatedLevelReadsItsNumbering) {
  subdiv::Surface s = creased_surface();
  s.refine(2);
  ASSERT_TRUE(sweep::insert_feature(s, rib_along_row(4, 4, 10)).diagnostics.empty());
  ASSERT_GT(s.last_recomputed(), 0u);  // level 1 is an updated one now
  subdiv::Surface fresh(s.control_mesh().to_mesh_data(), s.options());
  fresh.refine(2);
  const std::vector<int32_t> control_path = {grid_vertex(14, 9), grid_vertex(15, 9), grid_vertex(16, 9), grid_vertex(17, 9)};
  std::vector<mesh::Point3> expected;
  for (subdiv::Surface* surface : {&fresh, &s}) {
    sweep::FeatureParams rib;
    rib.section.points = {{-0.1, 0, 0}, {0, 0, 0.15}, {0.1, 0, 0}};
    rib.directrix.vertices = surface->level_path(1, control_path, false);
    rib.insertion_level = 1;
    const sweep::InsertionResult done = sweep::insert_feature(*surface, rib);
    ASSERT_TRUE(done.diagnostics.empty()) << done.diagnostics.front().message;
    ASSERT_EQ(done.directrix.size(), 7u);
    for (std::size_t i = 0; i < done.directrix.size(); ++i) {
      const mesh::Point3 p = surface->control_mesh().position(done.directrix[i]);
      if (surface == &fresh) {
        expected.push_back(p);
        continue;
      }
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], expected[i][k], 1e-12) << "directrix vertex " << i;
    }
    EXPECT_EQ(surface->refined_level(), 1);  // level 1 is the control mesh now
  }
}

TEST(RefinedTopology, LevelsAreNotTakenAcrossAMapThatIsNoCorrespondence) {
  subdiv::Surface from = creased_surface();
  from.refine(1);
  subdiv::Surface to = creased_surface();
  const std::size_t n = to.control_mesh().vertex_count();
  EXPECT_FALSE(to.adopt_refined_levels_across(from, std::vector<int32_t>(n, 0)));       // every vertex to one
  EXPECT_FALSE(to.adopt_refined_levels_across(from, std::vector<int32_t>(n - 1, -1)));  // too short
  std::vector<int32_t> beyond(n, -1);
  beyond[3] = static_cast<int32_t>(n);
  EXPECT_FALSE(to.adopt_refined_levels_across(from, beyond));
  EXPECT_EQ(from.refined_level(), 1);
  EXPECT_EQ(to.refined_level(), 0);
  // The identity map with nothing changed keeps every refined vertex as it was.
  std::vector<int32_t> same(n);
  for (std::size_t v = 0; v < n; ++v) same[v] = static_cast<int32_t>(v);
  const std::vector<double> before = positions(from, 1);
  EXPECT_TRUE(to.adopt_refined_levels_across(from, same));
  EXPECT_EQ(from.refined_level(), 0);
  EXPECT_EQ(to.last_recomputed(), 0u);
  EXPECT_EQ(positions(to, 1), before);
}

TEST(RefinedTopology, AnEditOfMostFacesRefinesAfresh) {
  subdiv::Surface s(test::to_mesh_data(test::grid(3, 2, test::bumpy_height)), {});
  s.refine(2);
  mesh::RegionEdit edit;
  edit.remove_faces = {0, 1, 2};
  s.replace_region(edit);
  EXPECT_EQ(s.last_recomputed(), s.level_vertex_count(1) + s.level_vertex_count(2));
  expect_as_refined_afresh(s, 2, {4, 5, 6});
}

}  // namespace
}  // namespace linea::model
