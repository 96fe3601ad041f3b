// Bad input to every B-spline feature-model entry point: a status, a message naming the parameter, nothing changed.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "capi/bad_input_checks.h"
#include "support/capi_charline_model.h"

namespace linea::test {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr size_t huge = std::numeric_limits<size_t>::max();

// A plate with a character line (entry 0) and a control-point move (entry 1),
// and the shared handles that are not a B-spline surface.
struct Fixture : ::testing::Test {
  // Made before the shared handles, so that their released one cannot be reused for it.
  linea_bspline s = model_plate();
  Handles h;
  Ridge ridge{0.05};
  std::vector<double> before;

  Fixture() {
    EXPECT_EQ(linea_bspline_apply_character_line(s, &ridge.params, nullptr), LINEA_OK) << linea_last_error_message();
    const double p[3] = {0.2, 0.2, 0.1};
    EXPECT_EQ(linea_bspline_move_control_point(s, 2, 2, p), LINEA_OK);
    before = net_of(s);
  }
  ~Fixture() override { linea_bspline_release(s); }
  void expect_unchanged() {
    EXPECT_TRUE(same_bits(net_of(s), before));
    size_t count = 0, undo = 0, redo = 0;
    EXPECT_EQ(linea_bspline_feature_count(s, &count), LINEA_OK);
    EXPECT_EQ(count, 2u);
    EXPECT_EQ(linea_bspline_undo_count(s, &undo, &redo), LINEA_OK);
    EXPECT_EQ(undo, 2u);
    EXPECT_EQ(redo, 0u);
  }
  template <typename Call>
  void expect_handle_checked(Call call) {
    expect_handles_refused(h, h.not_bsplines(), "surface", call);
    expect_unchanged();
  }
};

linea_feature_info sized_info() {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  return info;
}

TEST_F(Fixture, FeatureCount) {
  size_t n = 0;
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_count(b, &n); });
  expect_refused(linea_bspline_feature_count(s, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "count");
  expect_unchanged();
}

TEST_F(Fixture, FeatureInfo) {
  linea_feature_info info = sized_info();
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_info(b, 0, &info); });
  expect_refused(linea_bspline_feature_info(s, 2, &info), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_info(s, huge, &info), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_info(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "info");
  info.struct_size = 3;
  expect_refused(linea_bspline_feature_info(s, 0, &info), LINEA_ERROR_INVALID_ARGUMENT, "info.struct_size");
  expect_unchanged();
}

TEST_F(Fixture, FeatureControlPoint) {
  int32_t i = 0, j = 0;
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_control_point(b, 1, &i, &j); });
  expect_refused(linea_bspline_feature_control_point(s, 5, &i, &j), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_control_point(s, 0, &i, &j), LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_bspline_feature_control_point(s, 1, nullptr, &j), LINEA_ERROR_INVALID_ARGUMENT, "i");
  expect_refused(linea_bspline_feature_control_point(s, 1, &i, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "j");
  expect_unchanged();
}

TEST_F(Fixture, FeatureParams) {
  linea_charline_params params;
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_params(b, 0, &params); });
  expect_refused(linea_bspline_feature_params(s, 2, &params), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_params(s, 1, &params), LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_bspline_feature_params(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "params");
  expect_unchanged();
}

TEST_F(Fixture, FeatureDiagnostics) {
  linea_diagnostics d = nullptr;
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_diagnostics(b, 0, &d); });
  expect_refused(linea_bspline_feature_diagnostics(s, 2, &d), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_diagnostics(s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "diagnostics");
  EXPECT_EQ(d, nullptr);
  expect_unchanged();
}

