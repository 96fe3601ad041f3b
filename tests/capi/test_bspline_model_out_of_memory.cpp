// The B-spline feature model when memory runs out: every call fails cleanly at every allocation and changes nothing.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "support/capi_charline_model.h"
#include "support/allocation_failures.h"

namespace linea::test {
namespace {

// The net bit for bit, and the history's size, states and undo depths.
std::vector<double> state_of(linea_bspline s) {
  std::vector<double> out = net_of(s);
  size_t count = 0, undo = 0, redo = 0;
  linea_bspline_feature_count(s, &count);
  linea_bspline_undo_count(s, &undo, &redo);
  out.insert(out.end(), {double(count), double(undo), double(redo)});
  for (size_t k = 0; k < count; ++k) {
    linea_feature_info info;
    std::memset(&info, 0, sizeof(info));
    info.struct_size = sizeof(info);
    linea_bspline_feature_info(s, k, &info);
    out.insert(out.end(), {double(info.id), double(info.state)});
  }
  return out;
}

// A suppressed character line (cheap to keep: it is not solved again) and two moves.
struct BSplineModelOutOfMemory : ::testing::Test {
  linea_bspline s = model_plate();
  Ridge ridge{0.05};
  BSplineModelOutOfMemory() {
    EXPECT_EQ(linea_bspline_apply_character_line(s, &ridge.params, nullptr), LINEA_OK);
    EXPECT_EQ(linea_bspline_feature_suppress(s, 0, 1), LINEA_OK);
    const double a[3] = {0.2, 0.2, 0.1}, b[3] = {0.7, 0.3, -0.1};
    EXPECT_EQ(linea_bspline_move_control_point(s, 2, 2, a), LINEA_OK);
    EXPECT_EQ(linea_bspline_move_control_point(s, 7, 3, b), LINEA_OK);
  }
  ~BSplineModelOutOfMemory() override { linea_bspline_release(s); }
  long run(const std::function<linea_status()>& call) {
    return fail_every_allocation(call, [&] { return state_of(s); });
  }
};

TEST_F(BSplineModelOutOfMemory, MoveControlPoint) {
  const double p[3] = {0.5, 0.5, 0.3};
  EXPECT_GT(run([&] { return linea_bspline_move_control_point(s, 5, 5, p); }), 0);
}

TEST_F(BSplineModelOutOfMemory, SuppressDeleteAndMove) {
  EXPECT_GT(run([&] { return linea_bspline_feature_suppress(s, 1, 1); }), 0);
  EXPECT_GT(run([&] { return linea_bspline_feature_move(s, 2, 1); }), 0);
  EXPECT_GT(run([&] { return linea_bspline_feature_delete(s, 1); }), 0);
}

TEST_F(BSplineModelOutOfMemory, UndoAndRedo) {
  EXPECT_GT(run([&] { return linea_bspline_undo(s); }), 0);
  EXPECT_GT(run([&] { return linea_bspline_redo(s); }), 0);
}

TEST_F(BSplineModelOutOfMemory, ParamsDiagnosticsAndClone) {
  linea_charline_params params;
  EXPECT_GT(run([&] { return linea_bspline_feature_params(s, 0, &params); }), 0);
  linea_diagnostics d = nullptr;
  EXPECT_GT(run([&] { return linea_bspline_feature_diagnostics(s, 0, &d); }), 0);
  linea_diagnostics_release(d);
  linea_bspline copy = nullptr;
  EXPECT_GT(run([&] { return linea_bspline_clone(s, &copy); }), 0);
  EXPECT_EQ(state_of(copy), state_of(s));
  linea_bspline_release(copy);
}

// Model files are not run here: nlohmann::json's destructor allocates (its
// iterative destroy() keeps a stack), so a json value destroyed while a
// bad_alloc unwinds terminates the process.

}  // namespace
}  // namespace linea::test
