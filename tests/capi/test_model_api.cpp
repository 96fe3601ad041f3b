// C API tests of the feature model: history queries, edits, undo/redo, control-point moves and model files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "capi/model_test_support.h"

namespace linea::test {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "linea_model_" + name;
}

linea_feature_info info_of(linea_surface s, std::size_t index) {
  linea_feature_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_feature_info(s, index, &info), LINEA_OK) << linea_last_error_message();
  return info;
}

TEST(ModelApi, InsertionsAreRecordedWithTheirClassStateAndEdit) {
  SurfaceGuard g{modelled_surface()};
  std::size_t count = 0;
  ASSERT_EQ(linea_surface_feature_count(g.s, &count), LINEA_OK);
  EXPECT_EQ(count, 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const linea_feature_info info = info_of(g.s, i);
    EXPECT_EQ(info.kind, LINEA_HISTORY_SWEEP);
    EXPECT_EQ(info.feature_class, LINEA_FEATURE_RIB);
    EXPECT_EQ(info.state, LINEA_ENTRY_ACTIVE);
    EXPECT_EQ(info.id, static_cast<int32_t>(i + 1));
    EXPECT_EQ(info.vertex_count, 7u);
    EXPECT_EQ(info.removed_vertex_count, 7u);
    EXPECT_EQ(info.added_vertex_count, 28u);
  }
  std::vector<int32_t> path(7);
  ASSERT_EQ(linea_surface_feature_vertices(g.s, 1, path.data(), path.size()), LINEA_OK);
  EXPECT_EQ(path.front(), model_vertex(2, 5));
  linea_sweep_params p;
  ASSERT_EQ(linea_surface_feature_params(g.s, 2, &p), LINEA_OK);
  EXPECT_EQ(p.directrix_count, 7u);
  EXPECT_EQ(p.directrix[6], model_vertex(8, 8));
  EXPECT_EQ(p.section_point_count, 4u);
  EXPECT_EQ(p.section_points[4], 0.0);
  EXPECT_EQ(p.section_points[5], 0.3);
  EXPECT_EQ(p.k, 1.0);
  size_t undo = 0, redo = 9;
  ASSERT_EQ(linea_surface_undo_count(g.s, &undo, &redo), LINEA_OK);
  EXPECT_EQ(undo, 3u);
  EXPECT_EQ(redo, 0u);
}

TEST(ModelApi, EditingAScaleEqualsBuildingTheEditedHistoryFromScratch) {
  SurfaceGuard g{modelled_surface()};
  linea_sweep_params p;
  ASSERT_EQ(linea_surface_feature_params(g.s, 0, &p), LINEA_OK);
  p.k = 1.6;
  ASSERT_EQ(linea_surface_feature_set_params(g.s, 0, &p, nullptr), LINEA_OK) << linea_last_error_message();
  SurfaceGuard scratch{create(grid(model_nx, model_ny, bumpy_height))};
  RibSpec first(2, 2, 8, 1.6), second(5, 2, 8), third(8, 2, 8);
  for (RibSpec* rib : {&first, &second, &third})
    ASSERT_EQ(linea_surface_insert_sweep(scratch.s, &rib->params, nullptr, nullptr), LINEA_OK);
  const Fingerprint a = fingerprint(g.s), b = fingerprint(scratch.s);
  EXPECT_EQ(a.sizes, b.sizes);
  EXPECT_EQ(a.loops, b.loops);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_NEAR(a.positions[i], b.positions[i], 1e-12);
}

TEST(ModelApi, ARefusedEditReturnsItsDiagnosticsAndChangesNothing) {
  SurfaceGuard g{modelled_surface()};
  const Fingerprint before = fingerprint(g.s);
  RibSpec bad(2, 2, 8, -2.0);
  linea_diagnostics d = nullptr;
  EXPECT_EQ(linea_surface_feature_set_params(g.s, 0, &bad.params, &d), LINEA_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(linea_last_error_message()).find("negative_scale"), std::string::npos);
  std::size_t n = 0;
  ASSERT_EQ(linea_diagnostics_count(d, &n), LINEA_OK);
  EXPECT_GE(n, 1u);
  linea_diagnostics_release(d);
  EXPECT_TRUE(fingerprint(g.s) == before);
}

TEST(ModelApi, SuppressDeleteMoveAndVertexEditsUndoBitIdentically) {
  SurfaceGuard g{modelled_surface()};
  std::vector<Fingerprint> states{fingerprint(g.s)};
  ASSERT_EQ(linea_surface_feature_suppress(g.s, 1, 1), LINEA_OK);
  EXPECT_EQ(info_of(g.s, 1).state, LINEA_ENTRY_SUPPRESSED);
  states.push_back(fingerprint(g.s));
  const double p[3] = {11.0, 1.0, 0.9};
  ASSERT_EQ(linea_surface_move_vertex(g.s, model_vertex(11, 1), p), LINEA_OK);
  EXPECT_EQ(info_of(g.s, 3).kind, LINEA_HISTORY_VERTEX_MOVE);
  EXPECT_EQ(info_of(g.s, 3).position[2], 0.9);
  states.push_back(fingerprint(g.s));
  ASSERT_EQ(linea_surface_feature_move(g.s, 3, 0), LINEA_OK) << linea_last_error_message();
  states.push_back(fingerprint(g.s));
  ASSERT_EQ(linea_surface_feature_delete(g.s, 2), LINEA_OK);
  states.push_back(fingerprint(g.s));
  for (std::size_t back = states.size() - 1; back > 0; --back) {
    ASSERT_EQ(linea_surface_undo(g.s), LINEA_OK);
    Fingerprint now = fingerprint(g.s), expected = states[back - 1];
    now.redo = expected.redo = 0;  // the redo depth grows as we go back
    EXPECT_TRUE(now == expected) << "undo to state " << back - 1;
  }
  EXPECT_EQ(linea_surface_undo(g.s), LINEA_OK);  // the third rib's insertion
  for (int i = 0; i < 1; ++i) EXPECT_EQ(linea_surface_redo(g.s), LINEA_OK);
  EXPECT_TRUE(fingerprint(g.s).positions == states[0].positions);
}

