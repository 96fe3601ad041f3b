// Unit tests of generated patterns: translated and rotated copies of a directrix snapped onto edge paths.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/sweep/generated_pattern.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

TEST(GeneratedPattern, TranslationAlongAGrid) {
  const int nx = 10, ny = 10;
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  DirectrixParams base;
  for (int i = 2; i <= 6; ++i) base.vertices.push_back(2 * (nx + 1) + i);
  PatternTransform shift;
  shift.step = {0, 3, 0};
  const auto members = generate_pattern_selections(mesh, base, 3, shift);
  ASSERT_EQ(members.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(members[k].vertices.size(), 5u);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(members[k].vertices[i], (2 + 3 * k) * (nx + 1) + 2 + i);
  }
}

TEST(GeneratedPattern, RotationAboutTheAxisOfATorus) {
  const int nu = 12, nv = 8;
  const mesh::ControlMesh mesh(to_mesh_data(test::torus(nu, nv)));
  DirectrixParams base;  // part of the tube's cross-section at i = 0
  for (int j = 0; j < 4; ++j) base.vertices.push_back(j * nu);
  PatternTransform turn;
  turn.kind = PatternTransform::Kind::rotation;
  turn.axis_direction = {0, 0, 1};
  turn.angle = 2 * std::acos(-1.0) / nu * 3;  // every third meridian
  const auto members = generate_pattern_selections(mesh, base, 4, turn);
  ASSERT_EQ(members.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(members[k].vertices.size(), 4u) << k;
    for (int j = 0; j < 4; ++j) EXPECT_EQ(members[k].vertices[j], j * nu + 3 * k);
  }
}

TEST(GeneratedPattern, CopiesNoEdgePathFollowsAreNamed) {
  const int nx = 6, ny = 6;
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  DirectrixParams base;
  for (int i = 1; i <= 4; ++i) base.vertices.push_back(2 * (nx + 1) + i);
  PatternTransform diagonal;
  diagonal.step = {0.5, 0.5, 0};  // the copy runs through face centres: no edge path is near
  try {
    generate_pattern_selections(mesh, base, 2, diagonal);
    FAIL() << "a copy between the edges was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::invalid_argument);
    EXPECT_EQ(std::string(e.what()).rfind("pattern.member[1]: ", 0), 0u) << e.what();
  }
  PatternTransform far;
  far.step = {0, 40, 0};  // far beyond the grid: it projects onto the border row
  EXPECT_NO_THROW(generate_pattern_selections(mesh, base, 2, far));
  EXPECT_THROW(generate_pattern_selections(mesh, base, 0, far), Error);
  DirectrixParams single{{3}, false, {}, {}, 0.0};
  EXPECT_THROW(generate_pattern_selections(mesh, single, 2, far), Error);
}

}  // namespace
}  // namespace linea::sweep
