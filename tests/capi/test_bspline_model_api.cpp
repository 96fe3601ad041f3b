// The B-spline feature model through the C API: recording, editing, undo/redo and model files.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/capi_charline_model.h"

namespace linea::test {
namespace {

struct Plate {
  linea_bspline s = model_plate();
  ~Plate() { linea_bspline_release(s); }
};

linea_feature_info info_of(linea_bspline s, size_t index) {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_bspline_feature_info(s, index, &info), LINEA_OK) << linea_last_error_message();
  return info;
}

std::string text_of(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream out;
  out << file.rdbuf();
  return out.str();
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("linea_bsmodel_" + name)).string();
}

TEST(BSplineModelApi, ACharacterLineIsRecordedWithItsParameters) {
  Plate p;
  size_t count = 9;
  ASSERT_EQ(linea_bspline_feature_count(p.s, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  Ridge ridge(0.05);
  ridge.params.tangency = LINEA_CHARLINE_TANGENCY_LIMITING;
  ridge.params.relaxation = 0.1;
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &ridge.params, nullptr), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(linea_bspline_feature_count(p.s, &count), LINEA_OK);
  ASSERT_EQ(count, 1u);
  const linea_feature_info info = info_of(p.s, 0);
  EXPECT_EQ(info.id, 1);
  EXPECT_EQ(info.kind, LINEA_HISTORY_CHARACTER_LINE);
  EXPECT_EQ(info.state, LINEA_ENTRY_ACTIVE);
  EXPECT_EQ(info.diagnostic_count, 0u);
  EXPECT_EQ(info.added_vertex_count, 0u);

  linea_charline_params back;
  ASSERT_EQ(linea_bspline_feature_params(p.s, 0, &back), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(back.struct_size, sizeof(back));
  ASSERT_EQ(back.target_count, 2u);
  EXPECT_EQ(std::vector<double>(back.target, back.target + 6), ridge.target);
  ASSERT_EQ(back.limiting_count, ridge.limiting.size() / 3);
  EXPECT_EQ(std::vector<double>(back.limiting, back.limiting + 3 * back.limiting_count), ridge.limiting);
  EXPECT_EQ(back.initial, nullptr);
  EXPECT_EQ(back.tangency, LINEA_CHARLINE_TANGENCY_LIMITING);
  EXPECT_EQ(back.relaxation, 0.1);
  EXPECT_EQ(back.target_points, 4);
  EXPECT_EQ(back.limiting_points, 12);
  EXPECT_EQ(back.adaptive_epsilon, 0.0);
  EXPECT_EQ(back.knots_auto, 0);
  EXPECT_EQ(back.extra_target_count, 0u);
  EXPECT_EQ(back.extra_limiting_count, 0u);
  size_t undo = 0, redo = 7;
  ASSERT_EQ(linea_bspline_undo_count(p.s, &undo, &redo), LINEA_OK);
  EXPECT_EQ(undo, 1u);
  EXPECT_EQ(redo, 0u);
}

TEST(BSplineModelApi, EditingEqualsAFreshBuildAndUndoRestoresBitForBit) {
  Plate p;
  const std::vector<double> plate = net_of(p.s);
  Ridge first(0.05), second(-0.02, 0.45, 0.55);
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &first.params, nullptr), LINEA_OK);
  const double position[3] = {0.1, 0.9, 0.2};
  ASSERT_EQ(linea_bspline_move_control_point(p.s, 1, 8, position), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &second.params, nullptr), LINEA_OK);
  const std::vector<double> three = net_of(p.s);
  const linea_feature_info move = info_of(p.s, 1);
  EXPECT_EQ(move.kind, LINEA_HISTORY_VERTEX_MOVE);
  EXPECT_EQ(move.vertex_count, 1u);
  EXPECT_EQ(move.position[2], 0.2);
  int32_t i = -1, j = -1;
  ASSERT_EQ(linea_bspline_feature_control_point(p.s, 1, &i, &j), LINEA_OK);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 8);

  Ridge higher(0.08);
  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  linea_diagnostics diagnostics = nullptr;
  ASSERT_EQ(linea_bspline_feature_set_params(p.s, 0, &higher.params, &report, &diagnostics), LINEA_OK)
      << linea_last_error_message();
  size_t found = 9;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &found), LINEA_OK);
  EXPECT_EQ(found, 0u);
  linea_diagnostics_release(diagnostics);
  EXPECT_GT(report.target_constraints, 0);
  EXPECT_LT(report.target_relative_deviation, 1e-2);

  Plate fresh;
  ASSERT_EQ(linea_bspline_apply_character_line(fresh.s, &higher.params, nullptr), LINEA_OK);
  ASSERT_EQ(linea_bspline_move_control_point(fresh.s, 1, 8, position), LINEA_OK);
  ASSERT_EQ(linea_bspline_apply_character_line(fresh.s, &second.params, nullptr), LINEA_OK);
  const std::vector<double> edited = net_of(p.s), scratch = net_of(fresh.s);
  ASSERT_EQ(edited.size(), scratch.size());
  for (std::size_t k = 0; k < edited.size(); ++k) EXPECT_NEAR(edited[k], scratch[k], 1e-12) << k;

  ASSERT_EQ(linea_bspline_undo(p.s), LINEA_OK);
  EXPECT_TRUE(same_bits(net_of(p.s), three));
  ASSERT_EQ(linea_bspline_redo(p.s), LINEA_OK);
  EXPECT_TRUE(same_bits(net_of(p.s), edited));
  ASSERT_EQ(linea_bspline_feature_suppress(p.s, 2, 1), LINEA_OK);
  EXPECT_EQ(info_of(p.s, 2).state, LINEA_ENTRY_SUPPRESSED);
  ASSERT_EQ(linea_bspline_feature_move(p.s, 1, 0), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(info_of(p.s, 0).id, 2);
  ASSERT_EQ(linea_bspline_feature_delete(p.s, 1), LINEA_OK);
  size_t undo = 0;
  ASSERT_EQ(linea_bspline_undo_count(p.s, &undo, nullptr), LINEA_OK);
  EXPECT_EQ(undo, 7u);
  for (size_t k = 0; k < undo; ++k) ASSERT_EQ(linea_bspline_undo(p.s), LINEA_OK);
  EXPECT_TRUE(same_bits(net_of(p.s), plate));
  EXPECT_EQ(linea_bspline_undo(p.s), LINEA_ERROR_OUT_OF_RANGE);
}

