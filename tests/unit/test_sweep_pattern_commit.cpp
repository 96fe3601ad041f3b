// Unit tests of a pattern inserted as one edit: the same surface and member edits as inserting the members in turn.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "core/sweep/pattern.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

constexpr int nx = 16, ny = 8;
int32_t at(int i, int j) { return j * (nx + 1) + i; }

subdiv::Surface creased_grid() {
  subdiv::Surface s(test::to_mesh_data(test::grid(nx, ny, test::bumpy_height)), {});
  for (int i = 0; i < nx; ++i) s.set_edge_sharpness(at(i, 5), at(i + 1, 5), 1.5);  // across the 1-rings
  return s;
}

FeatureParams feature(FeatureClass c) {
  FeatureParams p;
  p.feature_class = c;
  p.section.points = {{-0.3, 0, 0}, {-0.1, 0, 0.3}, {0.1, 0, 0.3}, {0.3, 0, 0}};
  p.crease_sharpness = 2.0;
  return p;
}

std::vector<DirectrixParams> three_paths() {
  std::vector<DirectrixParams> paths(3);
  for (int m = 0; m < 3; ++m)
    for (int j = 2; j <= 5; ++j) paths[m].vertices.push_back(at(2 + 6 * m, j));  // columns 2, 8, 14
  return paths;
}

void expect_same_mesh(const mesh::ControlMesh& a, const mesh::ControlMesh& b) {
  const mesh::MeshData x = a.to_mesh_data(), y = b.to_mesh_data();
  ASSERT_EQ(x.positions.size(), y.positions.size());
  EXPECT_EQ(std::memcmp(x.positions.data(), y.positions.data(), x.positions.size() * sizeof(double)), 0);
  EXPECT_EQ(x.face_sizes, y.face_sizes);
  EXPECT_EQ(x.face_vertices, y.face_vertices);
  ASSERT_EQ(x.creases.size(), y.creases.size());
  for (std::size_t i = 0; i < x.creases.size(); ++i) {
    EXPECT_EQ(x.creases[i].v0, y.creases[i].v0);
    EXPECT_EQ(x.creases[i].v1, y.creases[i].v1);
    EXPECT_EQ(x.creases[i].sharpness, y.creases[i].sharpness);
  }
  for (std::size_t v = 0; v < a.vertex_count(); ++v) {
    std::vector<int32_t> fa = a.vertex_faces(static_cast<int32_t>(v)), fb = b.vertex_faces(static_cast<int32_t>(v));
    EXPECT_EQ(fa, fb) << "faces of vertex " << v;
  }
}

TEST(SweepPatternCommit, TheMembersInOneEditGiveWhatTheyGiveInTurn) {
  for (FeatureClass c : {FeatureClass::rib, FeatureClass::groove, FeatureClass::bump, FeatureClass::cavity}) {
    SCOPED_TRACE(static_cast<int>(c));
    subdiv::Surface at_once = creased_grid(), in_turn = creased_grid();
    const PatternResult pattern = insert_pattern(at_once, feature(c), three_paths());
    ASSERT_TRUE(pattern.diagnostics.empty()) << pattern.diagnostics.front().message;
    ASSERT_EQ(pattern.insertions.size(), 3u);
    for (std::size_t m = 0; m < 3; ++m) {
      FeatureParams member = feature(c);
      member.directrix = three_paths()[m];
      const InsertionResult one = insert_feature(in_turn, member);
      ASSERT_TRUE(one.diagnostics.empty());
      const mesh::TopologyEdit& got = pattern.insertions[m].edit;
      EXPECT_EQ(got.vertices_before, one.edit.vertices_before);
      EXPECT_EQ(got.vertices_after, one.edit.vertices_after);
      EXPECT_EQ(got.faces_after, one.edit.faces_after);
      EXPECT_EQ(got.removed_vertices, one.edit.removed_vertices);
      EXPECT_EQ(got.removed_faces, one.edit.removed_faces);
      EXPECT_EQ(got.added_vertices, one.edit.added_vertices);
      EXPECT_EQ(got.added_faces, one.edit.added_faces);
      EXPECT_EQ(got.moved_vertices, one.edit.moved_vertices);
      EXPECT_EQ(pattern.insertions[m].influence_faces, one.influence_faces);
      EXPECT_EQ(pattern.insertions[m].directrix, one.directrix);
    }
    expect_same_mesh(at_once.control_mesh(), in_turn.control_mesh());
  }
}

}  // namespace
}  // namespace linea::sweep
