// Unit tests of reverting region edits in place: the control mesh given back bit for bit, refusals that change nothing.
#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "core/mesh/control_mesh.h"
#include "support/core_meshes.h"
#include "support/mesh_state.h"

namespace linea::mesh {
namespace {

using test::to_mesh_data;

// The exact state, every vertex's face list in its order included.
test::MeshState exact_state(const ControlMesh& mesh) { return test::state_of(mesh, false); }

// Replaces the faces around interior vertex v by one polygon through its
// link (the vertex goes): fewer vertices and faces, so kept ones move down.
RegionEdit merge_edit(const ControlMesh& mesh, int32_t v) {
  RegionEdit edit;
  edit.remove_vertices = {v};
  edit.remove_faces = mesh.vertex_faces(v);
  // The link, walked face to face: in each face, the vertices after v up to the one before it.
  std::vector<int32_t> link;
  int32_t f = mesh.vertex_faces(v).front();
  for (std::size_t guard = 0; guard < mesh.vertex_faces(v).size(); ++guard) {
    const auto& loop = mesh.face(f);
    const auto n = loop.size();
    const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), v) - loop.begin());
    for (std::size_t step = 1; step + 1 < n; ++step) link.push_back(loop[(k + step) % n]);
    f = mesh.face_of_directed_edge(v, loop[(k + n - 1) % n]);
  }
  edit.new_faces = {link};
  return edit;
}

// Splits interior vertex v of a quad grid into a small inner quad: more
// vertices and faces, so new ones fill the freed slots and then the end.
RegionEdit split_edit(const ControlMesh& mesh, int32_t v) {
  RegionEdit edit;
  edit.remove_vertices = {v};
  edit.remove_faces = mesh.vertex_faces(v);
  const auto count = static_cast<int32_t>(mesh.vertex_count());
  std::vector<int32_t> inner;
  for (std::size_t i = 0; i < edit.remove_faces.size(); ++i) {
    const auto& loop = mesh.face(edit.remove_faces[i]);
    Point3 c{0, 0, 0};
    for (int32_t w : loop)
      for (int d = 0; d < 3; ++d) c[d] += mesh.position(w)[d] / static_cast<double>(loop.size());
    Point3 p = mesh.position(v);
    for (int d = 0; d < 3; ++d) p[d] = 0.7 * p[d] + 0.3 * c[d];
    edit.new_vertices.push_back(p);
    inner.push_back(count + static_cast<int32_t>(i));
  }
  // Each old face keeps its loop with v replaced by its inner vertex; the
  // inner vertices of two faces sharing an edge at v are joined by a quad.
  for (std::size_t i = 0; i < edit.remove_faces.size(); ++i) {
    std::vector<int32_t> loop = mesh.face(edit.remove_faces[i]);
    const auto n = loop.size();
    const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), v) - loop.begin());
    loop[k] = inner[i];
    edit.new_faces.push_back(loop);
    const int32_t next = mesh.face(edit.remove_faces[i])[(k + 1) % n];
    const int32_t across = mesh.face_of_directed_edge(next, v);
    const auto j = static_cast<std::size_t>(
        std::find(edit.remove_faces.begin(), edit.remove_faces.end(), across) - edit.remove_faces.begin());
    edit.new_faces.push_back({inner[i], inner[j], next});
  }
  std::vector<int32_t> centre;  // the inner polygon, closing the triangles' inner edges
  int32_t f = edit.remove_faces.front();
  for (std::size_t guard = 0; guard < edit.remove_faces.size(); ++guard) {
    const auto i = static_cast<std::size_t>(std::find(edit.remove_faces.begin(), edit.remove_faces.end(), f) -
                                            edit.remove_faces.begin());
    centre.push_back(inner[i]);
    const auto& loop = mesh.face(f);
    const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), v) - loop.begin());
    f = mesh.face_of_directed_edge(v, loop[(k + loop.size() - 1) % loop.size()]);
  }
  edit.new_faces.push_back(centre);
  edit.new_creases.push_back({centre[0], centre[1], 1.5});
  return edit;
}

ControlMesh creased_grid() {
  ControlMesh mesh(to_mesh_data(test::grid(8, 8, test::bumpy_height)));
  mesh.set_edge_sharpness(30, 31, 2.0);
  mesh.set_edge_sharpness(40, 41, 1.0);
  mesh.set_edge_sharpness(79, 80, 3.0);
  mesh.set_vertex_sharpness(40, 2.5);
  mesh.set_vertex_sharpness(79, 1.0);
  return mesh;
}

TEST(RegionRevert, AMergeThatMovedVerticesAndCreasesDownIsGivenBackBitForBit) {
  ControlMesh mesh = creased_grid();
  EXPECT_GE(mesh.nearest_vertex({4.1, 4.2, 0.0}), 0);  // the grid exists, and must follow
  const test::MeshState before = exact_state(mesh);
  const MeshData before_data = mesh.to_mesh_data();
  RegionRestore restore;
  const TopologyEdit report = mesh.replace_region(merge_edit(mesh, 40), &restore);
  ASSERT_FALSE(report.moved_vertices.empty());
  ASSERT_FALSE(report.moved_faces.empty());
  EXPECT_EQ(restore.vertex_positions.size(), 1u);
  EXPECT_EQ(restore.vertex_sharpness, std::vector<double>{2.5});
  mesh.revert_region(report, restore);
  EXPECT_TRUE(exact_state(mesh) == before);
  EXPECT_EQ(mesh.edge_sharpness(40, 41), 1.0);
  EXPECT_EQ(mesh.edge_sharpness(79, 80), 3.0);  // a crease of a vertex that moved and came back
  const ControlMesh fresh(before_data);
  for (double x : {0.2, 3.9, 4.1, 6.6})
    for (double y : {0.4, 4.05, 7.7}) EXPECT_EQ(mesh.nearest_vertex({x, y, 0.1}), fresh.nearest_vertex({x, y, 0.1}));
}

