// linea_surface_apply_character_line: the limit surface reaches the target, only positions change.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using namespace linea::test;

std::vector<double> circle(double cx, double cy, double r, int n) {
  std::vector<double> p;
  for (int i = 0; i < n; ++i)
    p.insert(p.end(), {cx + r * std::cos(2 * M_PI * i / n), cy + r * std::sin(2 * M_PI * i / n), 0.0});
  p.insert(p.end(), {p[0], p[1], p[2]});  // the first point repeated: closed
  return p;
}

std::vector<double> positions(linea_surface s, int32_t level) {
  size_t nv = 0, nf = 0, nfv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &nv, &nf, &nfv), LINEA_OK);
  std::vector<double> p(3 * nv);
  EXPECT_EQ(linea_surface_level_positions(s, level, p.data(), nv), LINEA_OK);
  return p;
}

std::vector<int32_t> faces(linea_surface s) {
  size_t nv = 0, nf = 0, nfv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 0, &nv, &nf, &nfv), LINEA_OK);
  std::vector<int32_t> sizes(nf), vertices(nfv);
  EXPECT_EQ(linea_surface_level_faces(s, 0, sizes.data(), nf, vertices.data(), nfv), LINEA_OK);
  vertices.insert(vertices.end(), sizes.begin(), sizes.end());
  return vertices;
}

TEST(SubdivCharlineApi, ReachesTheTargetAndKeepsTheTopology) {
  const TestMesh m = flat_grid(12, 12);
  SurfaceGuard g{create(m)};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const std::vector<int32_t> faces_before = faces(g.s);
  const double target[] = {4.0, 5.0, 0.3, 8.0, 7.0, 0.6};
  const std::vector<double> limiting = circle(6, 6, 4, 48);
  linea_charline_params p;
  ASSERT_EQ(linea_charline_params_init(&p), LINEA_OK);
  p.target = target;
  p.target_count = 2;
  p.limiting = limiting.data();
  p.limiting_count = limiting.size() / 3;
  p.adaptive_epsilon = 1e-4;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));  // lines = NULL, line_capacity = 0
  report.struct_size = sizeof(report);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();

  EXPECT_EQ(report.stop_reason, LINEA_CHARLINE_STOP_SUCCESS);
  EXPECT_LE(report.target_relative_deviation, 1e-4);
  EXPECT_LE(report.limiting_relative_deviation, 1e-4);
  EXPECT_GE(report.target_constraints, 8);
  EXPECT_GE(report.limiting_constraints, 30);
  EXPECT_EQ(report.knots_added, 0);
  EXPECT_GT(report.free_nodes, 10);
  EXPECT_LT(report.free_nodes, 169);
  EXPECT_GT(report.iterations, 0);

  // Same faces, same vertex count, the refined level kept; only positions moved.
  EXPECT_EQ(faces(g.s), faces_before);
  linea_surface_info info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_get_info(g.s, &info), LINEA_OK);
  EXPECT_EQ(info.refined_level, 2);
  const std::vector<double> after = positions(g.s, 0);
  ASSERT_EQ(after.size(), m.positions.size());
  int moved = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const double x = m.positions[3 * v], y = m.positions[3 * v + 1];
    const bool changed = after[3 * v] != m.positions[3 * v] || after[3 * v + 1] != m.positions[3 * v + 1] ||
                         after[3 * v + 2] != m.positions[3 * v + 2];
    if (changed) ++moved;
    if (std::hypot(x - 6.0, y - 6.0) > 4.0 + 2.0 * std::sqrt(2.0) + 1e-9) EXPECT_FALSE(changed) << v;
  }
  EXPECT_EQ(moved, report.free_nodes);

  // The limit surface passes through the target's middle (the limit point
  // the library evaluates, not the solver's own stencils).
  double best = 1e300;
  for (int32_t face = 0; face < 144; ++face)
    for (int a = 0; a <= 20; ++a)
      for (int b = 0; b <= 20; ++b) {
        double point[3], du[3], dv[3], normal[3];
        ASSERT_EQ(linea_surface_limit_evaluate(g.s, face, a / 20.0, b / 20.0, point, du, dv, normal), LINEA_OK);
        best = std::min(best, std::hypot(point[0] - 6.0, point[1] - 6.0, point[2] - 0.45));
      }
  EXPECT_LT(best, 0.05);  // the sampling step, not the solve, bounds this
  const std::vector<double> level2 = positions(g.s, 2);
  EXPECT_GT(*std::max_element(level2.begin(), level2.end()), 0.0);
}

