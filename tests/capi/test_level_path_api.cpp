// C API tests of linea_surface_level_path: a control-mesh path carried to the same edges at level k.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <utility>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::create;
using linea::test::flat_grid;
using linea::test::SurfaceGuard;

std::vector<int32_t> level_path(linea_surface s, int32_t level, const std::vector<int32_t>& path,
                                bool closed) {
  size_t count = 0;
  EXPECT_EQ(linea_surface_level_path(s, level, path.data(), path.size(), closed, nullptr, 0, &count),
            LINEA_OK)
      << linea_last_error_message();
  std::vector<int32_t> out(count, -1);
  size_t written = 0;
  EXPECT_EQ(linea_surface_level_path(s, level, path.data(), path.size(), closed, out.data(),
                                     out.size(), &written),
            LINEA_OK)
      << linea_last_error_message();
  EXPECT_EQ(written, count);
  return out;
}

std::vector<std::array<double, 3>> positions(linea_surface s, int32_t level) {
  size_t nv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> flat(3 * nv);
  EXPECT_EQ(linea_surface_level_positions(s, level, flat.data(), nv), LINEA_OK);
  std::vector<std::array<double, 3>> points(nv);
  for (size_t v = 0; v < nv; ++v) points[v] = {flat[3 * v], flat[3 * v + 1], flat[3 * v + 2]};
  return points;
}

// The undirected edges of a level, from its face loops.
std::set<std::pair<int32_t, int32_t>> edges(linea_surface s, int32_t level) {
  size_t nf = 0, nfv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, nullptr, &nf, &nfv), LINEA_OK);
  std::vector<int32_t> sizes(nf), verts(nfv);
  EXPECT_EQ(linea_surface_level_faces(s, level, sizes.data(), nf, verts.data(), nfv), LINEA_OK);
  std::set<std::pair<int32_t, int32_t>> out;
  size_t offset = 0;
  for (int32_t size : sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int32_t a = verts[offset + k], b = verts[offset + (k + 1) % size];
      out.insert({std::min(a, b), std::max(a, b)});
    }
    offset += static_cast<size_t>(size);
  }
  return out;
}

void expect_edge_path(linea_surface s, int32_t level, const std::vector<int32_t>& path, bool closed) {
  const auto level_edges = edges(s, level);
  const size_t steps = closed ? path.size() : path.size() - 1;
  for (size_t i = 0; i < steps; ++i) {
    const int32_t a = path[i], b = path[(i + 1) % path.size()];
    EXPECT_TRUE(level_edges.count({std::min(a, b), std::max(a, b)})) << "step " << i;
  }
}

// On a flat unit grid the children of interior vertices stay put and the
// children of edges are their midpoints, so the level-k path of a row
// samples the row every 2^-k.
TEST(LevelPath, RowOfAGridAtLevelsOneAndTwo) {
  SurfaceGuard g{create(flat_grid(4, 2))};  // row y = 1 is vertices 5..9
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const std::vector<int32_t> row = {6, 7, 8};
  EXPECT_EQ(level_path(g.s, 0, row, false), row);
  for (int32_t level : {1, 2}) {
    const std::vector<int32_t> path = level_path(g.s, level, row, false);
    const size_t steps = size_t{1} << level;
    ASSERT_EQ(path.size(), 2 * steps + 1);
    const auto points = positions(g.s, level);
    for (size_t i = 0; i < path.size(); ++i) {
      const auto& p = points[static_cast<size_t>(path[i])];
      EXPECT_NEAR(p[0], 1.0 + static_cast<double>(i) / static_cast<double>(steps), 1e-12) << i;
      EXPECT_NEAR(p[1], 1.0, 1e-12) << i;
      EXPECT_NEAR(p[2], 0.0, 1e-12) << i;
    }
    expect_edge_path(g.s, level, path, false);
  }
}

