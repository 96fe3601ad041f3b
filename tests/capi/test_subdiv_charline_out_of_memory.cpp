// A character line on a subdivision surface when memory runs out: the call fails cleanly and changes nothing.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "support/capi_subdiv_charline.h"
#include "support/capi_surfaces.h"
#include "support/failing_allocator.h"
#include "support/test_meshes.h"

namespace linea::test {
namespace {

// The control mesh bit for bit, the refined level's positions, and the history's sizes.
std::vector<double> state_of(linea_surface s) {
  std::vector<double> out;
  for (int32_t level : {0, 1}) {
    size_t nv = 0, nf = 0, nfv = 0;
    linea_surface_level_counts(s, level, &nv, &nf, &nfv);
    std::vector<double> p(3 * nv);
    linea_surface_level_positions(s, level, p.data(), nv);
    out.insert(out.end(), p.begin(), p.end());
  }
  size_t count = 0, undo = 0, redo = 0;
  linea_surface_feature_count(s, &count);
  linea_surface_undo_count(s, &undo, &redo);
  out.insert(out.end(), {double(count), double(undo), double(redo)});
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Runs `call` with its 1st, 2nd, ... allocation failing (every `stride`-th
// one when the call makes many) until it succeeds; each failure must be
// LINEA_ERROR_OUT_OF_MEMORY and leave the surface and its history as they were.
template <typename Call>
long fail_allocations(linea_surface s, Call call, long stride) {
  const std::vector<double> before = state_of(s);
  for (long n = 1; n < 1000000; n += stride) {
    allocations = 0;
    fail_at = n;
    const linea_status status = call();
    fail_at = 0;
    if (status == LINEA_OK) return n - 1;
    EXPECT_EQ(status, LINEA_ERROR_OUT_OF_MEMORY) << "allocation " << n << ": " << linea_last_error_message();
    EXPECT_TRUE(same_bits(state_of(s), before)) << "allocation " << n << " failed and the surface changed";
    if (::testing::Test::HasFailure()) return -1;
  }
  ADD_FAILURE() << "the call never succeeded";
  return -1;
}

TEST(SubdivCharlineOutOfMemory, ApplyCharacterLineChangesNothingUntilItSucceeds) {
  SurfaceGuard g{create(flat_grid(8, 8))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  SubdivRidge first(0.2, 4.0, 4.0, 2.5), second(0.3, 4.0, 4.0, 2.5);
  for (SubdivRidge* r : {&first, &second}) {
    r->target = {3.2, 3.6, r->target[2], 4.8, 4.4, r->target[5]};
    r->params.target = r->target.data();
    r->params.target_points = 4;
    r->params.limiting_points = 12;
  }
  // The first line starts the history; the second is appended to it.
  allocations = 0;
  fail_at = 1L << 40;  // counts without failing
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &first.params, nullptr), LINEA_OK) << linea_last_error_message();
  fail_at = 0;
  const long count = allocations;
  ASSERT_GT(count, 0);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  // Every allocation of a solve would take minutes: about 150 failure points
  // spread over the call from its first allocation on.
  const long stride = count > 150 ? count / 150 + 1 : 1;
  EXPECT_GT(fail_allocations(g.s, [&] { return linea_surface_apply_character_line(g.s, &first.params, nullptr); },
                             stride),
            0);
  EXPECT_GT(fail_allocations(g.s, [&] { return linea_surface_apply_character_line(g.s, &second.params, nullptr); },
                             stride),
            0);
  size_t features = 0;
  ASSERT_EQ(linea_surface_feature_count(g.s, &features), LINEA_OK);
  EXPECT_EQ(features, 2u);
}

TEST(SubdivCharlineOutOfMemory, SetCharlineParamsChangesNothingUntilItSucceeds) {
  SurfaceGuard g{create(flat_grid(8, 8))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  SubdivRidge first(0.2, 4.0, 4.0, 2.5), second(0.3, 4.0, 4.0, 2.5);
  for (SubdivRidge* r : {&first, &second}) {
    r->target = {3.2, 3.6, r->target[2], 4.8, 4.4, r->target[5]};
    r->params.target = r->target.data();
    r->params.target_points = 4;
    r->params.limiting_points = 12;
  }
  // A control-point move before the line, so that the edit regenerates from
  // an earlier entry as well as solving the line.
  const double far[3] = {7.1, 0.2, 0.0};
  ASSERT_EQ(linea_surface_move_vertex(g.s, 7, far), LINEA_OK);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &first.params, nullptr), LINEA_OK) << linea_last_error_message();
  allocations = 0;
  fail_at = 1L << 40;  // counts without failing
  ASSERT_EQ(linea_surface_feature_set_charline_params(g.s, 1, &second.params, nullptr, nullptr), LINEA_OK)
      << linea_last_error_message();
  fail_at = 0;
  const long count = allocations;
  ASSERT_GT(count, 0);
  const std::vector<double> edited = state_of(g.s);
  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  const long stride = count > 150 ? count / 150 + 1 : 1;
  linea_charline_report report;
  std::memset(&report, 0, sizeof report);
  report.struct_size = sizeof report;
  EXPECT_GT(fail_allocations(
                g.s, [&] { return linea_surface_feature_set_charline_params(g.s, 1, &second.params, &report, nullptr); },
                stride),
            0);
  // The history grew by one step, the surface is the edited one.
  EXPECT_TRUE(same_bits(state_of(g.s), edited));
  EXPECT_EQ(report.target_constraints, 4);
  // The same with the move suppressed: the line is re-applied or solved again.
  EXPECT_GT(fail_allocations(g.s, [&] { return linea_surface_feature_suppress(g.s, 0, 1); }, stride), 0);
}

}  // namespace
}  // namespace linea::test
