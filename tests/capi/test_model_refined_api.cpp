// C API tests: the history's edits keep a surface's refined levels, equal to refining it again.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "capi/model_test_support.h"
#include "support/level_correspondence.h"

namespace linea::test {
namespace {

constexpr int32_t kLevels = 2;

int32_t refined_level(linea_surface s) {
  linea_surface_info info{};
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_get_info(s, &info), LINEA_OK) << linea_last_error_message();
  return info.refined_level;
}

std::vector<double> positions(linea_surface s, int32_t level) {
  size_t vertices = 0, faces = 0, corners = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &vertices, &faces, &corners), LINEA_OK);
  std::vector<double> out(3 * vertices);
  EXPECT_EQ(linea_surface_level_positions(s, level, out.data(), vertices), LINEA_OK) << linea_last_error_message();
  return out;
}

// Every refined level equals that of a copy, which refines the control mesh again in full.
void expect_as_refined_again(linea_surface s) {
  ASSERT_EQ(refined_level(s), kLevels);
  linea_surface copy = nullptr;
  ASSERT_EQ(linea_surface_clone(s, &copy), LINEA_OK);
  for (int32_t level = 1; level <= kLevels; ++level) {
    const std::vector<double> kept = positions(s, level), again = positions(copy, level);
    ASSERT_EQ(kept.size(), again.size());
    for (std::size_t i = 0; i < kept.size(); ++i) ASSERT_NEAR(kept[i], again[i], 1e-12) << "level " << level << ": " << i;
  }
  linea_surface_release(copy);
}

TEST(ModelRefinedApi, ScaleEditsControlPointMovesAndTheirUndoKeepTheRefinedLevels) {
  linea_surface s = modelled_surface();
  ASSERT_EQ(linea_surface_refine(s, kLevels), LINEA_OK);
  RibSpec higher(5, 2, 8, 1.4);  // the middle rib, scaled: rebuilt locally
  ASSERT_EQ(linea_surface_feature_set_params(s, 1, &higher.params, nullptr), LINEA_OK) << linea_last_error_message();
  expect_as_refined_again(s);
  const double position[] = {10.2, 9.1, 0.8};
  ASSERT_EQ(linea_surface_move_vertex(s, model_vertex(10, 9), position), LINEA_OK);
  expect_as_refined_again(s);
  ASSERT_EQ(linea_surface_undo(s), LINEA_OK);
  expect_as_refined_again(s);
  ASSERT_EQ(linea_surface_undo(s), LINEA_OK);
  expect_as_refined_again(s);
  ASSERT_EQ(linea_surface_redo(s), LINEA_OK);
  expect_as_refined_again(s);
  // Suppressing a rib changes the topology: the levels are kept, renumbered (below).
  ASSERT_EQ(linea_surface_feature_suppress(s, 0, 1), LINEA_OK);
  EXPECT_EQ(refined_level(s), kLevels);
  linea_surface_release(s);
}

LevelArrays level_arrays(linea_surface s, int32_t level) {
  LevelArrays out;
  size_t vertices = 0, faces = 0, face_vertices = 0, creases = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &vertices, &faces, &face_vertices), LINEA_OK);
  out.positions.resize(3 * vertices);
  out.limit.resize(3 * vertices);
  out.face_sizes.resize(faces);
  out.face_vertices.resize(face_vertices);
  EXPECT_EQ(linea_surface_level_positions(s, level, out.positions.data(), vertices), LINEA_OK);
  EXPECT_EQ(linea_surface_limit_points(s, level, out.limit.data(), nullptr, vertices), LINEA_OK);
  EXPECT_EQ(linea_surface_level_faces(s, level, out.face_sizes.data(), faces, out.face_vertices.data(), face_vertices),
            LINEA_OK);
  EXPECT_EQ(linea_surface_level_crease_count(s, level, &creases), LINEA_OK);
  std::vector<int32_t> ends(2 * creases);
  std::vector<double> sharpness(creases);
  EXPECT_EQ(linea_surface_level_creases(s, level, ends.data(), sharpness.data(), creases), LINEA_OK);
  for (size_t c = 0; c < creases; ++c) out.creases.emplace_back(ends[2 * c], ends[2 * c + 1], sharpness[c]);
  return out;
}

// Every level of `s` against a new surface made from its control mesh and refined.
void expect_as_refined_afresh(linea_surface s) {
  ASSERT_EQ(refined_level(s), kLevels);
  const LevelArrays control = level_arrays(s, 0);
  linea_surface fresh = nullptr;
  ASSERT_EQ(linea_surface_create(nullptr, control.positions.data(), control.positions.size() / 3,
                                 control.face_sizes.data(), control.face_sizes.size(), control.face_vertices.data(),
                                 control.face_vertices.size(), &fresh),
            LINEA_OK);
  for (const auto& [a, b, sharpness] : control.creases)
    ASSERT_EQ(linea_surface_set_edge_sharpness(fresh, a, b, sharpness), LINEA_OK);
  ASSERT_EQ(linea_surface_refine(fresh, kLevels), LINEA_OK);
  for (int32_t level = 1; level <= kLevels; ++level) {
    const std::string what = "level " + std::to_string(level);
    expect_same_level(level_arrays(s, level), level_arrays(fresh, level), what.c_str());
  }
  linea_surface_release(fresh);
}

// A rib along row `row` of a 30 x 20 grid (large enough for the edit to stay local).
struct WideRib {
  static constexpr int nx = 30;
  double section[12] = {-0.2, 0, 0, -0.1, 0, 0.3, 0.1, 0, 0.3, 0.2, 0, 0};
  std::vector<int32_t> path;
  linea_sweep_params params;
  WideRib(int row, int from, int to) {
    for (int i = from; i <= to; ++i) path.push_back(row * (nx + 1) + i);
    linea_sweep_params_init(&params);
    params.section_points = section;
    params.section_point_count = 4;
    params.directrix = path.data();
    params.directrix_count = path.size();
    params.crease_sharpness = 1.5;
  }
  WideRib(const WideRib&) = delete;
};

TEST(ModelRefinedApi, InsertionsTheirUndoAndSuppressionKeepTheRefinedLevels) {
  linea_surface s = create(grid(WideRib::nx, 20, bumpy_height));
  ASSERT_EQ(linea_surface_refine(s, kLevels), LINEA_OK);
  size_t before = 0;
  ASSERT_EQ(linea_surface_level_counts(s, kLevels, &before, nullptr, nullptr), LINEA_OK);
  WideRib first(5, 4, 12), second(14, 10, 20);
  ASSERT_EQ(linea_surface_insert_sweep(s, &first.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  size_t after = 0;
  ASSERT_EQ(linea_surface_level_counts(s, kLevels, &after, nullptr, nullptr), LINEA_OK);  // no refine call
  EXPECT_GT(after, before);
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_insert_sweep(s, &second.params, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_undo(s), LINEA_OK);
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_redo(s), LINEA_OK);
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_feature_suppress(s, 0, 1), LINEA_OK);
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_feature_delete(s, 1), LINEA_OK);
  expect_as_refined_afresh(s);
  ASSERT_EQ(linea_surface_undo(s), LINEA_OK);
  ASSERT_EQ(linea_surface_undo(s), LINEA_OK);
  expect_as_refined_afresh(s);
  linea_surface_release(s);
}

}  // namespace
}  // namespace linea::test
