// Bad input to the Creases section of linea.h: a status and a message, never a crash or a change.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "capi/bad_input_checks.h"

namespace {

using namespace linea::test;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int32_t big = std::numeric_limits<int32_t>::max();

TEST(BadInputCreases, SetEdgeSharpness) {
  Handles h;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_set_edge_sharpness(s, 0, 1, 1.0);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_set_edge_sharpness(h.surface, 0, 1, nan), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_refused(linea_surface_set_edge_sharpness(h.surface, 0, 1, inf), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_refused(linea_surface_set_edge_sharpness(h.surface, 0, 1, -1.0), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  // Vertices 0 and 8 exist but share no edge; -1 and big do not exist.
  expect_refused(linea_surface_set_edge_sharpness(h.surface, 0, 8, 1.0), LINEA_ERROR_INVALID_ARGUMENT,
                 "(0, 8)");
  EXPECT_NE(linea_surface_set_edge_sharpness(h.surface, -1, 0, 1.0), LINEA_OK);
  EXPECT_NE(std::string(linea_last_error_message()).find("-1"), std::string::npos);
  EXPECT_NE(linea_surface_set_edge_sharpness(h.surface, 0, big, 1.0), LINEA_OK);
  EXPECT_NE(linea_surface_set_edge_sharpness(h.surface, 3, 3, 1.0), LINEA_OK);
  EXPECT_STRNE(linea_last_error_message(), "");
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputCreases, GetEdgeSharpness) {
  Handles h;
  double sharpness = 7.0;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_get_edge_sharpness(s, 0, 1, &sharpness);
  });
  expect_refused(linea_surface_get_edge_sharpness(h.surface, 0, 1, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  EXPECT_NE(linea_surface_get_edge_sharpness(h.surface, 0, 8, &sharpness), LINEA_OK);
  EXPECT_NE(linea_surface_get_edge_sharpness(h.surface, big, -big, &sharpness), LINEA_OK);
  EXPECT_STRNE(linea_last_error_message(), "");
  EXPECT_EQ(sharpness, 7.0);  // nothing written on failure
}

TEST(BadInputCreases, VertexSharpness) {
  Handles h;
  double sharpness = 7.0;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_set_vertex_sharpness(s, 0, 1.0);
  });
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_get_vertex_sharpness(s, 0, &sharpness);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_set_vertex_sharpness(h.surface, 0, nan), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_refused(linea_surface_set_vertex_sharpness(h.surface, 0, -inf), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_refused(linea_surface_set_vertex_sharpness(h.surface, 0, -0.5), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  for (int32_t v : {-1, 35, big}) {
    EXPECT_NE(linea_surface_set_vertex_sharpness(h.surface, v, 1.0), LINEA_OK);
    EXPECT_NE(std::string(linea_last_error_message()).find(std::to_string(v)), std::string::npos)
        << linea_last_error_message();
    EXPECT_NE(linea_surface_get_vertex_sharpness(h.surface, v, &sharpness), LINEA_OK);
  }
  expect_refused(linea_surface_get_vertex_sharpness(h.surface, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  EXPECT_EQ(sharpness, 7.0);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputCreases, LevelCreases) {
  Handles h;
  size_t count = 99;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_crease_count(s, 0, &count);
  });
  EXPECT_EQ(count, 99u);
  expect_refused(linea_surface_level_crease_count(h.surface, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "count");
  for (int32_t level : {-1, 2, big})
    expect_refused(linea_surface_level_crease_count(h.surface, level, &count), LINEA_ERROR_OUT_OF_RANGE,
                   "level");
  ASSERT_EQ(linea_surface_level_crease_count(h.surface, 1, &count), LINEA_OK);
  ASSERT_GT(count, 1u);
  std::vector<int32_t> edges(2 * count, -7);
  std::vector<double> sharpness(count, -7.0);
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_creases(s, 1, edges.data(), sharpness.data(), count);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_level_creases(h.surface, 1, nullptr, sharpness.data(), count),
                 LINEA_ERROR_INVALID_ARGUMENT, "edge_vertices");
  expect_refused(linea_surface_level_creases(h.surface, 1, edges.data(), nullptr, count),
                 LINEA_ERROR_INVALID_ARGUMENT, "sharpness");
  expect_refused(linea_surface_level_creases(h.surface, 1, edges.data(), sharpness.data(), count - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  expect_refused(linea_surface_level_creases(h.surface, 5, edges.data(), sharpness.data(), count),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(edges[0], -7);  // nothing written on failure
  EXPECT_EQ(sharpness[0], -7.0);
  EXPECT_EQ(h.hash(), before);
}

}  // namespace