TEST(ModelApi, SaveLoadSaveIsByteIdenticalAndGivesTheSameSurface) {
  SurfaceGuard g{modelled_surface()};
  const double p[3] = {11.0, 1.0, 0.9};
  ASSERT_EQ(linea_surface_move_vertex(g.s, model_vertex(11, 1), p), LINEA_OK);
  ASSERT_EQ(linea_surface_feature_suppress(g.s, 1, 1), LINEA_OK);
  ASSERT_EQ(linea_surface_set_edge_sharpness(g.s, model_vertex(1, 1), model_vertex(1, 2), 3.0), LINEA_OK);
  const std::string first = temp_path("first.json"), second = temp_path("second.json");
  ASSERT_EQ(linea_surface_save_model(g.s, first.c_str()), LINEA_OK) << linea_last_error_message();
  linea_surface loaded = nullptr;
  ASSERT_EQ(linea_surface_create_from_model(first.c_str(), &loaded), LINEA_OK) << linea_last_error_message();
  SurfaceGuard l{loaded};
  ASSERT_EQ(linea_surface_save_model(loaded, second.c_str()), LINEA_OK);
  EXPECT_EQ(read_text(first), read_text(second));
  Fingerprint a = fingerprint(g.s), b = fingerprint(loaded);
  a.undo = b.undo = 0;  // the undo history is not saved
  EXPECT_TRUE(a == b);
  EXPECT_EQ(info_of(loaded, 1).state, LINEA_ENTRY_SUPPRESSED);
  EXPECT_EQ(info_of(loaded, 4).kind, LINEA_HISTORY_CREASE);
  double sharpness = 0;
  ASSERT_EQ(linea_surface_get_edge_sharpness(loaded, model_vertex(1, 1), model_vertex(1, 2), &sharpness), LINEA_OK);
  EXPECT_EQ(sharpness, 3.0);
  std::remove(first.c_str());
  std::remove(second.c_str());
}

TEST(ModelApi, AnUneditedSurfaceSavesAsItsBaseWithAnEmptyHistory) {
  SurfaceGuard g{create(grid(3, 2, bumpy_height))};
  const std::string path = temp_path("plain.json");
  ASSERT_EQ(linea_surface_save_model(g.s, path.c_str()), LINEA_OK);
  linea_surface loaded = nullptr;
  ASSERT_EQ(linea_surface_create_from_model(path.c_str(), &loaded), LINEA_OK) << linea_last_error_message();
  SurfaceGuard l{loaded};
  EXPECT_TRUE(fingerprint(g.s) == fingerprint(loaded));
  EXPECT_NE(read_text(path).find("\"features\": []"), std::string::npos);
  std::remove(path.c_str());
}

TEST(ModelApi, ACloneCarriesTheHistory) {
  SurfaceGuard g{modelled_surface()};
  linea_surface copy = nullptr;
  ASSERT_EQ(linea_surface_clone(g.s, &copy), LINEA_OK);
  SurfaceGuard c{copy};
  ASSERT_EQ(linea_surface_feature_delete(copy, 0), LINEA_OK);
  std::size_t a = 0, b = 0;
  linea_surface_feature_count(g.s, &a);
  linea_surface_feature_count(copy, &b);
  EXPECT_EQ(a, 3u);
  EXPECT_EQ(b, 2u);
}

TEST(ModelApi, PatternMembersAreEntriesOfTheirOwn) {
  SurfaceGuard g{create(grid(model_nx, model_ny, bumpy_height))};
  RibSpec rib(2, 2, 8);
  std::vector<int32_t> paths;
  for (int row : {2, 6})
    for (int i = 2; i <= 8; ++i) paths.push_back(model_vertex(i, row));
  const size_t counts[] = {7, 7};
  ASSERT_EQ(linea_surface_insert_sweep_pattern(g.s, &rib.params, paths.data(), counts, nullptr, 2, nullptr, nullptr),
            LINEA_OK)
      << linea_last_error_message();
  const Fingerprint inserted = fingerprint(g.s);
  std::size_t count = 0;
  linea_surface_feature_count(g.s, &count);
  EXPECT_EQ(count, 2u);
  // Regenerating (suppress then restore) gives the pattern back exactly.
  ASSERT_EQ(linea_surface_feature_suppress(g.s, 0, 1), LINEA_OK);
  ASSERT_EQ(linea_surface_feature_suppress(g.s, 0, 0), LINEA_OK);
  EXPECT_TRUE(fingerprint(g.s).positions == inserted.positions);
  EXPECT_TRUE(fingerprint(g.s).loops == inserted.loops);
}

}  // namespace
}  // namespace linea::test
