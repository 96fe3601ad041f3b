// C API tests: the history's position-only edits keep a surface's refined levels, equal to refining it again.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <vector>

#include "capi/model_test_support.h"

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
  // Suppressing a rib changes the topology: the levels are dropped.
  ASSERT_EQ(linea_surface_feature_suppress(s, 0, 1), LINEA_OK);
  EXPECT_EQ(refined_level(s), 0);
  linea_surface_release(s);
}

}  // namespace
}  // namespace linea::test