TEST_F(Fixture, FeatureSetParams) {
  Ridge other(0.07);
  expect_handle_checked(
      [&](linea_bspline b) { return linea_bspline_feature_set_params(b, 0, &other.params, nullptr, nullptr); });
  expect_refused(linea_bspline_feature_set_params(s, 2, &other.params, nullptr, nullptr), LINEA_ERROR_OUT_OF_RANGE,
                 "index");
  expect_refused(linea_bspline_feature_set_params(s, 1, &other.params, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "index");
  expect_refused(linea_bspline_feature_set_params(s, 0, nullptr, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params");
  linea_charline_params bad = other.params;
  bad.relaxation = nan;
  expect_refused(linea_bspline_feature_set_params(s, 0, &bad, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params.relaxation");
  bad = other.params;
  bad.struct_size = 1;
  expect_refused(linea_bspline_feature_set_params(s, 0, &bad, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params.struct_size");
  bad = other.params;
  bad.limiting_count = 3;
  expect_refused(linea_bspline_feature_set_params(s, 0, &bad, nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "params.limiting_count");
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = 2;
  expect_refused(linea_bspline_feature_set_params(s, 0, &other.params, &report, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "report.struct_size");
  linea_charline_line_report lines[1];
  report.struct_size = sizeof(report);
  report.lines = lines;
  report.line_capacity = 1;
  expect_refused(linea_bspline_feature_set_params(s, 0, &other.params, &report, nullptr),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "report.line_capacity");
  expect_unchanged();
}

TEST_F(Fixture, FeatureSuppress) {
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_suppress(b, 0, 1); });
  expect_refused(linea_bspline_feature_suppress(s, 2, 1), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_refused(linea_bspline_feature_suppress(s, huge, 0), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_unchanged();
}

TEST_F(Fixture, FeatureDelete) {
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_delete(b, 0); });
  expect_refused(linea_bspline_feature_delete(s, 2), LINEA_ERROR_OUT_OF_RANGE, "index");
  expect_unchanged();
}

TEST_F(Fixture, FeatureMove) {
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_feature_move(b, 0, 1); });
  expect_refused(linea_bspline_feature_move(s, 2, 0), LINEA_ERROR_OUT_OF_RANGE, "from");
  expect_refused(linea_bspline_feature_move(s, 0, 2), LINEA_ERROR_OUT_OF_RANGE, "to");
  expect_unchanged();
}

TEST_F(Fixture, MoveControlPoint) {
  const double p[3] = {0.5, 0.5, 0.1};
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_move_control_point(b, 1, 1, p); });
  expect_refused(linea_bspline_move_control_point(s, 1, 1, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "position");
  expect_refused(linea_bspline_move_control_point(s, -1, 1, p), LINEA_ERROR_OUT_OF_RANGE, "i");
  expect_refused(linea_bspline_move_control_point(s, model_net, 1, p), LINEA_ERROR_OUT_OF_RANGE, "i");
  expect_refused(linea_bspline_move_control_point(s, 1, model_net, p), LINEA_ERROR_OUT_OF_RANGE, "j");
  const double q[3] = {0.5, nan, 0.1};
  expect_refused(linea_bspline_move_control_point(s, 1, 1, q), LINEA_ERROR_INVALID_ARGUMENT, "position");
  expect_unchanged();
}

TEST_F(Fixture, UndoRedo) {
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_undo(b); });
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_redo(b); });
  expect_refused(linea_bspline_redo(s), LINEA_ERROR_OUT_OF_RANGE, "surface");
  expect_unchanged();
  expect_refused(linea_bspline_undo(h.bspline), LINEA_ERROR_OUT_OF_RANGE, "surface");
}

TEST_F(Fixture, UndoCount) {
  size_t undo = 0, redo = 0;
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_undo_count(b, &undo, &redo); });
  expect_unchanged();
}

TEST_F(Fixture, SaveModel) {
  const std::string path = (std::filesystem::temp_directory_path() / "linea_bad_bsmodel.json").string();
  std::filesystem::remove(path);
  expect_handle_checked([&](linea_bspline b) { return linea_bspline_save_model(b, path.c_str()); });
  expect_refused(linea_bspline_save_model(s, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_bspline_save_model(s, "/nonexistent-dir/m.json"), LINEA_ERROR_IO, "/nonexistent-dir/m.json");
  EXPECT_FALSE(std::filesystem::exists(path));
  expect_unchanged();
}

TEST_F(Fixture, CreateFromModel) {
  linea_bspline out = nullptr;
  expect_refused(linea_bspline_create_from_model(nullptr, &out), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_bspline_create_from_model("m.json", nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_refused(linea_bspline_create_from_model("/nonexistent-dir/m.json", &out), LINEA_ERROR_IO,
                 "/nonexistent-dir/m.json");
  const std::string path = (std::filesystem::temp_directory_path() / "linea_bad_bsmodel_in.json").string();
  std::ofstream(path) << "{\"format\": \"linea-model\"}";
  expect_refused(linea_bspline_create_from_model(path.c_str(), &out), LINEA_ERROR_PARSE, "format");
  std::ofstream(path) << "[1, 2";
  expect_refused(linea_bspline_create_from_model(path.c_str(), &out), LINEA_ERROR_PARSE, "not JSON");
  std::filesystem::remove(path);
  EXPECT_EQ(out, nullptr);
}

}  // namespace
}  // namespace linea::test
