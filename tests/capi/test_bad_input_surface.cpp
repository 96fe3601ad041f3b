// Bad input to the Versions and Surfaces sections of linea.h: a status and a message, never a crash or a change.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "capi/bad_input_checks.h"

namespace {

using namespace linea::test;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr size_t huge = std::numeric_limits<size_t>::max();

// A C caller may pass any int as a linea_status. C++ code may not load such an
// enum value, so the value is made and passed here, out of UBSan's enum check.
#if defined(__GNUC__)
__attribute__((no_sanitize("enum")))
#endif
const char* status_name_of(int32_t value) {
  linea_status status;
  std::memcpy(&status, &value, sizeof(status));
  return linea_status_name(status);
}

TEST(BadInputVersions, AnswersForAnyStatus) {
  EXPECT_STREQ(linea_version(), "0.1.0");
  EXPECT_EQ(linea_version_number(), LINEA_VERSION_NUMBER);
  // Values outside the enum (as a C caller may pass any int) get a name, not a crash
  // or undefined behaviour (UBSan checks the library's reading of it).
  for (int32_t value : {-1, 12, 1000, std::numeric_limits<int32_t>::min()})
    EXPECT_STREQ(status_name_of(value), "LINEA_STATUS_UNKNOWN") << value;
  // The message of a failure stays until the next call on the thread.
  linea_surface_refine(nullptr, 1);
  EXPECT_NE(std::string(linea_last_error_message()).find("surface"), std::string::npos);
}

TEST(BadInputSurfaces, OptionsInitAndGetOptions) {
  Handles h;
  expect_refused(linea_surface_options_init(nullptr), LINEA_ERROR_INVALID_ARGUMENT, "options");
  linea_surface_options options;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_get_options(s, &options); });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_get_options(h.surface, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "options");
  EXPECT_EQ(h.hash(), before);
}

