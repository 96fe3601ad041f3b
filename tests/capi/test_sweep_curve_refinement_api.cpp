// C API tests of a directrix curve that no control-mesh edge path follows: inserted at a finer level, or refused intact.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"

namespace {

using linea::test::SurfaceGuard;

// A rib 0.2 wide and 0.1 high along `curve` (two points) on a 4 x 4 grid of unit quads.
struct Rib {
  double section[12] = {-0.1, 0, 0, -0.05, 0, 0.1, 0.05, 0, 0.1, 0.1, 0, 0};
  double curve[6];
  linea_sweep_params params;
  Rib(std::initializer_list<double> points, double tolerance) {
    std::copy(points.begin(), points.end(), curve);
    linea_sweep_params_init(&params);
    params.section_points = section;
    params.section_point_count = 4;
    params.directrix_curve = curve;
    params.directrix_curve_count = 2;
    params.snap_tolerance = tolerance;
  }
};

linea_surface_info info_of(linea_surface s) {
  linea_surface_info info{};
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_get_info(s, &info), LINEA_OK);
  return info;
}

TEST(SweepCurveRefinementApi, ACurveHalfWayBetweenRowsGoesIntoLevelOne) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(4, 4))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);  // the host works at level 2
  Rib rib({0.5, 1.5, 0, 3.5, 1.5, 0}, 0.2);
  linea_edit edit = nullptr;
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  ASSERT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_EQ(summary.insertion_level, 1);  // the level the curve snapped at, not the one asked for
  EXPECT_EQ(summary.vertices_before, 25u);
  EXPECT_EQ(summary.removed_vertex_count, 25u);
  EXPECT_EQ(summary.vertices_after, 81u - 7u + 4u * 7u);  // level 1, its 7 directrix vertices made 4 each
  EXPECT_EQ(summary.added_vertex_count, summary.vertices_after);
  // The host gets every vertex of the new control mesh; those off level 1's
  // half-unit grid are the section copies, standing on the curve y = 1.5.
  std::vector<int32_t> indices(summary.added_vertex_count);
  std::vector<double> positions(3 * summary.added_vertex_count);
  ASSERT_EQ(linea_edit_added_vertices(edit, indices.data(), positions.data(), indices.size()), LINEA_OK);
  std::size_t on_the_curve = 0;
  for (std::size_t v = 0; v < indices.size(); ++v) {
    const double x = positions[3 * v], y = positions[3 * v + 1], z = positions[3 * v + 2];
    ASSERT_TRUE(std::isfinite(x) && std::isfinite(y) && std::isfinite(z));
    if (std::fmod(y, 0.5) == 0.0 && z == 0.0) continue;  // a vertex of level 1
    ++on_the_curve;
    EXPECT_NEAR(std::fabs(y - 1.5), z == 0.1 ? 0.05 : 0.1, 1e-12) << x << " " << y << " " << z;
  }
  EXPECT_EQ(on_the_curve, 4u * 7u);
  linea_edit_release(edit);
  const linea_surface_info info = info_of(g.s);
  EXPECT_EQ(info.euler_characteristic, 1);
  EXPECT_EQ(info.component_count, 1u);
  EXPECT_EQ(info.boundary_loop_count, 1u);
  EXPECT_EQ(info.refined_level, 1);  // refined back to the density of level 2
}

TEST(SweepCurveRefinementApi, UndoAndRedoReplayTheRefinedInsertion) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(4, 4))};
  const uint64_t before = linea::test::surface_hash(g.s);
  Rib rib({1, 1, 0, 3, 3, 0}, 0.2);  // the diagonal of two faces: at level 2
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  const uint64_t inserted = linea::test::surface_hash(g.s);
  EXPECT_EQ(info_of(g.s).vertex_count, 289u - 17u + 4u * 17u);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);  // the curve is snapped again, at level 2 again
  EXPECT_EQ(linea::test::surface_hash(g.s), inserted);
}

TEST(SweepCurveRefinementApi, ACurveFarFromTheSurfaceIsRefusedAndChangesNothing) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(4, 4))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const uint64_t before = linea::test::surface_hash(g.s);
  Rib rib({0.5, 1.5, 5, 3.5, 1.5, 5}, 0.2);
  linea_edit edit = nullptr;
  linea_diagnostics diagnostics = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(g.s, &rib.params, &edit, &diagnostics), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(edit, nullptr);
  size_t count = 0;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  ASSERT_EQ(count, 1u);
  int32_t code = 0;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(diagnostics, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_STREQ(linea_diagnostic_code_name(code), "feature_not_buildable");
  EXPECT_STREQ(parameter, "directrix_curve");
  EXPECT_NE(std::string(message).find("nor at any finer level down to level 3"), std::string::npos) << message;
  linea_diagnostics_release(diagnostics);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
}

// Checking a curve directrix snaps it as the insertion would, finer levels
// included, and changes nothing.
TEST(SweepCurveRefinementApi, CheckSweepSnapsTheCurveLikeTheInsertion) {
  SurfaceGuard g{linea::test::create(linea::test::flat_grid(4, 4))};
  const uint64_t before = linea::test::surface_hash(g.s);
  Rib near({0.5, 1.5, 0, 3.5, 1.5, 0}, 0.2);
  linea_diagnostics found = nullptr;
  ASSERT_EQ(linea_surface_check_sweep(g.s, &near.params, &found), LINEA_OK) << linea_last_error_message();
  size_t count = 1;
  ASSERT_EQ(linea_diagnostics_count(found, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  linea_diagnostics_release(found);
  Rib far({0.5, 1.5, 5, 3.5, 1.5, 5}, 0.2);
  ASSERT_EQ(linea_surface_check_sweep(g.s, &far.params, &found), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(linea_diagnostics_count(found, &count), LINEA_OK);
  ASSERT_EQ(count, 1u);
  int32_t code = 0;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(found, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_STREQ(parameter, "directrix_curve");
  linea_diagnostics_release(found);
  EXPECT_EQ(linea::test::surface_hash(g.s), before);
}

}  // namespace
