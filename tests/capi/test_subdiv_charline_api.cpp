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

TEST(SubdivCharlineApi, HistoryRecordsTheMovesAndUndoRestores) {
  const TestMesh m = flat_grid(12, 12);
  SurfaceGuard g{create(m)};
  const double start[] = {0.0, 0.0, 0.0};
  ASSERT_EQ(linea_surface_move_vertex(g.s, 0, start), LINEA_OK);  // starts the history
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
  size_t undo_before = 0, redo = 0;
  ASSERT_EQ(linea_surface_undo_count(g.s, &undo_before, &redo), LINEA_OK);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &p, &report), LINEA_OK) << linea_last_error_message();
  size_t undo_after = 0;
  ASSERT_EQ(linea_surface_undo_count(g.s, &undo_after, &redo), LINEA_OK);
  EXPECT_EQ(undo_after, undo_before + static_cast<size_t>(report.free_nodes));
  for (int k = 0; k < report.free_nodes; ++k) ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  EXPECT_EQ(positions(g.s, 0), m.positions);
}

}  // namespace