TEST(BadInputSurfaces, CreateRefusesEveryBadArray) {
  const TestMesh m = cube();
  const double* p = m.positions.data();
  const int32_t* sizes = m.face_sizes.data();
  const int32_t* verts = m.face_vertices.data();
  const size_t nv = m.vertex_count(), nf = m.face_sizes.size(), nfv = m.face_vertices.size();
  linea_surface s = nullptr;
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, nf, verts, nfv, nullptr),
                 LINEA_ERROR_INVALID_ARGUMENT, "out");
  expect_refused(linea_surface_create(nullptr, nullptr, nv, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "positions");
  expect_refused(linea_surface_create(nullptr, p, nv, nullptr, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_sizes");
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, nf, nullptr, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  expect_refused(linea_surface_create(nullptr, p, 0, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex_count");
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, 0, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_count");
  // Huge counts are refused before anything is read or allocated.
  expect_refused(linea_surface_create(nullptr, p, huge, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex_count");
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, huge, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_count");
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, nf, verts, huge, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertex_count");
  // Counts that do not add up: too short a face-vertex list.
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, nf, verts, nfv - 1, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face_vertices");
  TestMesh bad = m;
  bad.positions[4] = nan;
  expect_refused(linea_surface_create(nullptr, bad.positions.data(), nv, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex 1");
  bad.positions[4] = inf;
  expect_refused(linea_surface_create(nullptr, bad.positions.data(), nv, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "vertex 1");
  bad = m;
  bad.face_vertices[3] = -1;
  expect_refused(linea_surface_create(nullptr, p, nv, sizes, nf, bad.face_vertices.data(), nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "face 0");
  bad = m;
  bad.face_sizes[0] = -4;
  expect_refused(linea_surface_create(nullptr, p, nv, bad.face_sizes.data(), nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_MESH, "face_sizes: face 0 has -4 vertices");
  bad.face_sizes[0] = std::numeric_limits<int32_t>::max();
  EXPECT_NE(linea_surface_create(nullptr, p, nv, bad.face_sizes.data(), nf, verts, nfv, &s), LINEA_OK);
  EXPECT_STRNE(linea_last_error_message(), "");
  linea_surface_options options;
  linea_surface_options_init(&options);
  options.struct_size = 3;
  expect_refused(linea_surface_create(&options, p, nv, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.struct_size");
  linea_surface_options_init(&options);
  std::memset(&options.scheme, 0x7f, sizeof(options.scheme));
  expect_refused(linea_surface_create(&options, p, nv, sizes, nf, verts, nfv, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.scheme");
  EXPECT_EQ(s, nullptr);  // untouched on every failure
}

TEST(BadInputSurfaces, CreateFromFileRefusesMissingAndUnknownFiles) {
  linea_surface s = nullptr;
  expect_refused(linea_surface_create_from_file(nullptr, nullptr, &s), LINEA_ERROR_INVALID_ARGUMENT,
                 "path");
  expect_refused(linea_surface_create_from_file("a.obj", nullptr, nullptr), LINEA_ERROR_INVALID_ARGUMENT,
                 "out");
  expect_refused(linea_surface_create_from_file("no-such-dir/none.obj", nullptr, &s), LINEA_ERROR_IO,
                 "none.obj");
  expect_refused(linea_surface_create_from_file("mesh.xyz", nullptr, &s), LINEA_ERROR_UNSUPPORTED,
                 "mesh.xyz");
  expect_refused(linea_surface_create_from_file("", nullptr, &s), LINEA_ERROR_UNSUPPORTED, "");
  linea_surface_options options;
  linea_surface_options_init(&options);
  options.struct_size = 1;
  const std::string path = (std::filesystem::temp_directory_path() / "linea-bad-input.obj").string();
  {
    Handles h;
    ASSERT_EQ(linea_surface_write_file(h.surface, path.c_str(), 0), LINEA_OK);
  }
  expect_refused(linea_surface_create_from_file(path.c_str(), &options, &s),
                 LINEA_ERROR_INVALID_ARGUMENT, "options.struct_size");
  std::filesystem::remove(path);
  EXPECT_EQ(s, nullptr);
}

TEST(BadInputSurfaces, CloneReleaseAndInfo) {
  Handles h;
  linea_surface copy = nullptr;
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_clone(s, &copy); });
  EXPECT_EQ(copy, nullptr);
  expect_refused(linea_surface_clone(h.surface, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "out");
  linea_surface_info info;
  info.struct_size = sizeof(info);
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_get_info(s, &info); });
  const uint64_t before = h.hash();
  expect_refused(linea_surface_get_info(h.surface, nullptr), LINEA_ERROR_INVALID_ARGUMENT, "info");
  info.struct_size = 0;
  expect_refused(linea_surface_get_info(h.surface, &info), LINEA_ERROR_INVALID_ARGUMENT, "struct_size");
  // Releasing NULL, a released handle or a foreign pointer is a no-op, never a double free.
  for (linea_surface s : h.not_surfaces()) linea_surface_release(s);
  EXPECT_EQ(h.hash(), before);
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_get_info(h.surface, &info), LINEA_OK);
}

TEST(BadInputSurfaces, WriteFileRefusesBadPathsAndLevels) {
  Handles h;
  const std::string path = (std::filesystem::temp_directory_path() / "linea-bad-write.obj").string();
  expect_handles_refused(h, h.not_surfaces(), "surface",
                         [&](linea_surface s) { return linea_surface_write_file(s, path.c_str(), 0); });
  EXPECT_FALSE(std::filesystem::exists(path));
  const uint64_t before = h.hash();
  expect_refused(linea_surface_write_file(h.surface, nullptr, 0), LINEA_ERROR_INVALID_ARGUMENT, "path");
  expect_refused(linea_surface_write_file(h.surface, path.c_str(), 2), LINEA_ERROR_OUT_OF_RANGE, "level");
  expect_refused(linea_surface_write_file(h.surface, path.c_str(), -1), LINEA_ERROR_OUT_OF_RANGE, "level");
  expect_refused(linea_surface_write_file(h.surface, "mesh.xyz", 0), LINEA_ERROR_UNSUPPORTED, "mesh.xyz");
  expect_refused(linea_surface_write_file(h.surface, "no-such-dir/m.obj", 0), LINEA_ERROR_IO, "m.obj");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(h.hash(), before);
}

}  // namespace