TEST(LevelPath, AClosedRingDoublesAndStaysClosed) {
  SurfaceGuard g{create(flat_grid(4, 2))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::vector<int32_t> ring = {1, 2, 3, 8, 13, 12, 11, 6};  // around vertex 7
  const std::vector<int32_t> path = level_path(g.s, 1, ring, true);
  ASSERT_EQ(path.size(), 16u);
  expect_edge_path(g.s, 1, path, true);
  // Repeating the first vertex closes the same ring.
  std::vector<int32_t> repeated = ring;
  repeated.push_back(ring.front());
  EXPECT_EQ(level_path(g.s, 1, repeated, true), path);
  // The level-1 ring starts at vertex 1 = (1, 0) and the midpoint of its edge to 2 = (2, 0).
  const auto points = positions(g.s, 1);
  const auto& first = points[static_cast<size_t>(path[0])];
  const auto& second = points[static_cast<size_t>(path[1])];
  EXPECT_NEAR(first[0], 1.0, 1e-12);
  EXPECT_NEAR(first[1], 0.0, 1e-12);  // a straight boundary stays straight
  EXPECT_NEAR(second[0], 1.5, 1e-12);
  EXPECT_NEAR(second[1], 0.0, 1e-12);
}

// The mapped path is what an insertion at that level takes as its directrix.
TEST(LevelPath, IsADirectrixOfAnInsertionAtThatLevel) {
  SurfaceGuard g{create(flat_grid(4, 2))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::vector<int32_t> path = level_path(g.s, 1, {6, 7, 8}, false);
  const double section[] = {-0.2, 0, 0, 0, 0, 0.2, 0.2, 0, 0};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path.data();
  p.directrix_count = path.size();
  p.insertion_level = 1;
  size_t level_vertices = 0;
  ASSERT_EQ(linea_surface_level_counts(g.s, 1, &level_vertices, nullptr, nullptr), LINEA_OK);
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &p, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.vertices_before, 15u);  // the edit replaces the whole control mesh
  EXPECT_GT(summary.vertices_after, level_vertices);  // level 1 with the rib's vertices
  EXPECT_EQ(summary.insertion_level, 1);
  linea_edit_release(edit);
}

TEST(LevelPath, ASectionTooWideForLevelOneGoesIntoTheControlMesh) {
  SurfaceGuard g{create(flat_grid(4, 2))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::vector<int32_t> path = level_path(g.s, 1, {6, 7, 8}, false);
  const double wide[] = {-0.6, 0, 0, 0, 0, 0.2, 0.6, 0, 0};  // level 1's ring: half a unit each side
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = wide;
  p.section_point_count = 3;
  p.directrix = path.data();
  p.directrix_count = path.size();
  p.insertion_level = 1;
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &p, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.insertion_level, 0);
  EXPECT_EQ(summary.vertices_before, 15u);
  EXPECT_EQ(summary.vertices_after, 15u - 3u + 3u * 3u);  // the control mesh with the rib
  linea_edit_release(edit);
  linea_surface_info info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_get_info(g.s, &info), LINEA_OK);
  EXPECT_EQ(info.refined_level, 1);  // refined back to the density it was worked at
}

TEST(LevelPath, TheCheckOfALevelInsertionReadsLevelIndices) {
  SurfaceGuard g{create(flat_grid(4, 2))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::vector<int32_t> path = level_path(g.s, 1, {6, 7, 8}, false);
  const double narrow[] = {-0.2, 0, 0, 0, 0, 0.2, 0.2, 0, 0};
  const double wide[] = {-3, 0, 0, 0, 0, 0.2, 3, 0, 0};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = narrow;
  p.section_point_count = 3;
  p.directrix = path.data();
  p.directrix_count = path.size();
  p.insertion_level = 1;
  // Level-1 indices beyond the control mesh's 15 vertices are fine at level 1.
  linea_diagnostics found = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &p, &found), LINEA_OK) << linea_last_error_message();
  size_t count = 99;
  ASSERT_EQ(linea_diagnostics_count(found, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  linea_diagnostics_release(found);
  // A section wider than level 1's ring is reported, and the check changes nothing.
  p.section_points = wide;
  found = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &p, &found), LINEA_OK);
  ASSERT_EQ(linea_diagnostics_count(found, &count), LINEA_OK);
  EXPECT_GT(count, 0u);
  linea_diagnostics_release(found);
  size_t vertices = 0;
  ASSERT_EQ(linea_surface_level_counts(g.s, 0, &vertices, nullptr, nullptr), LINEA_OK);
  EXPECT_EQ(vertices, 15u);
  linea_surface_info info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_get_info(g.s, &info), LINEA_OK);
  EXPECT_EQ(info.refined_level, 1);
}

TEST(LevelPath, AnEmptyPathMapsToAnEmptyPath) {
  SurfaceGuard g{create(flat_grid(2, 2))};
  size_t count = 7;
  EXPECT_EQ(linea_surface_level_path(g.s, 0, nullptr, 0, 0, nullptr, 0, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
}

}  // namespace
