// A character line in a surface's history through the C API: its params, editing them, the model file.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "capi/model_test_support.h"
#include "support/capi_subdiv_charline.h"

namespace linea::test {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("linea_model_charline_") + name)).string();
}

linea_feature_info info_of(linea_surface s, size_t index) {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_feature_info(s, index, &info), LINEA_OK) << linea_last_error_message();
  return info;
}

linea_surface flat() { return create(flat_grid(12, 12)); }

TEST(ModelCharlineApi, TheEntryHandsBackItsParamsAsGiven) {
  SurfaceGuard g{flat()};
  SubdivRidge ridge(0.3);
  ridge.params.relaxation = 0.125;
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &ridge.params, nullptr), LINEA_OK) << linea_last_error_message();
  linea_charline_params back;
  ASSERT_EQ(linea_surface_feature_charline_params(g.s, 0, &back), LINEA_OK) << linea_last_error_message();
  ASSERT_EQ(back.target_count, 2u);
  EXPECT_EQ(std::vector<double>(back.target, back.target + 6), ridge.target);
  ASSERT_EQ(back.limiting_count, ridge.limiting.size() / 3);
  EXPECT_EQ(std::vector<double>(back.limiting, back.limiting + ridge.limiting.size()), ridge.limiting);
  EXPECT_EQ(back.relaxation, 0.125);
  EXPECT_EQ(back.max_steps, 0);
  EXPECT_EQ(back.target_points, ridge.params.target_points);
  EXPECT_EQ(back.extra_target_count, 0u);
}

TEST(ModelCharlineApi, EditingTheLineSolvesItAgainAndUndoRestores) {
  SurfaceGuard g{flat()};
  SubdivRidge low(0.3), high(0.5);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &low.params, nullptr), LINEA_OK) << linea_last_error_message();
  const Fingerprint before = fingerprint(g.s);

  linea_charline_report report;
  std::memset(&report, 0, sizeof(report));
  report.struct_size = sizeof(report);
  linea_diagnostics diagnostics = nullptr;
  ASSERT_EQ(linea_surface_feature_set_charline_params(g.s, 0, &high.params, &report, &diagnostics), LINEA_OK)
      << linea_last_error_message();
  size_t count = 1;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  linea_diagnostics_release(diagnostics);
  EXPECT_GT(report.free_nodes, 10);
  EXPECT_EQ(info_of(g.s, 0).added_vertex_count, static_cast<size_t>(report.free_nodes));

  // The same as applying the edited line to the grid in the first place.
  SurfaceGuard fresh{flat()};
  ASSERT_EQ(linea_surface_apply_character_line(fresh.s, &high.params, nullptr), LINEA_OK);
  Fingerprint edited = fingerprint(g.s), scratch = fingerprint(fresh.s);
  EXPECT_EQ(edited.positions, scratch.positions);
  EXPECT_EQ(edited.undo, 2u);

  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  Fingerprint undone = fingerprint(g.s);
  undone.redo = 0;
  EXPECT_TRUE(undone == before);
  ASSERT_EQ(linea_surface_redo(g.s), LINEA_OK);
  EXPECT_EQ(fingerprint(g.s).positions, scratch.positions);
}

TEST(ModelCharlineApi, AnEditThatDoesNotFitIsRefusedWithItsDiagnostics) {
  SurfaceGuard g{flat()};
  SubdivRidge low(0.3), far(0.3, 6.0, 6.0, 4.0, 4.0);  // drawn 4 above the grid
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &low.params, nullptr), LINEA_OK);
  const Fingerprint before = fingerprint(g.s);
  linea_diagnostics diagnostics = nullptr;
  EXPECT_EQ(linea_surface_feature_set_charline_params(g.s, 0, &far.params, nullptr, &diagnostics),
            LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("params.limiting"), std::string::npos)
      << linea_last_error_message();
  size_t count = 0;
  ASSERT_EQ(linea_diagnostics_count(diagnostics, &count), LINEA_OK);
  ASSERT_GE(count, 1u);
  int32_t code = 0;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(diagnostics, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_EQ(std::string(parameter), "params.limiting");
  EXPECT_NE(std::string(message).find("limit surface"), std::string::npos) << message;
  linea_diagnostics_release(diagnostics);
  EXPECT_TRUE(fingerprint(g.s) == before);
}

TEST(ModelCharlineApi, EditingAnEarlierRibSolvesTheLineAgainOrFailsIt) {
  // A rib under the line's area, then the line across it.
  SurfaceGuard g{flat()};
  RibSpec rib(6, 3, 9);
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  SubdivRidge ridge(0.3);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &ridge.params, nullptr), LINEA_OK) << linea_last_error_message();
  const Fingerprint with_rib = fingerprint(g.s);

  RibSpec higher(6, 3, 9, 1.6);
  ASSERT_EQ(linea_surface_feature_set_params(g.s, 0, &higher.params, nullptr), LINEA_OK) << linea_last_error_message();
  EXPECT_EQ(info_of(g.s, 1).state, LINEA_ENTRY_ACTIVE);
  SurfaceGuard fresh{flat()};
  ASSERT_EQ(linea_surface_insert_sweep(fresh.s, &higher.params, nullptr, nullptr), LINEA_OK);
  ASSERT_EQ(linea_surface_apply_character_line(fresh.s, &ridge.params, nullptr), LINEA_OK);
  EXPECT_EQ(fingerprint(g.s).positions, fingerprint(fresh.s).positions);
  EXPECT_NE(fingerprint(g.s).positions, with_rib.positions);

  ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
  EXPECT_EQ(fingerprint(g.s).positions, with_rib.positions);
}

