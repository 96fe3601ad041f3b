// Unit tests of local edits of the control mesh: compact indices, reports, refusals that change nothing.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/mesh/control_mesh.h"
#include "support/core_meshes.h"

namespace linea::mesh {
namespace {

using test::to_mesh_data;

// Replaces the four quads around the centre vertex of a 4x4 grid by one octagon.
RegionEdit octagon_edit(const ControlMesh& mesh) {
  RegionEdit edit;
  edit.remove_vertices = {12};
  edit.remove_faces = mesh.vertex_faces(12);
  edit.new_faces = {{6, 7, 8, 13, 18, 17, 16, 11}};
  return edit;
}

bool same_mesh(const MeshData& a, const MeshData& b) {
  return a.positions == b.positions && a.face_sizes == b.face_sizes && a.face_vertices == b.face_vertices &&
         a.creases.size() == b.creases.size() && a.corners.size() == b.corners.size();
}

TEST(RegionEdit, RemovesAVertexAndKeepsIndicesCompact) {
  ControlMesh mesh(to_mesh_data(test::grid(4, 4, test::bumpy_height)));
  mesh.set_edge_sharpness(23, 24, 2.0);
  const MeshData before = mesh.to_mesh_data();
  const TopologyEdit report = mesh.replace_region(octagon_edit(mesh));

  EXPECT_EQ(report.vertices_before, 25u);
  EXPECT_EQ(report.vertices_after, 24u);
  EXPECT_EQ(report.faces_before, 16u);
  EXPECT_EQ(report.faces_after, 13u);
  EXPECT_EQ(report.removed_vertices, std::vector<int32_t>{12});
  ASSERT_EQ(report.moved_vertices.size(), 1u);  // the last vertex fills the freed slot
  EXPECT_EQ(report.moved_vertices[0], std::make_pair(24, 12));
  EXPECT_EQ(report.added_faces.size(), 1u);
  EXPECT_EQ(report.moved_faces.size(), 3u);  // faces 13..15 fill the slots still open

  // Every kept vertex is where it was, bit for bit, under its mapped index.
  for (int32_t v = 0; v < 24; ++v) {
    const int32_t old = v == 12 ? 24 : v;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.position(v)[c], before.positions[3 * old + c]);
  }
  EXPECT_EQ(mesh.edge_sharpness(23, 12), 2.0);  // the crease followed its vertex
  const TopologySummary s = mesh.summary(Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_EQ(s.non_quad_faces, 1u);
  // The result is a valid mesh in its own right.
  EXPECT_NO_THROW(ControlMesh copy(mesh.to_mesh_data()));
}

TEST(RegionEdit, AddsVerticesIntoFreedSlotsFirst) {
  ControlMesh mesh(to_mesh_data(test::flat_grid(2, 2)));
  // Split the centre vertex 4 of a 2x2 grid: its four quads get a small inner quad.
  RegionEdit edit;
  edit.remove_vertices = {4};
  edit.remove_faces = mesh.vertex_faces(4);
  edit.new_vertices = {{0.9, 0.9, 0}, {1.1, 0.9, 0}, {1.1, 1.1, 0}, {0.9, 1.1, 0}};
  const int32_t a = 9, b = 10, c = 11, d = 12;  // indices of the new vertices in the edit
  edit.new_faces = {{0, 1, b, a}, {1, 2, 5, b}, {b, 5, 8, c}, {c, 8, 7, d},
                    {3, a, d, 7, 6}, {0, a, 3}, {a, b, c, d}};
  const TopologyEdit report = mesh.replace_region(edit);
  EXPECT_EQ(report.added_vertices.front(), 4);  // the freed slot is reused
  EXPECT_EQ(report.vertices_after, 12u);
  EXPECT_TRUE(report.moved_vertices.empty());
  const TopologySummary s = mesh.summary(Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.faces, 7u);  // all four quads were replaced
  EXPECT_EQ(s.boundary_edges, 8u);
  EXPECT_EQ(mesh.position(4)[0], 0.9);
  EXPECT_NO_THROW(ControlMesh copy(mesh.to_mesh_data()));
}

TEST(RegionEdit, RefusedEditsChangeNothing) {
  ControlMesh mesh(to_mesh_data(test::grid(4, 4, test::bumpy_height)));
  const MeshData before = mesh.to_mesh_data();

  RegionEdit flipped = octagon_edit(mesh);
  std::reverse(flipped.new_faces[0].begin(), flipped.new_faces[0].end());
  EXPECT_THROW(mesh.replace_region(flipped), Error);

  RegionEdit still_used = octagon_edit(mesh);
  still_used.remove_faces.pop_back();
  EXPECT_THROW(mesh.replace_region(still_used), Error);

  RegionEdit dangling = octagon_edit(mesh);
  dangling.new_faces[0][0] = 12;  // the removed vertex
  EXPECT_THROW(mesh.replace_region(dangling), Error);

  RegionEdit bad_index = octagon_edit(mesh);
  bad_index.new_faces[0][1] = 99;
  EXPECT_THROW(mesh.replace_region(bad_index), Error);

  RegionEdit twice = octagon_edit(mesh);
  twice.remove_faces.push_back(twice.remove_faces.front());
  EXPECT_THROW(mesh.replace_region(twice), Error);

  RegionEdit not_finite = octagon_edit(mesh);
  not_finite.new_vertices = {{NAN, 0, 0}};
  EXPECT_THROW(mesh.replace_region(not_finite), Error);

  RegionEdit loose_crease = octagon_edit(mesh);
  loose_crease.new_creases = {{6, 8, 2.0}};  // across the octagon, not along it
  try {
    mesh.replace_region(loose_crease);
    ADD_FAILURE() << "a crease on no edge of a new face was taken";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), Status::invalid_argument);
    EXPECT_NE(std::string(error.what()).find("new_creases"), std::string::npos);
  }

  EXPECT_TRUE(same_mesh(mesh.to_mesh_data(), before));
}

TEST(RegionEdit, ReplacingFacesByThemselvesKeepsTheSurface) {
  ControlMesh mesh(to_mesh_data(test::torus(6, 5)));
  RegionEdit edit;
  edit.remove_faces = {3, 10, 11};
  for (int32_t f : edit.remove_faces) edit.new_faces.push_back(mesh.face(f));
  mesh.replace_region(edit);
  const TopologySummary s = mesh.summary(Scheme::catmull_clark);
  EXPECT_EQ(s.faces, 30u);
  EXPECT_EQ(s.genus, 1);
  EXPECT_NO_THROW(ControlMesh copy(mesh.to_mesh_data()));
}

}  // namespace
}  // namespace linea::mesh