TEST(SubdivCharlineApi, OneCallIsOneHistoryEntryAndOneUndoStep) {
  const TestMesh m = flat_grid(12, 12);
  SurfaceGuard g{create(m)};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const double start[] = {0.0, 0.0, 0.0};
  ASSERT_EQ(linea_surface_move_vertex(g.s, 0, start), LINEA_OK);  // starts the history
  const std::vector<double> level2_before = positions(g.s, 2);
  const double target[] = {4.0, 5.0, 0.3, 8.0, 7.0, 0.6};
  const std::vector<double> limiting = circle(6, 6, 4, 48);
  linea_charline_params p;
  ASSERT_EQ(linea_charline_params_init(&p), LINEA_OK);
  p.target = target;
  p.target_count = 2;
  p.limiting = limiting.data();
  p.limiting_count = limiting.size() / 3;
  p.max_steps = 0;
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));  // lines = NULL, line_capacity = 0
  report.struct_size = sizeof(report);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();
  const std::vector<double> after = positions(g.s, 0), level2_after = positions(g.s, 2);

  size_t count = 0, undo = 0, redo = 0;
  ASSERT_EQ(linea_surface_feature_count(g.s, &count), LINEA_OK);
  EXPECT_EQ(count, 2u);
  ASSERT_EQ(linea_surface_undo_count(g.s, &undo, &redo), LINEA_OK);
  EXPECT_EQ(undo, 2u);
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_feature_info(g.s, 1, &info), LINEA_OK);
  EXPECT_EQ(info.kind, LINEA_HISTORY_CHARACTER_LINE);
  EXPECT_EQ(info.state, LINEA_ENTRY_ACTIVE);
  EXPECT_EQ(info.vertex_count, 0u);
  EXPECT_EQ(info.added_vertex_count, static_cast<size_t>(report.free_nodes));  // the moved vertices
  linea_surface_info surface_info;
  surface_info.struct_size = sizeof(surface_info);
  ASSERT_EQ(linea_surface_get_info(g.s, &surface_info), LINEA_OK);
  EXPECT_EQ(surface_info.refined_level, 2);

  // One undo gives the mesh back bit for bit, the refined level with it.
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  const std::vector<double> undone = positions(g.s, 0);
  ASSERT_EQ(undone.size(), m.positions.size());
  EXPECT_EQ(0, std::memcmp(undone.data(), m.positions.data(), undone.size() * sizeof(double)));
  const std::vector<double> level2_undone = positions(g.s, 2);
  ASSERT_EQ(level2_undone.size(), level2_before.size());
  for (std::size_t i = 0; i < level2_before.size(); ++i) ASSERT_NEAR(level2_undone[i], level2_before[i], 1e-12) << i;
  ASSERT_EQ(linea_surface_feature_count(g.s, &count), LINEA_OK);
  EXPECT_EQ(count, 1u);

  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);
  const std::vector<double> redone = positions(g.s, 0);
  EXPECT_EQ(0, std::memcmp(redone.data(), after.data(), after.size() * sizeof(double)));
  const std::vector<double> level2_redone = positions(g.s, 2);
  for (std::size_t i = 0; i < level2_after.size(); ++i) ASSERT_NEAR(level2_redone[i], level2_after[i], 1e-12) << i;
}

}  // namespace