TEST(ModelCharlineApi, ALaterLineThatNoLongerFitsIsFailedAndComesBack) {
  SurfaceGuard g{flat()};
  SubdivRidge lift(2.0, 6.0, 6.0, 4.0, 0.0);
  lift.target = {4.7, 5.4, 2.0, 7.3, 6.6, 2.0};
  lift.params.target = lift.target.data();
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &lift.params, nullptr), LINEA_OK) << linea_last_error_message();
  SubdivRidge crest(0.1, 6.0, 6.0, 2.0, 2.0);  // on top of the lifted patch
  crest.target = {5.6, 5.8, 2.1, 6.4, 6.3, 2.1};
  crest.params.target = crest.target.data();
  crest.params.target_points = 4;
  crest.params.limiting_points = 12;
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &crest.params, nullptr), LINEA_OK) << linea_last_error_message();

  ASSERT_EQ(linea_surface_feature_suppress(g.s, 0, 1), LINEA_OK);
  const linea_feature_info failed = info_of(g.s, 1);
  EXPECT_EQ(failed.state, LINEA_ENTRY_FAILED);
  ASSERT_GE(failed.diagnostic_count, 1u);
  linea_diagnostics diagnostics = nullptr;
  ASSERT_EQ(linea_surface_feature_diagnostics(g.s, 1, &diagnostics), LINEA_OK);
  int32_t code = 0;
  const char* parameter = nullptr;
  const char* message = nullptr;
  ASSERT_EQ(linea_diagnostics_get(diagnostics, 0, &code, &parameter, &message), LINEA_OK);
  EXPECT_EQ(std::string(parameter), "params.limiting");
  linea_diagnostics_release(diagnostics);
  // Both skipped: the grid as it was.
  const TestMesh m = flat_grid(12, 12);
  EXPECT_EQ(fingerprint(g.s).positions, m.positions);

  ASSERT_EQ(linea_surface_feature_suppress(g.s, 0, 0), LINEA_OK);
  EXPECT_EQ(info_of(g.s, 1).state, LINEA_ENTRY_ACTIVE);
}

TEST(ModelCharlineApi, TheModelFileSavesAndLoadsTheEntryByteIdentically) {
  SurfaceGuard g{flat()};
  RibSpec rib(6, 3, 9);
  ASSERT_EQ(linea_surface_insert_sweep(g.s, &rib.params, nullptr, nullptr), LINEA_OK);
  SubdivRidge ridge(0.3);
  ASSERT_EQ(linea_surface_apply_character_line(g.s, &ridge.params, nullptr), LINEA_OK);
  const std::string first = temp_path("first.json"), second = temp_path("second.json");
  ASSERT_EQ(linea_surface_save_model(g.s, first.c_str()), LINEA_OK) << linea_last_error_message();
  linea_surface loaded = nullptr;
  ASSERT_EQ(linea_surface_create_from_model(first.c_str(), &loaded), LINEA_OK) << linea_last_error_message();
  SurfaceGuard l{loaded};
  ASSERT_EQ(linea_surface_save_model(l.s, second.c_str()), LINEA_OK);
  const std::string text = read_text(first);
  EXPECT_EQ(read_text(second), text);
  EXPECT_NE(text.find("\"kind\":\"character_line\""), std::string::npos);
  EXPECT_EQ(info_of(l.s, 1).kind, LINEA_HISTORY_CHARACTER_LINE);
  EXPECT_EQ(fingerprint(l.s).positions, fingerprint(g.s).positions);

  // A malformed field of the line names it; nothing is created.
  std::string bad = text;
  const std::string from = "\"limiting_points\":30";
  ASSERT_NE(bad.find(from), std::string::npos);
  bad.replace(bad.find(from), from.size(), "\"limiting_points\":2");
  const std::string bad_path = temp_path("bad.json");
  std::ofstream(bad_path, std::ios::binary) << bad;
  linea_surface none = nullptr;
  EXPECT_EQ(linea_surface_create_from_model(bad_path.c_str(), &none), LINEA_ERROR_PARSE);
  EXPECT_NE(std::string(linea_last_error_message()).find("features[1].limiting_points: must be in 3..100000"),
            std::string::npos)
      << linea_last_error_message();
  EXPECT_EQ(none, nullptr);
  std::remove(first.c_str());
  std::remove(second.c_str());
  std::remove(bad_path.c_str());
}

}  // namespace
}  // namespace linea::test
