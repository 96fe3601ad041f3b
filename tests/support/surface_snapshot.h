// A control mesh as exact bytes (positions and face loops), compared bit for bit or within a tolerance.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/subdiv/surface.h"

namespace linea::test {

struct Snapshot {
  std::vector<double> positions;
  std::vector<int32_t> sizes, loops;
};

inline Snapshot snapshot(const subdiv::Surface& s) {
  Snapshot out;
  s.control_mesh().copy_positions(out.positions);
  s.control_mesh().copy_faces(out.sizes, out.loops);
  return out;
}

inline bool same_positions(const Snapshot& a, const Snapshot& b) {
  return a.positions.size() == b.positions.size() &&
         std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(double)) == 0;
}

inline void expect_identical(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_TRUE(same_positions(a, b));
  EXPECT_EQ(a.sizes, b.sizes);
  EXPECT_EQ(a.loops, b.loops);
}

inline void expect_close(const Snapshot& a, const Snapshot& b, double tolerance = 1e-12) {
  ASSERT_EQ(a.sizes, b.sizes);
  ASSERT_EQ(a.loops, b.loops);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    ASSERT_NEAR(a.positions[i], b.positions[i], tolerance) << "coordinate " << i;
}

}  // namespace linea::test