TEST(BSplineModelApi, ARefusedEditGivesItsDiagnosticsAndChangesNothing) {
  Plate p;
  Ridge ridge(0.05);
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &ridge.params, nullptr), LINEA_OK);
  const std::vector<double> before = net_of(p.s);
  Ridge outside(0.05);
  outside.target = {0.02, 0.02, 0.05, 0.05, 0.02, 0.05};
  outside.params.target = outside.target.data();
  linea_diagnostics diagnostics = nullptr;
  EXPECT_EQ(linea_bspline_feature_set_params(p.s, 0, &outside.params, nullptr, &diagnostics),
            LINEA_ERROR_INVALID_ARGUMENT);
  const std::string message = linea_last_error_message();
  EXPECT_NE(message.find("params.target"), std::string::npos) << message;
  size_t count = 0;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  EXPECT_EQ(count, 1u);
  linea_diagnostics_release(diagnostics);
  EXPECT_TRUE(same_bits(net_of(p.s), before));
  size_t undo = 0;
  ASSERT_EQ(linea_bspline_undo_count(p.s, &undo, nullptr), LINEA_OK);
  EXPECT_EQ(undo, 1u);
}

// The 10 x 10 plate cannot follow a line in a small circle without knots:
// the net grows to 13 x 13 (knots 2.5/7, 3.5/7 and 4.5/7 in each direction).
TEST(BSplineModelApi, AMoveOnTheGrownNetFailsWithoutTheKnotsAndComesBack) {
  Plate p;
  Ridge small(0.03, 0.5, 0.5, 0.2);
  small.params.target_points = 6;
  small.params.limiting_points = 16;
  small.params.knots_auto = 1;
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &small.params, nullptr), LINEA_OK) << linea_last_error_message();
  const linea_feature_info refined = info_of(p.s, 0);
  EXPECT_GT(refined.added_vertex_count, 0u);
  int32_t du, dv, nu = 0, nv = 0;
  ASSERT_EQ(linea_bspline_get_counts(p.s, &du, &dv, &nu, &nv), LINEA_OK);
  ASSERT_GT(nu, model_net);
  EXPECT_EQ(refined.added_vertex_count, static_cast<size_t>(nu * nv - model_net * model_net));
  // Row nu - 4 has the knot window (4.5/7, 5/7, 6/7): only the inserted knots make it.
  const double position[3] = {0.8, 0.0, 0.1};
  ASSERT_EQ(linea_bspline_move_control_point(p.s, nu - 4, 0, position), LINEA_OK);
  // The last row (window (6/7, 1, 1)) is the plate's last row with or without them.
  const double corner[3] = {1.0, 0.0, 0.1};
  ASSERT_EQ(linea_bspline_move_control_point(p.s, nu - 1, 0, corner), LINEA_OK);
  ASSERT_EQ(linea_bspline_feature_suppress(p.s, 0, 1), LINEA_OK);
  EXPECT_EQ(info_of(p.s, 2).state, LINEA_ENTRY_ACTIVE);
  int32_t i = -1, j = -1;
  ASSERT_EQ(linea_bspline_feature_control_point(p.s, 2, &i, &j), LINEA_OK);
  EXPECT_EQ(i, model_net - 1);
  EXPECT_EQ(j, 0);
  ASSERT_EQ(linea_bspline_feature_control_point(p.s, 1, &i, &j), LINEA_OK);
  EXPECT_EQ(i, nu - 4);  // a failed move keeps the (i, j) it last had
  const linea_feature_info failed = info_of(p.s, 1);
  EXPECT_EQ(failed.state, LINEA_ENTRY_FAILED);
  EXPECT_EQ(failed.diagnostic_count, 1u);
  linea_diagnostics diagnostics = nullptr;
  ASSERT_EQ(linea_bspline_feature_diagnostics(p.s, 1, &diagnostics), LINEA_OK);
  size_t count = 0;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  ASSERT_EQ(count, 1u);
  int32_t code = 0;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(diagnostics, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_STREQ(parameter, "control_point");
  EXPECT_NE(std::string(message).find("knot insertion"), std::string::npos) << message;
  linea_diagnostics_release(diagnostics);
  ASSERT_EQ(linea_bspline_feature_suppress(p.s, 0, 0), LINEA_OK);
  EXPECT_EQ(info_of(p.s, 1).state, LINEA_ENTRY_ACTIVE);
  ASSERT_EQ(linea_bspline_feature_control_point(p.s, 2, &i, &j), LINEA_OK);
  EXPECT_EQ(i, nu - 1);
  // Moving the move before the line would make it fail: refused.
  const std::vector<double> before = net_of(p.s);
  EXPECT_EQ(linea_bspline_feature_move(p.s, 1, 0), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(same_bits(net_of(p.s), before));
}

TEST(BSplineModelApi, SaveLoadSaveIsByteIdenticalAndCloneKeepsTheHistory) {
  Plate p;
  Ridge first(0.05), second(0.02, 0.45, 0.5);
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &first.params, nullptr), LINEA_OK);
  const double position[3] = {0.25, 0.7, 0.125};
  ASSERT_EQ(linea_bspline_move_control_point(p.s, 2, 7, position), LINEA_OK);
  ASSERT_EQ(linea_bspline_apply_character_line(p.s, &second.params, nullptr), LINEA_OK);
  ASSERT_EQ(linea_bspline_feature_suppress(p.s, 1, 1), LINEA_OK);
  const std::string a = temp_path("a.json"), b = temp_path("b.json");
  ASSERT_EQ(linea_bspline_save_model(p.s, a.c_str()), LINEA_OK) << linea_last_error_message();
  linea_bspline loaded = nullptr;
  ASSERT_EQ(linea_bspline_create_from_model(a.c_str(), &loaded), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(linea_bspline_save_model(loaded, b.c_str()), LINEA_OK);
  EXPECT_EQ(text_of(a), text_of(b));
  EXPECT_TRUE(same_bits(net_of(loaded), net_of(p.s)));
  EXPECT_EQ(info_of(loaded, 1).state, LINEA_ENTRY_SUPPRESSED);
  linea_bspline copy = nullptr;
  ASSERT_EQ(linea_bspline_clone(loaded, &copy), LINEA_OK);
  size_t count = 0;
  ASSERT_EQ(linea_bspline_feature_count(copy, &count), LINEA_OK);
  EXPECT_EQ(count, 3u);
  ASSERT_EQ(linea_bspline_feature_suppress(copy, 1, 0), LINEA_OK);
  EXPECT_EQ(info_of(loaded, 1).state, LINEA_ENTRY_SUPPRESSED);  // the copy is independent
  linea_bspline_release(copy);
  linea_bspline_release(loaded);

  // Another version, and a malformed field.
  std::string text = text_of(a);
  const std::string bad = temp_path("bad.json");
  std::string v2 = text;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  std::ofstream(bad, std::ios::binary) << v2;
  linea_bspline none = nullptr;
  EXPECT_EQ(linea_bspline_create_from_model(bad.c_str(), &none), LINEA_ERROR_UNSUPPORTED);
  EXPECT_NE(std::string(linea_last_error_message()).find("version: 2"), std::string::npos);
  std::string malformed = text;
  malformed.replace(malformed.find("\"relaxation\":0.0"), 16, "\"relaxation\":\"x\"");
  std::ofstream(bad, std::ios::binary) << malformed;
  EXPECT_EQ(linea_bspline_create_from_model(bad.c_str(), &none), LINEA_ERROR_PARSE);
  EXPECT_NE(std::string(linea_last_error_message()).find("features[0].relaxation"), std::string::npos)
      << linea_last_error_message();
  EXPECT_EQ(none, nullptr);
  std::remove(a.c_str());
  std::remove(b.c_str());
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace linea::test
