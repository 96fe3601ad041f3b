// Bad input to the Refinement and Limit surface sections of linea.h: a status and a message, never a crash or a change.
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
constexpr size_t huge = std::numeric_limits<size_t>::max();

TEST(BadInputRefinement, Refine) {
  Handles h;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_refine(s, 1); });
  const uint64_t before = h.hash();
  for (int32_t level : {-1, 11, big, std::numeric_limits<int32_t>::min()})
    expect_refused(linea_surface_refine(h.surface, level), LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputRefinement, LevelCounts) {
  Handles h;
  size_t nv = 7, nf = 7, nfv = 7;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_counts(s, 0, &nv, &nf, &nfv);
  });
  expect_refused(linea_surface_level_counts(h.surface, 0, nullptr, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "NULL");
  for (int32_t level : {-1, 2, big})
    expect_refused(linea_surface_level_counts(h.surface, level, &nv, &nf, &nfv), LINEA_ERROR_OUT_OF_RANGE,
                   "level");
  EXPECT_EQ(nv + nf + nfv, 21u);  // nothing written on failure
}

TEST(BadInputRefinement, LevelPositionsAndFaces) {
  Handles h;
  size_t nv = 0, nf = 0, nfv = 0;
  ASSERT_EQ(linea_surface_level_counts(h.surface, 1, &nv, &nf, &nfv), LINEA_OK);
  std::vector<double> p(3 * nv, -7.0);
  std::vector<int32_t> sizes(nf, -7), verts(nfv, -7);
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_positions(s, 1, p.data(), nv);
  });
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_faces(s, 1, sizes.data(), nf, verts.data(), nfv);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_level_positions(h.surface, 1, nullptr, nv), LINEA_ERROR_INVALID_ARGUMENT,
                 "positions");
  expect_refused(linea_surface_level_positions(h.surface, 1, p.data(), nv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  expect_refused(linea_surface_level_positions(h.surface, 1, p.data(), 0), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "capacity");
  expect_refused(linea_surface_level_positions(h.surface, 3, p.data(), huge), LINEA_ERROR_OUT_OF_RANGE,
                 "level");
  expect_refused(linea_surface_level_faces(h.surface, 1, nullptr, nf, verts.data(), nfv),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_sizes");
  expect_refused(linea_surface_level_faces(h.surface, 1, sizes.data(), nf, nullptr, nfv),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  expect_refused(linea_surface_level_faces(h.surface, 1, sizes.data(), nf - 1, verts.data(), nfv),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_capacity");
  expect_refused(linea_surface_level_faces(h.surface, 1, sizes.data(), nf, verts.data(), nfv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_vertex_capacity");
  expect_refused(linea_surface_level_faces(h.surface, -1, sizes.data(), nf, verts.data(), nfv),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(p[0], -7.0);
  EXPECT_EQ(sizes[0], -7);
  EXPECT_EQ(verts[0], -7);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputRefinement, LevelPath) {
  Handles h;
  const int32_t path[] = {15, 16, 17};
  std::vector<int32_t> out(5, -7);
  size_t count = 99;
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_level_path(s, 1, path, 3, 0, out.data(), out.size(), &count);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_level_path(h.surface, 1, nullptr, 3, 0, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_surface_level_path(h.surface, 1, path, 3, 0, out.data(), 5, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "level_path_count");
  expect_refused(linea_surface_level_path(h.surface, 1, path, 3, 0, nullptr, 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "level_path");
  expect_refused(linea_surface_level_path(h.surface, 1, path, huge, 0, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "path_count");
  expect_refused(linea_surface_level_path(h.surface, 1, path, 3, 0, out.data(), 4, &count),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  for (int32_t level : {-1, 2, big})
    expect_refused(linea_surface_level_path(h.surface, level, path, 3, 0, out.data(), 5, &count),
                   LINEA_ERROR_OUT_OF_RANGE, "level");
  const int32_t jump[] = {15, 16, 18};  // 16 and 18 share no edge
  expect_refused(linea_surface_level_path(h.surface, 1, jump, 3, 0, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "path[2]");
  const int32_t diagonal[] = {15, 23};  // across a face, not along an edge
  expect_refused(linea_surface_level_path(h.surface, 0, diagonal, 2, 0, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "path[1]");
  for (int32_t vertex : {-1, 35, big}) {
    const int32_t outside[] = {15, vertex};
    expect_refused(linea_surface_level_path(h.surface, 1, outside, 2, 0, out.data(), 5, &count),
                   LINEA_ERROR_OUT_OF_RANGE, "path[1]");
  }
  // Open, {15, 16, 17} is a path; closed, 17 and 15 share no edge.
  expect_refused(linea_surface_level_path(h.surface, 1, path, 3, 1, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "path[0]");
  expect_refused(linea_surface_level_path(h.surface, 1, path, 2, 1, out.data(), 5, &count),
                 LINEA_ERROR_INVALID_ARGUMENT, "closed");
  EXPECT_EQ(count, 99u);  // nothing written on failure
  EXPECT_EQ(out[0], -7);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputLimit, Evaluate) {
  Handles h;
  double p[3] = {-7, -7, -7}, du[3], dv[3], n[3];
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_limit_evaluate(s, 0, 0.5, 0.5, p, du, dv, n);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_limit_evaluate(h.surface, 0, 0.5, 0.5, nullptr, du, dv, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "position");
  for (int32_t face : {-1, 24, big})
    expect_refused(linea_surface_limit_evaluate(h.surface, face, 0.5, 0.5, p, du, dv, n),
                   LINEA_ERROR_OUT_OF_RANGE, "face");
  for (double bad : {nan, inf, -inf}) {
    EXPECT_NE(linea_surface_limit_evaluate(h.surface, 0, bad, 0.5, p, du, dv, n), LINEA_OK);
    EXPECT_NE(std::string(linea_last_error_message()).find("u"), std::string::npos);
    EXPECT_NE(linea_surface_limit_evaluate(h.surface, 0, 0.5, bad, p, du, dv, n), LINEA_OK);
    EXPECT_NE(std::string(linea_last_error_message()).find("v"), std::string::npos);
  }
  EXPECT_NE(linea_surface_limit_evaluate(h.surface, 0, 1.5, 0.5, p, du, dv, n), LINEA_OK);
  EXPECT_NE(linea_surface_limit_evaluate(h.surface, 0, 0.5, -0.5, p, du, dv, n), LINEA_OK);
  EXPECT_EQ(p[0], -7.0);
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputLimit, Points) {
  Handles h;
  size_t nv = 0;
  ASSERT_EQ(linea_surface_level_counts(h.surface, 1, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> p(3 * nv, -7.0), n(3 * nv, -7.0);
  expect_handles_refused(h, h.not_surfaces(), "surface", [&](linea_surface s) {
    return linea_surface_limit_points(s, 1, p.data(), n.data(), nv);
  });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_limit_points(h.surface, 1, nullptr, n.data(), nv),
                 LINEA_ERROR_INVALID_ARGUMENT, "positions");
  expect_refused(linea_surface_limit_points(h.surface, 1, p.data(), n.data(), nv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  expect_refused(linea_surface_limit_points(h.surface, 2, p.data(), n.data(), huge),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(p[0], -7.0);
  EXPECT_EQ(n[0], -7.0);
  EXPECT_EQ(h.hash(), before);
}

}  // namespace
