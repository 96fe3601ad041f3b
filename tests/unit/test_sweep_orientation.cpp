// Unit tests that every feature class faces the way the surface faces: no face of the result is turned over.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

constexpr int nx = 10, ny = 6;

// A row of the flat grid z = 0 and a tent narrower at its top than at its
// foot, so that every face of a rib or a groove built from it faces up (+z):
// the rib's walls lean inwards above the plane, the groove's below it.
FeatureParams feature_along_row_3(FeatureClass feature_class) {
  FeatureParams p;
  p.feature_class = feature_class;
  p.section.points = {{-0.7, 0, 0}, {-0.35, 0, 0.6}, {0.35, 0, 0.6}, {0.7, 0, 0}};
  for (int c = 2; c <= 8; ++c) p.directrix.vertices.push_back(3 * (nx + 1) + c);
  return p;
}

// The z component of a face's area vector (Newell's formula): positive when
// the loop runs counter-clockwise seen from above.
double area_z(const std::vector<double>& positions, const int32_t* loop, int32_t size) {
  double z = 0.0;
  for (int32_t i = 0; i < size; ++i) {
    const double* a = &positions[3 * loop[i]];
    const double* b = &positions[3 * loop[(i + 1) % size]];
    z += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * z;
}

// The smallest area_z over the faces of a level: > 0 when no face is turned over.
double smallest_area_z(const subdiv::Surface& surface, int32_t level) {
  std::vector<double> positions(3 * surface.level_vertex_count(level));
  std::vector<int32_t> sizes(surface.level_face_count(level));
  std::vector<int32_t> loops(surface.level_face_vertex_count(level));
  surface.level_positions(level, positions.data());
  surface.level_faces(level, sizes.data(), loops.data());
  double smallest = 1e300;
  std::size_t offset = 0;
  for (int32_t size : sizes) {
    smallest = std::min(smallest, area_z(positions, &loops[offset], size));
    offset += static_cast<std::size_t>(size);
  }
  return smallest;
}

class SweepOrientation : public ::testing::TestWithParam<FeatureClass> {};

TEST_P(SweepOrientation, EveryFaceOfTheControlMeshAndItsRefinementFacesUp) {
  subdiv::Surface surface(test::to_mesh_data(test::flat_grid(nx, ny)), {});
  const InsertionResult result = insert_feature(surface, feature_along_row_3(GetParam()));
  ASSERT_TRUE(result.diagnostics.empty());
  EXPECT_GT(smallest_area_z(surface, 0), 0.0);
  surface.refine(3);
  EXPECT_GT(smallest_area_z(surface, 3), 0.0);
}

TEST_P(SweepOrientation, TheMidCrossSectionSitsOnTheSideOfItsClass) {
  subdiv::Surface surface(test::to_mesh_data(test::flat_grid(nx, ny)), {});
  ASSERT_TRUE(insert_feature(surface, feature_along_row_3(GetParam())).diagnostics.empty());
  const bool intrusion = GetParam() == FeatureClass::groove || GetParam() == FeatureClass::cavity;
  // The control vertices in the plane x = 5 near row 3 (y = 3): the copy of
  // the section at mid-directrix, full size, 1.4 wide and 0.6 high or deep.
  std::vector<std::array<double, 3>> copy;
  const mesh::ControlMesh& mesh = surface.control_mesh();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const auto& p = mesh.position(static_cast<int32_t>(v));
    if (std::abs(p[0] - 5.0) < 1e-9 && std::abs(p[1] - 3.0) < 0.9) copy.push_back({p[0], p[1], p[2]});
  }
  ASSERT_EQ(copy.size(), 4u);
  std::sort(copy.begin(), copy.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; });
  EXPECT_NEAR(copy[0][1], 2.3, 1e-12);
  EXPECT_NEAR(copy[3][1], 3.7, 1e-12);
  EXPECT_NEAR(copy[0][2], 0.0, 1e-12);
  EXPECT_NEAR(copy[1][2], intrusion ? -0.6 : 0.6, 1e-12);
  EXPECT_NEAR(copy[2][2], intrusion ? -0.6 : 0.6, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Classes, SweepOrientation,
                         ::testing::Values(FeatureClass::rib, FeatureClass::groove,
                                           FeatureClass::bump, FeatureClass::cavity));

}  // namespace
}  // namespace linea::sweep
