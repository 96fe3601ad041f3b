// Surfaces made through the C API from the test meshes, and a guard that releases them.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace linea::test {

inline linea_surface create(const TestMesh& m, const linea_surface_options* options = nullptr) {
  linea_surface s = nullptr;
  const linea_status status =
      linea_surface_create(options, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                           m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), &s);
  EXPECT_EQ(status, LINEA_OK) << linea_last_error_message();
  return s;
}

// Owns a surface for the length of a test.
struct SurfaceGuard {
  linea_surface s;
  ~SurfaceGuard() { linea_surface_release(s); }
};

}  // namespace linea::test
