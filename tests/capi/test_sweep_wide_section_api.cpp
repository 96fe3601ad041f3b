// C API tests of a section wider than the directrix 1-ring: checked, inserted into wider rings, undone and redone.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"

namespace {

using linea::test::SurfaceGuard;

constexpr int nx = 12, ny = 8;

// A rib along row 4 of the plane from column 2 to 10, `half` each side: 1.6
// is 1.6 times the 1-ring (a unit each side) and within the 2-ring (two units).
struct WideRib {
  std::vector<double> section;
  std::vector<int32_t> path;
  linea_sweep_params params;
  explicit WideRib(double half = 1.6) {
    section = {-half, 0, 0, -half / 2, 0, 0.8, half / 2, 0, 0.8, half, 0, 0};
    for (int i = 2; i <= 10; ++i) path.push_back(4 * (nx + 1) + i);
    linea_sweep_params_init(&params);
    params.section_points = section.data();
    params.section_point_count = 4;
    params.directrix = path.data();
    params.directrix_count = path.size();
  }
};

std::size_t diagnostic_count(linea_diagnostics d) {
  std::size_t count = 99;
  EXPECT_EQ(linea_diagnostics_count(d, &count), LINEA_OK);
  return count;
}

TEST(SweepWideSectionApi, TheCheckAcceptsItAndTheInsertionUndoesAndRedoesBitForBit) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(nx, ny))};
  const uint64_t before = linea::test::surface_hash(g.s);
  WideRib rib;
  linea_diagnostics checked = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &rib.params, &checked), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(diagnostic_count(checked), 0u);
  linea_diagnostics_release(checked);
  // Asked at level 1, the check builds it on a copy: level 1's ring and
  // level 0's 1-ring are too narrow, level 0's 2-ring holds it.
  SurfaceGuard refined{linea::test::create(linea::test::flat_grid(nx, ny))};
  ASSERT_EQ(linea_surface_refine(refined.s, 1), LINEA_OK);
  const uint64_t refined_before = linea::test::surface_hash(refined.s);
  std::vector<int32_t> fine(64);
  std::size_t fine_count = 0;
  ASSERT_EQ(linea_surface_level_path(refined.s, 1, rib.path.data(), rib.path.size(), 0, fine.data(), fine.size(), &fine_count),
            LINEA_OK);
  linea_sweep_params at_one = rib.params;
  at_one.insertion_level = 1;
  at_one.directrix = fine.data();
  at_one.directrix_count = fine_count;
  ASSERT_EQ(linea_surface_check_sweep(refined.s, &at_one, &checked), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(diagnostic_count(checked), 0u);
  linea_diagnostics_release(checked);
  EXPECT_EQ(linea::test::surface_hash(refined.s), refined_before);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);

  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  // The 9 directrix vertices and the 18 next to them go; 9 sections of 4 and the 18 moved out come.
  EXPECT_EQ(summary.removed_vertex_count, 27u);
  EXPECT_EQ(summary.added_vertex_count, 54u);
  EXPECT_EQ(summary.influence_face_count, 40u);  // the 1-ring's 20 faces and the 20 beyond
  EXPECT_EQ(summary.removed_face_count, 40u);
  EXPECT_EQ(summary.insertion_level, 0);
  EXPECT_EQ(summary.directrix_embedding, LINEA_DIRECTRIX_VERTEX_PATH);
  linea_edit_release(edit);

  const uint64_t inserted = linea::test::surface_hash(g.s);
  EXPECT_NE(inserted, before);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);  // one step
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(g.s), inserted);
  // The same insertion into a fresh plane gives the same surface.
  SurfaceGuard again{linea::test::create(linea::test::flat_grid(nx, ny))};
  ASSERT_EQ(linea_surface_insert_sweep(again.s, &rib.params, nullptr, nullptr), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(again.s), inserted);
}

TEST(SweepWideSectionApi, ASectionWiderThanThe2RingGoesIntoTheRingsItNeedsAndUndoes) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(nx, ny))};
  const uint64_t before = linea::test::surface_hash(g.s);
  WideRib rib(2.4);  // past rows 3 and 2 (5 and 6): they move, rows 1 and 7 stay
  linea_diagnostics checked = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &rib.params, &checked), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(diagnostic_count(checked), 0u);
  linea_diagnostics_release(checked);
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  // The 9 directrix vertices and the 4 x 9 in rows 2, 3, 5 and 6 go; 9 sections of 4 and the 36 moved out come.
  EXPECT_EQ(summary.removed_vertex_count, 45u);
  EXPECT_EQ(summary.added_vertex_count, 72u);
  EXPECT_EQ(summary.influence_face_count, 60u);  // the faces between rows 1 and 7, columns 1 to 11
  EXPECT_EQ(summary.insertion_level, 0);
  linea_edit_release(edit);
  const uint64_t inserted = linea::test::surface_hash(g.s);
  EXPECT_NE(inserted, before);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(g.s), inserted);
}

TEST(SweepWideSectionApi, ASectionReachingTheBoundaryIsRefusedNamingTheSection) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(nx, ny))};
  const uint64_t before = linea::test::surface_hash(g.s);
  WideRib rib(3.5);  // rows 1 to 7 would have to move, row 0 or 8 to stay: the boundary
  linea_diagnostics found = nullptr;
  linea_edit edit = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, &found), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(edit, nullptr);
  ASSERT_EQ(diagnostic_count(found), 1u);
  int32_t code = -1;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(found, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_STREQ(linea_diagnostic_code_name(code), "section_wider_than_ring");
  EXPECT_STREQ(parameter, "section");
  EXPECT_NE(std::string(message).find("wider than any ring of the directrix holds"), std::string::npos) << message;
  EXPECT_NE(std::string(message).find("the surface's boundary"), std::string::npos) << message;
  linea_diagnostics_release(found);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);

  // The check says so before any insertion is tried, on the same parameter.
  linea_diagnostics checked = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &rib.params, &checked), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(diagnostic_count(checked), 1u);
  ASSERT_EQ(linea_diagnostics_get(checked, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_STREQ(linea_diagnostic_code_name(code), "section_wider_than_ring");
  EXPECT_STREQ(parameter, "section");
  linea_diagnostics_release(checked);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
}

}  // namespace