TEST(RegionRevert, ASplitThatFilledFreedSlotsAndTheEndIsGivenBackBitForBit) {
  ControlMesh mesh = creased_grid();
  const test::MeshState before = exact_state(mesh);
  RegionRestore restore;
  const RegionEdit edit = split_edit(mesh, 40);
  const auto count = static_cast<int32_t>(mesh.vertex_count());
  const TopologyEdit report = mesh.replace_region(edit, &restore);
  ASSERT_TRUE(report.moved_vertices.empty());
  ASSERT_GT(report.vertices_after, report.vertices_before);
  const CreaseEdge& added = edit.new_creases.front();
  EXPECT_EQ(mesh.edge_sharpness(report.added_vertices[added.v0 - count], report.added_vertices[added.v1 - count]), 1.5);
  mesh.revert_region(report, restore);
  EXPECT_TRUE(exact_state(mesh) == before);
  EXPECT_EQ(mesh.vertex_sharpness(40), 2.5);
}

TEST(RegionRevert, EditsRevertedLastFirstGiveBackEveryEarlierState) {
  ControlMesh mesh(to_mesh_data(test::grid(20, 20, test::bumpy_height)));
  for (int32_t v = 2 * 21; v < 2 * 21 + 20; ++v) mesh.set_edge_sharpness(v, v + 1, 0.5 + 0.1 * (v % 7));
  for (int32_t v = 100; v < 400; v += 21) mesh.set_edge_sharpness(v, v + 21, 2.0);
  mesh.set_vertex_sharpness(200, 1.0);
  std::mt19937 random(7);
  std::vector<test::MeshState> states;
  std::vector<TopologyEdit> reports;
  std::vector<RegionRestore> restores;
  for (int step = 0; step < 24; ++step) {
    // An interior vertex of valence 4 whose faces are all quads (both edits expect them).
    int32_t v = -1;
    const auto offset = static_cast<std::size_t>(random());
    for (std::size_t tries = 0; tries < mesh.vertex_count() && v < 0; ++tries) {
      const auto candidate = static_cast<int32_t>((offset + tries) % mesh.vertex_count());
      if (mesh.is_boundary_vertex(candidate) || mesh.vertex_faces(candidate).size() != 4) continue;
      bool quads = true;
      for (int32_t f : mesh.vertex_faces(candidate)) quads = quads && mesh.face(f).size() == 4 && !mesh.is_hole(f);
      if (quads) v = candidate;
    }
    ASSERT_GE(v, 0);
    states.push_back(exact_state(mesh));
    restores.emplace_back();
    reports.push_back(mesh.replace_region(step % 3 == 2 ? merge_edit(mesh, v) : split_edit(mesh, v), &restores.back()));
  }
  for (std::size_t k = states.size(); k-- > 0;) {
    mesh.revert_region(reports[k], restores[k]);
    SCOPED_TRACE(k);
    EXPECT_TRUE(exact_state(mesh) == states[k]);
  }
}

TEST(RegionRevert, AReportThatDoesNotFitTheMeshIsRefusedAndChangesNothing) {
  ControlMesh mesh = creased_grid();
  RegionRestore restore;
  const TopologyEdit report = mesh.replace_region(split_edit(mesh, 40), &restore);
  const test::MeshState after = exact_state(mesh);
  TopologyEdit wrong = report;
  wrong.vertices_after += 1;
  try {
    mesh.revert_region(wrong, restore);
    FAIL() << "a report for another mesh was taken";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), Status::invalid_argument);
    EXPECT_NE(std::string(error.what()).find("report"), std::string::npos);
  }
  RegionRestore short_restore = restore;
  short_restore.face_loops.pop_back();
  try {
    mesh.revert_region(report, short_restore);
    FAIL() << "a restore without every removed face was taken";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), Status::invalid_argument);
    EXPECT_NE(std::string(error.what()).find("restore"), std::string::npos);
  }
  EXPECT_TRUE(exact_state(mesh) == after);
}

TEST(RegionRevert, TheInverseReportSwapsWhatWasAddedAndRemoved) {
  ControlMesh mesh = creased_grid();
  const TopologyEdit report = mesh.replace_region(merge_edit(mesh, 40));
  const TopologyEdit inverse = inverse_edit(report);
  EXPECT_EQ(inverse.vertices_before, report.vertices_after);
  EXPECT_EQ(inverse.faces_after, report.faces_before);
  EXPECT_EQ(inverse.added_vertices, report.removed_vertices);
  EXPECT_EQ(inverse.added_faces, report.removed_faces);
  ASSERT_EQ(inverse.moved_vertices.size(), report.moved_vertices.size());
  EXPECT_EQ(inverse.moved_vertices.front().first, report.moved_vertices.back().second);
  EXPECT_EQ(inverse.moved_vertices.front().second, report.moved_vertices.back().first);
}

}  // namespace
}  // namespace linea::mesh
