// C API tests of linea_surface: every entry point's success path, bad input and strong guarantee.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::TestMesh;

using linea::test::create;
using linea::test::SurfaceGuard;

// A digest of everything a caller can read from a surface, for "nothing changed" checks.
std::string digest(linea_surface s) {
  std::string out;
  auto append = [&](const void* data, std::size_t bytes) {
    out.append(static_cast<const char*>(data), bytes);
  };
  linea_surface_info info;
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_get_info(s, &info), LINEA_OK);
  append(&info, sizeof(info));
  for (int32_t level = 0; level <= info.refined_level; ++level) {
    size_t nv = 0, nf = 0, nfv = 0, nc = 0;
    EXPECT_EQ(linea_surface_level_counts(s, level, &nv, &nf, &nfv), LINEA_OK);
    std::vector<double> p(3 * nv);
    std::vector<int32_t> sizes(nf), verts(nfv);
    EXPECT_EQ(linea_surface_level_positions(s, level, p.data(), nv), LINEA_OK);
    EXPECT_EQ(linea_surface_level_faces(s, level, sizes.data(), nf, verts.data(), nfv), LINEA_OK);
    EXPECT_EQ(linea_surface_level_crease_count(s, level, &nc), LINEA_OK);
    std::vector<int32_t> ev(2 * nc + 2);
    std::vector<double> sh(nc + 1);
    EXPECT_EQ(linea_surface_level_creases(s, level, ev.data(), sh.data(), nc), LINEA_OK);
    append(p.data(), p.size() * sizeof(double));
    append(sizes.data(), sizes.size() * sizeof(int32_t));
    append(verts.data(), verts.size() * sizeof(int32_t));
    append(ev.data(), 2 * nc * sizeof(int32_t));
    append(sh.data(), nc * sizeof(double));
  }
  return out;
}

// Expects `status` and a message mentioning `needle`.
void expect_failure(linea_status got, linea_status expected, const std::string& needle) {
  EXPECT_EQ(got, expected) << linea_status_name(got) << ": " << linea_last_error_message();
  EXPECT_NE(std::string(linea_last_error_message()).find(needle), std::string::npos)
      << "message: " << linea_last_error_message();
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(testing::TempDir()) / ("linea_capi_" + name);
}

TEST(Version, MatchesHeader) {
  EXPECT_EQ(linea_version_number(), LINEA_VERSION_NUMBER);
  const std::string expected = std::to_string(LINEA_VERSION_MAJOR) + "." +
                               std::to_string(LINEA_VERSION_MINOR) + "." +
                               std::to_string(LINEA_VERSION_PATCH);
  EXPECT_EQ(linea_version(), expected);
  EXPECT_STREQ(linea_status_name(LINEA_ERROR_PARSE), "LINEA_ERROR_PARSE");
  EXPECT_STREQ(linea_status_name(static_cast<linea_status>(999)), "LINEA_STATUS_UNKNOWN");
}

TEST(SurfaceCreate, CubeAndInfo) {
  SurfaceGuard g{create(linea::test::cube())};
  linea_surface_info info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(linea_surface_get_info(g.s, &info), LINEA_OK);
  EXPECT_EQ(info.vertex_count, 8u);
  EXPECT_EQ(info.face_count, 6u);
  EXPECT_EQ(info.edge_count, 12u);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_EQ(info.genus, 0);
  EXPECT_EQ(info.refined_level, 0);
  linea_surface_options options;
  ASSERT_EQ(linea_surface_get_options(g.s, &options), LINEA_OK);
  EXPECT_EQ(options.scheme, LINEA_SCHEME_CATMULL_CLARK);
  EXPECT_EQ(options.boundary, LINEA_BOUNDARY_EDGE_AND_CORNER);
}

