// C API tests of a directrix curve cut into the control mesh: the report, undo and redo.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"

namespace {

using linea::test::SurfaceGuard;

// A rib 0.2 wide and 0.1 high along the slant from vertex (1, 1) to vertex
// (10, 4) of an 11 x 5 grid of unit quads, which no edge path follows
// within 0.2 (the cut puts 6 vertices on the columns it crosses).
struct SlantedRib {
  double section[12] = {-0.1, 0, 0, -0.05, 0, 0.1, 0.05, 0, 0.1, 0.1, 0, 0};
  double curve[6] = {1, 1, 0, 10, 4, 0};
  linea_sweep_params params;
  SlantedRib() {
    linea_sweep_params_init(&params);
    params.section_points = section;
    params.section_point_count = 4;
    params.directrix_curve = curve;
    params.directrix_curve_count = 2;
    params.snap_tolerance = 0.2;
  }
};

constexpr std::size_t grid_vertices = 12 * 6;

TEST(SweepCurveCutApi, TheSummarySaysTheMeshWasCutAndCountsTheCut) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(11, 5))};
  SlantedRib rib;
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.directrix_embedding, LINEA_DIRECTRIX_CUT);
  EXPECT_EQ(summary.insertion_level, 0);
  // The path's 4 grid vertices go, its 10 columns of 4 come; the cut's own
  // vertices are replaced in the same edit, so the host never sees them.
  EXPECT_EQ(summary.vertices_before, grid_vertices);
  EXPECT_EQ(summary.removed_vertex_count, 4u);
  EXPECT_EQ(summary.added_vertex_count, 40u);
  EXPECT_EQ(summary.vertices_after, grid_vertices - 4 + 40);
  EXPECT_EQ(summary.removed_face_count, summary.influence_face_count);
  EXPECT_GE(summary.removed_face_count, 9u);  // at least the 9 faces the curve crosses
  std::vector<int32_t> removed(summary.removed_vertex_count), removed_faces(summary.removed_face_count);
  ASSERT_EQ(linea_edit_removed(edit, removed.data(), removed.size(), removed_faces.data(), removed_faces.size()),
            LINEA_OK);
  EXPECT_EQ(removed, (std::vector<int32_t>{13, 28, 43, 58}));  // (1, 1), (4, 2), (7, 3), (10, 4)
  linea_edit_release(edit);
}

TEST(SweepCurveCutApi, AnOlderSummaryStructIsFilledWithoutTheEmbedding) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(11, 5))};
  SlantedRib rib;
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = offsetof(linea_edit_summary, directrix_embedding);
  summary.directrix_embedding = -7;
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.struct_size, offsetof(linea_edit_summary, directrix_embedding));
  EXPECT_EQ(summary.directrix_embedding, -7);
  EXPECT_EQ(summary.insertion_level, 0);
  EXPECT_EQ(summary.removed_vertex_count, 4u);
  linea_edit_release(edit);
}

TEST(SweepCurveCutApi, UndoAndRedoReplayTheCutBitForBit) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(11, 5))};
  const uint64_t before = linea::test::surface_hash(g.s);
  SlantedRib rib;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  const uint64_t inserted = linea::test::surface_hash(g.s);
  EXPECT_NE(inserted, before);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);  // the cut and the rib are one step
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(g.s), inserted);
  // The same insertion into a fresh grid gives the same surface.
  SurfaceGuard again{linea::test::create(linea::test::flat_grid(11, 5))};
  ASSERT_EQ(linea_surface_insert_sweep(again.s, &rib.params, nullptr, nullptr), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(again.s), inserted);
}

TEST(SweepCurveCutApi, ASnappedAndAGivenPathSayHowTheyWereEmbedded) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(11, 5))};
  SlantedRib rib;
  rib.curve[1] = rib.curve[4] = 2.05;  // along row 2, a little off it
  rib.curve[0] = 2;
  rib.curve[3] = 8;
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.directrix_embedding, LINEA_DIRECTRIX_SNAPPED);
  linea_edit_release(edit);
  SurfaceGuard h{linea::test::create(linea::test::flat_grid(11, 5))};
  const int32_t path[] = {26, 27, 28};
  SlantedRib given;
  given.params.directrix_curve = nullptr;
  given.params.directrix_curve_count = 0;
  given.params.directrix = path;
  given.params.directrix_count = 3;
  ASSERT_EQ(linea_surface_insert_sweep(h.s, &given.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.directrix_embedding, LINEA_DIRECTRIX_VERTEX_PATH);
  linea_edit_release(edit);
}

}  // namespace