TEST(SurfaceCreate, RejectsBadArguments) {
  const TestMesh m = linea::test::cube();
  linea_surface s = nullptr;
  const double* p = m.positions.data();
  const int32_t* fs = m.face_sizes.data();
  const int32_t* fv = m.face_vertices.data();
  expect_failure(linea_surface_create(nullptr, p, 8, fs, 6, fv, 24, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_failure(linea_surface_create(nullptr, nullptr, 8, fs, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "positions");
  expect_failure(linea_surface_create(nullptr, p, 8, nullptr, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_sizes");
  expect_failure(linea_surface_create(nullptr, p, 8, fs, 6, nullptr, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  expect_failure(linea_surface_create(nullptr, p, 0, fs, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex_count");
  expect_failure(linea_surface_create(nullptr, p, 8, fs, 0, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_count");
  expect_failure(linea_surface_create(nullptr, p, SIZE_MAX / 2, fs, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex_count");
  expect_failure(linea_surface_create(nullptr, p, 8, fs, 6, fv, 23, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  std::vector<int32_t> bad_index = m.face_vertices;
  bad_index[10] = 8;
  expect_failure(linea_surface_create(nullptr, p, 8, fs, 6, bad_index.data(), 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face 2 refers to vertex 8");
  std::vector<double> nan_positions = m.positions;
  nan_positions[7] = NAN;
  expect_failure(linea_surface_create(nullptr, nan_positions.data(), 8, fs, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex 2");
  nan_positions[7] = -INFINITY;
  expect_failure(linea_surface_create(nullptr, nan_positions.data(), 8, fs, 6, fv, 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex 2");
  EXPECT_EQ(s, nullptr);  // nothing was created
}

TEST(SurfaceCreate, RejectsBadOptions) {
  const TestMesh m = linea::test::cube();
  linea_surface s = nullptr;
  linea_surface_options options;
  ASSERT_EQ(linea_surface_options_init(&options), LINEA_OK);
  EXPECT_EQ(options.struct_size, sizeof(options));
  options.scheme = static_cast<linea_scheme>(7);
  expect_failure(linea_surface_create(&options, m.positions.data(), 8, m.face_sizes.data(), 6,
                                      m.face_vertices.data(), 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.scheme");
  linea_surface_options_init(&options);
  options.boundary = static_cast<linea_boundary>(-1);
  expect_failure(linea_surface_create(&options, m.positions.data(), 8, m.face_sizes.data(), 6,
                                      m.face_vertices.data(), 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.boundary");
  linea_surface_options_init(&options);
  options.struct_size = 3;
  expect_failure(linea_surface_create(&options, m.positions.data(), 8, m.face_sizes.data(), 6,
                                      m.face_vertices.data(), 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.struct_size");
  linea_surface_options_init(&options);
  options.scheme = LINEA_SCHEME_LOOP;  // a cube is not a triangle mesh
  expect_failure(linea_surface_create(&options, m.positions.data(), 8, m.face_sizes.data(), 6,
                                      m.face_vertices.data(), 24, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "Loop");
  EXPECT_EQ(s, nullptr);
  expect_failure(linea_surface_options_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "options");
}

TEST(SurfaceCreate, RejectsNonManifoldMeshes) {
  TestMesh bow_tie;
  bow_tie.add_vertex(0, 0, 0);
  bow_tie.add_vertex(1, 0, 0);
  bow_tie.add_vertex(1, 1, 0);
  bow_tie.add_vertex(-1, 0, 0);
  bow_tie.add_vertex(-1, -1, 0);
  bow_tie.add_face({0, 1, 2});
  bow_tie.add_face({0, 3, 4});
  linea_surface s = nullptr;
  expect_failure(linea_surface_create(nullptr, bow_tie.positions.data(), 5, bow_tie.face_sizes.data(),
                                      2, bow_tie.face_vertices.data(), 6, &s),
                 LINEA_ERROR_INVALID_MESH, "vertex 0 is non-manifold");
  const int32_t sizes[] = {3, 3, 3};
  const int32_t fins[] = {0, 1, 2, 1, 0, 3, 0, 1, 4};  // three triangles on edge (0, 1)
  const double points[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  expect_failure(linea_surface_create(nullptr, points, 5, sizes, 3, fins, 9, &s),
                 LINEA_ERROR_INVALID_MESH, "edge (0, 1) is non-manifold");
  const int32_t two[] = {2};
  expect_failure(linea_surface_create(nullptr, points, 5, two, 1, fins, 2, &s),
                 LINEA_ERROR_INVALID_MESH, "face 0 has 2 vertices");
  const int32_t repeated[] = {0, 1, 1};
  expect_failure(linea_surface_create(nullptr, points, 5, sizes, 1, repeated, 3, &s),
                 LINEA_ERROR_INVALID_MESH, "uses vertex 1 twice");
  EXPECT_EQ(s, nullptr);
}

TEST(Handles, NullReleasedAndForeignHandlesAreRefused) {
  linea_surface s = create(linea::test::cube());
  linea_surface_release(s);
  size_t n = 0;
  expect_failure(linea_surface_level_counts(s, 0, &n, nullptr, nullptr), LINEA_ERROR_INVALID_HANDLE,
                 "not a live handle");
  expect_failure(linea_surface_refine(nullptr, 1), LINEA_ERROR_INVALID_HANDLE, "NULL");
  int fake = 0;
  expect_failure(linea_surface_refine(reinterpret_cast<linea_surface>(&fake), 1),
                 LINEA_ERROR_INVALID_HANDLE, "not a live handle");
  linea_surface_release(nullptr);  // a no-op
  linea_surface_release(s);        // releasing twice is answered, not a crash
  EXPECT_EQ(linea_surface_clone(nullptr, &s), LINEA_ERROR_INVALID_HANDLE);
}

TEST(Refine, CountsPositionsFacesOfTorus) {
  SurfaceGuard g{create(linea::test::torus(8, 6))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  size_t nv = 0, nf = 0, nfv = 0;
  ASSERT_EQ(linea_surface_level_counts(g.s, 2, &nv, &nf, &nfv), LINEA_OK);
  EXPECT_EQ(nv, 48u * 16u);
  EXPECT_EQ(nf, 48u * 16u);
  EXPECT_EQ(nfv, 4u * nf);
  std::vector<double> p(3 * nv);
  std::vector<int32_t> sizes(nf), verts(nfv);
  ASSERT_EQ(linea_surface_level_positions(g.s, 2, p.data(), nv), LINEA_OK);
  ASSERT_EQ(linea_surface_level_faces(g.s, 2, sizes.data(), nf, verts.data(), nfv), LINEA_OK);
  for (int32_t size : sizes) EXPECT_EQ(size, 4);
  for (int32_t v : verts) EXPECT_LT(static_cast<size_t>(v), nv);
  // The torus's eightfold symmetry about z survives refinement: rotating the
  // refined points by 45 degrees maps the set onto itself.
  const double c = std::cos(std::acos(-1.0) / 4), sn = std::sin(std::acos(-1.0) / 4);
  double worst = 0.0;
  for (size_t i = 0; i < nv; ++i) {
    const double x = c * p[3 * i] - sn * p[3 * i + 1], y = sn * p[3 * i] + c * p[3 * i + 1];
    double best = INFINITY;
    for (size_t j = 0; j < nv; ++j)
      best = std::min(best, std::hypot(std::hypot(x - p[3 * j], y - p[3 * j + 1]), p[3 * i + 2] - p[3 * j + 2]));
    worst = std::max(worst, best);
    // Inside the control hull: below the top of the tube, within the outer ring.
    EXPECT_LE(std::fabs(p[3 * i + 2]), 1.0);
    EXPECT_LE(std::hypot(p[3 * i], p[3 * i + 1]), 4.0);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Refine, BadLevelsAndBuffers) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::string before = digest(g.s);
  expect_failure(linea_surface_refine(g.s, -1), LINEA_ERROR_OUT_OF_RANGE, "level");
  expect_failure(linea_surface_refine(g.s, 11), LINEA_ERROR_OUT_OF_RANGE, "level");
  size_t nv = 0;
  expect_failure(linea_surface_level_counts(g.s, 2, &nv, nullptr, nullptr), LINEA_ERROR_OUT_OF_RANGE,
                 "level: 2");
  expect_failure(linea_surface_level_counts(g.s, 1, nullptr, nullptr, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "NULL");
  ASSERT_EQ(linea_surface_level_counts(g.s, 1, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> p(3 * nv, -7.0);
  expect_failure(linea_surface_level_positions(g.s, 1, p.data(), nv - 1), LINEA_ERROR_BUFFER_TOO_SMALL,
                 "capacity");
  EXPECT_EQ(p[0], -7.0);  // nothing was written
  expect_failure(linea_surface_level_positions(g.s, 1, nullptr, nv), LINEA_ERROR_INVALID_ARGUMENT,
                 "positions");
  std::vector<int32_t> sizes(24), verts(96);
  expect_failure(linea_surface_level_faces(g.s, 1, sizes.data(), 23, verts.data(), 96),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_capacity");
  expect_failure(linea_surface_level_faces(g.s, 1, sizes.data(), 24, verts.data(), 95),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "face_vertex_capacity");
  expect_failure(linea_surface_level_faces(g.s, 1, nullptr, 24, verts.data(), 96),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_sizes");
  EXPECT_EQ(digest(g.s), before);
}

TEST(Creases, AnEmptyListIsCopiedWithoutBuffers) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  size_t count = 7;
  ASSERT_EQ(linea_surface_level_crease_count(g.s, 1, &count), LINEA_OK);
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(linea_surface_level_creases(g.s, 1, nullptr, nullptr, 0), LINEA_OK);
  // A capacity without buffers is still refused.
  expect_failure(linea_surface_level_creases(g.s, 1, nullptr, nullptr, 1),
                 LINEA_ERROR_INVALID_ARGUMENT, "edge_vertices");
}

TEST(Creases, SetGetAndStrongGuarantee) {
  SurfaceGuard g{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  ASSERT_EQ(linea_surface_set_edge_sharpness(g.s, 0, 1, 2.0), LINEA_OK);
  ASSERT_EQ(linea_surface_set_vertex_sharpness(g.s, 7, 3.0), LINEA_OK);
  double value = 0;
  ASSERT_EQ(linea_surface_get_edge_sharpness(g.s, 1, 0, &value), LINEA_OK);
  EXPECT_EQ(value, 2.0);
  ASSERT_EQ(linea_surface_get_vertex_sharpness(g.s, 7, &value), LINEA_OK);
  EXPECT_EQ(value, 3.0);
  size_t count = 0;
  ASSERT_EQ(linea_surface_level_crease_count(g.s, 1, &count), LINEA_OK);
  EXPECT_EQ(count, 2u);  // the edge split in two, sharpness 1 each
  std::vector<int32_t> ev(2 * count);
  std::vector<double> sh(count);
  ASSERT_EQ(linea_surface_level_creases(g.s, 1, ev.data(), sh.data(), count), LINEA_OK);
  EXPECT_EQ(sh[0], 1.0);
  expect_failure(linea_surface_level_creases(g.s, 1, ev.data(), sh.data(), 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");

  const std::string before = digest(g.s);
  expect_failure(linea_surface_set_edge_sharpness(g.s, 0, 7, 1.0), LINEA_ERROR_INVALID_ARGUMENT,
                 "not an edge");
  expect_failure(linea_surface_set_edge_sharpness(g.s, 0, 1, NAN), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_failure(linea_surface_set_edge_sharpness(g.s, 0, 1, -1.0), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_failure(linea_surface_set_edge_sharpness(g.s, 0, 99, 1.0), LINEA_ERROR_OUT_OF_RANGE,
                 "vertex 99");
  expect_failure(linea_surface_set_vertex_sharpness(g.s, -1, 1.0), LINEA_ERROR_OUT_OF_RANGE, "vertex -1");
  expect_failure(linea_surface_set_vertex_sharpness(g.s, 1, INFINITY), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_failure(linea_surface_get_edge_sharpness(g.s, 0, 1, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_failure(linea_surface_get_vertex_sharpness(g.s, 0, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "sharpness");
  expect_failure(linea_surface_level_crease_count(g.s, 3, &count), LINEA_ERROR_OUT_OF_RANGE, "level");
  EXPECT_EQ(digest(g.s), before);
}

TEST(Limit, EvaluateAndPoints) {
  SurfaceGuard g{create(linea::test::flat_grid(3, 3))};
  double p[3], du[3], dv[3], n[3];
  ASSERT_EQ(linea_surface_limit_evaluate(g.s, 4, 0.5, 0.5, p, du, dv, n), LINEA_OK);
  EXPECT_NEAR(p[0], 1.5, 1e-14);
  EXPECT_NEAR(p[1], 1.5, 1e-14);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_NEAR(du[0], 1.0, 1e-12);  // unit spacing: the parameter moves one unit per face
  EXPECT_NEAR(dv[1], 1.0, 1e-12);
  EXPECT_NEAR(n[2], 1.0, 1e-14);
  ASSERT_EQ(linea_surface_limit_evaluate(g.s, 4, 0.1, 0.2, p, nullptr, nullptr, nullptr), LINEA_OK);
  expect_failure(linea_surface_limit_evaluate(g.s, 9, 0.5, 0.5, p, du, dv, n), LINEA_ERROR_OUT_OF_RANGE,
                 "face");
  expect_failure(linea_surface_limit_evaluate(g.s, 4, 1.5, 0.5, p, du, dv, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "u, v");
  expect_failure(linea_surface_limit_evaluate(g.s, 4, NAN, 0.5, p, du, dv, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "u, v");
  expect_failure(linea_surface_limit_evaluate(g.s, 4, 0.5, 0.5, nullptr, du, dv, n),
                 LINEA_ERROR_INVALID_ARGUMENT, "position");

  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  size_t nv = 0;
  ASSERT_EQ(linea_surface_level_counts(g.s, 1, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> points(3 * nv), normals(3 * nv, 9.0);
  ASSERT_EQ(linea_surface_limit_points(g.s, 1, points.data(), normals.data(), nv), LINEA_OK);
  for (size_t i = 0; i < nv; ++i) EXPECT_NEAR(normals[3 * i + 2], 1.0, 1e-12);
  std::vector<double> untouched(3 * nv, 5.0);
  expect_failure(linea_surface_limit_points(g.s, 1, untouched.data(), nullptr, nv - 1),
                 LINEA_ERROR_BUFFER_TOO_SMALL, "capacity");
  EXPECT_EQ(untouched[0], 5.0);
  expect_failure(linea_surface_limit_points(g.s, 2, untouched.data(), nullptr, nv),
                 LINEA_ERROR_OUT_OF_RANGE, "level");
}

TEST(Clone, IsDeepAndIndependent) {
  SurfaceGuard a{create(linea::test::cube())};
  ASSERT_EQ(linea_surface_refine(a.s, 2), LINEA_OK);
  linea_surface b = nullptr;
  ASSERT_EQ(linea_surface_clone(a.s, &b), LINEA_OK);
  SurfaceGuard gb{b};
  EXPECT_EQ(digest(a.s), digest(b));
  ASSERT_EQ(linea_surface_set_edge_sharpness(b, 0, 1, 5.0), LINEA_OK);
  EXPECT_NE(digest(a.s), digest(b));
  expect_failure(linea_surface_clone(a.s, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
}

TEST(Files, RoundTripEveryFormatAtEveryLevel) {
  SurfaceGuard g{create(linea::test::torus(6, 4))};
  ASSERT_EQ(linea_surface_set_edge_sharpness(g.s, 0, 1, 3.0), LINEA_OK);
  ASSERT_EQ(linea_surface_set_vertex_sharpness(g.s, 5, 2.0), LINEA_OK);
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  for (const char* ext : {".obj", ".ply", ".off"}) {
    for (int32_t level : {0, 1}) {
      const auto path = temp_file(std::string("roundtrip") + std::to_string(level) + ext);
      ASSERT_EQ(linea_surface_write_file(g.s, path.c_str(), level), LINEA_OK) << linea_last_error_message();
      linea_surface back = nullptr;
      ASSERT_EQ(linea_surface_create_from_file(path.c_str(), nullptr, &back), LINEA_OK)
          << linea_last_error_message();
      SurfaceGuard gb{back};
      size_t nv = 0, nf = 0, nfv = 0, mv = 0, mf = 0, mfv = 0;
      ASSERT_EQ(linea_surface_level_counts(g.s, level, &nv, &nf, &nfv), LINEA_OK);
      ASSERT_EQ(linea_surface_level_counts(back, 0, &mv, &mf, &mfv), LINEA_OK);
      EXPECT_EQ(nv, mv);
      EXPECT_EQ(nf, mf);
      std::vector<double> a(3 * nv), b(3 * nv);
      linea_surface_level_positions(g.s, level, a.data(), nv);
      linea_surface_level_positions(back, 0, b.data(), nv);
      EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double))) << ext;
      if (std::string(ext) == ".obj") {  // only OBJ carries creases
        size_t ca = 0, cb = 0;
        linea_surface_level_crease_count(g.s, level, &ca);
        linea_surface_level_crease_count(back, 0, &cb);
        EXPECT_EQ(ca, cb);
        double sharpness = 0;
        if (level == 0) {
          ASSERT_EQ(linea_surface_get_vertex_sharpness(back, 5, &sharpness), LINEA_OK);
          EXPECT_EQ(sharpness, 2.0);
        }
      }
    }
  }
  const auto stl = temp_file("torus.stl");
  ASSERT_EQ(linea_surface_write_file(g.s, stl.c_str(), 1), LINEA_OK);
  // Binary STL: 80-byte header, count, 50 bytes per triangle; 96 quads make 192 triangles.
  EXPECT_EQ(std::filesystem::file_size(stl), 84u + 50u * 2u * 96u);
}

TEST(Files, BadFilesAreRefusedWithTheirName) {
  linea_surface s = nullptr;
  expect_failure(linea_surface_create_from_file("/nonexistent/dir/mesh.obj", nullptr, &s),
                 LINEA_ERROR_IO, "/nonexistent/dir/mesh.obj");
  expect_failure(linea_surface_create_from_file("mesh.xyz", nullptr, &s), LINEA_ERROR_UNSUPPORTED,
                 ".xyz");
  expect_failure(linea_surface_create_from_file(nullptr, nullptr, &s), LINEA_ERROR_INVALID_ARGUMENT,
                 "path");
  const auto malformed = temp_file("malformed.obj");
  std::ofstream(malformed) << "v 0 0 0\nv 1 0 0\nv 1 x 0\nf 1 2 3\n";
  expect_failure(linea_surface_create_from_file(malformed.c_str(), nullptr, &s), LINEA_ERROR_PARSE,
                 ":3");
  const auto bow_tie = temp_file("bowtie.obj");
  std::ofstream(bow_tie) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n";
  expect_failure(linea_surface_create_from_file(bow_tie.c_str(), nullptr, &s), LINEA_ERROR_INVALID_MESH,
                 "vertex 0 is non-manifold");
  EXPECT_EQ(s, nullptr);

  SurfaceGuard g{create(linea::test::cube())};
  expect_failure(linea_surface_write_file(g.s, temp_file("out.xyz").c_str(), 0), LINEA_ERROR_UNSUPPORTED,
                 ".xyz");
  expect_failure(linea_surface_write_file(g.s, "/nonexistent/dir/out.obj", 0), LINEA_ERROR_IO,
                 "/nonexistent/dir/out.obj");
  expect_failure(linea_surface_write_file(g.s, temp_file("out.obj").c_str(), 1), LINEA_ERROR_OUT_OF_RANGE,
                 "level");
  expect_failure(linea_surface_write_file(g.s, nullptr, 0), LINEA_ERROR_INVALID_ARGUMENT, "path");
}

TEST(Files, ObjTagsSetOptionsAndCreases) {
  const auto path = temp_file("tagged.obj");
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                         "f 1 2 5 4\nf 2 3 6 5\n"
                         "t interpolateboundary 1/0/0 2\n"  // 2 = edge only (RenderMan numbering)

                         "t crease 2/1/0 1 4 2.5\n";
  linea_surface s = nullptr;
  ASSERT_EQ(linea_surface_create_from_file(path.c_str(), nullptr, &s), LINEA_OK) << linea_last_error_message();
  SurfaceGuard g{s};
  linea_surface_options options;
  ASSERT_EQ(linea_surface_get_options(s, &options), LINEA_OK);
  EXPECT_EQ(options.boundary, LINEA_BOUNDARY_EDGE_ONLY);
  double sharpness = 0;
  ASSERT_EQ(linea_surface_get_edge_sharpness(s, 1, 4, &sharpness), LINEA_OK);
  EXPECT_EQ(sharpness, 2.5);
}

TEST(ErrorMessage, IsPerThreadAndKeptUntilNextFailure) {
  linea_surface s = nullptr;
  linea_surface_refine(nullptr, 1);
  const std::string main_message = linea_last_error_message();
  std::string other_message = "unset";
  std::thread([&] { other_message = linea_last_error_message(); }).join();
  EXPECT_EQ(other_message, "");
  EXPECT_EQ(linea_last_error_message(), main_message);
  (void)s;
}

}  // namespace
