// Unit tests of the control mesh: validation of raw arrays, round trips, creases, topology summary.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/mesh/control_mesh.h"
#include "core/mesh/mesh_check.h"
#include "support/core_meshes.h"

namespace linea::mesh {
namespace {

using test::to_mesh_data;

// Expects check_mesh_data to throw `status` with a message containing `needle`.
void expect_rejected(const MeshData& data, Status status, const std::string& needle) {
  try {
    check_mesh_data(data);
    FAIL() << "accepted a mesh that should fail with: " << needle;
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), status) << error.what();
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

TEST(MeshCheck, AcceptsValidMeshes) {
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::cube())));
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::torus(8, 6))));
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::flat_grid(3, 2))));
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::mixed_polygons())));
}

TEST(MeshCheck, RejectsEmptyMesh) {
  expect_rejected(MeshData{}, Status::invalid_argument, "no vertices");
  MeshData no_faces = to_mesh_data(test::cube());
  no_faces.face_sizes.clear();
  no_faces.face_vertices.clear();
  expect_rejected(no_faces, Status::invalid_argument, "no faces");
}

TEST(MeshCheck, RejectsNonFiniteCoordinates) {
  MeshData data = to_mesh_data(test::cube());
  data.positions[3 * 5 + 1] = std::nan("");
  expect_rejected(data, Status::invalid_argument, "vertex 5");
  data.positions[3 * 5 + 1] = INFINITY;
  expect_rejected(data, Status::invalid_argument, "vertex 5");
}

TEST(MeshCheck, RejectsSmallFacesAndBadIndices) {
  MeshData data = to_mesh_data(test::flat_grid(2, 1));
  data.face_sizes = {4, 2};
  data.face_vertices = {0, 1, 4, 3, 1, 2};
  expect_rejected(data, Status::invalid_mesh, "face 1 has 2 vertices");

  data = to_mesh_data(test::flat_grid(2, 1));
  data.face_vertices[5] = 17;
  expect_rejected(data, Status::invalid_argument, "face 1 refers to vertex 17");
  data.face_vertices[5] = -1;
  expect_rejected(data, Status::invalid_argument, "vertex -1");

  data = to_mesh_data(test::flat_grid(2, 1));
  data.face_vertices[6] = data.face_vertices[4];
  expect_rejected(data, Status::invalid_mesh, "face 1 uses vertex");

  data = to_mesh_data(test::flat_grid(2, 1));
  data.face_vertices.pop_back();
  expect_rejected(data, Status::invalid_argument, "add up to 8");
}

TEST(MeshCheck, NamesNonManifoldEdge) {
  // Three quads hinged on the edge (0, 1).
  test::TestMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(1, 1, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(1, -1, 0);
  m.add_vertex(0, -1, 0);
  m.add_vertex(1, 0, 1);
  m.add_vertex(0, 0, 1);
  m.add_face({0, 1, 2, 3});
  m.add_face({1, 0, 5, 4});
  m.add_face({0, 1, 6, 7});
  expect_rejected(to_mesh_data(m), Status::invalid_mesh, "edge (0, 1) is non-manifold");
}

TEST(MeshCheck, NamesInconsistentOrientation) {
  test::TestMesh m = test::flat_grid(2, 1);
  // Flip the second quad: it now runs along edge (1, 4) in the same direction as the first.
  m.face_vertices = {0, 1, 4, 3, 1, 4, 5, 2};
  expect_rejected(to_mesh_data(m), Status::invalid_mesh, "same direction");
}

TEST(MeshCheck, NamesNonManifoldVertex) {
  // Two triangles touching at vertex 0 only (a bow tie).
  test::TestMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(1, 1, 0);
  m.add_vertex(-1, 0, 0);
  m.add_vertex(-1, -1, 0);
  m.add_face({0, 1, 2});
  m.add_face({0, 3, 4});
  expect_rejected(to_mesh_data(m), Status::invalid_mesh, "vertex 0 is non-manifold");
}

TEST(MeshCheck, ClosedFanAtVertexIsManifold) {
  // Every vertex of a torus has a closed fan; every vertex of a grid an open one.
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::torus(3, 3))));
  EXPECT_NO_THROW(check_mesh_data(to_mesh_data(test::flat_grid(1, 1))));
}

TEST(MeshCheck, RejectsBadCreasesCornersHoles) {
  MeshData data = to_mesh_data(test::cube());
  data.creases = {{0, 7, 2.0}};  // a diagonal, not an edge
  expect_rejected(data, Status::invalid_argument, "(0, 7) is not an edge");
  data.creases = {{0, 1, -1.0}};
  expect_rejected(data, Status::invalid_argument, "invalid sharpness");
  data.creases = {};
  data.corners = {{9, 1.0}};
  expect_rejected(data, Status::invalid_argument, "vertex 9 does not exist");
  data.corners = {{3, std::nan("")}};
  expect_rejected(data, Status::invalid_argument, "invalid sharpness");
  data.corners = {};
  data.holes = {6};
  expect_rejected(data, Status::invalid_argument, "face 6 does not exist");
}

TEST(ControlMesh, RoundTripKeepsIndicesAndLoops) {
  const MeshData in = to_mesh_data(test::mixed_polygons());
  const ControlMesh mesh(in);
  const MeshData out = mesh.to_mesh_data();
  EXPECT_EQ(out.positions, in.positions);
  EXPECT_EQ(out.face_sizes, in.face_sizes);
  EXPECT_EQ(out.face_vertices, in.face_vertices);
}

TEST(ControlMesh, CreasesAndCornersFollowEdges) {
  MeshData in = to_mesh_data(test::cube());
  in.creases = {{0, 1, 2.5}};
  in.corners = {{7, 4.0}};
  ControlMesh mesh(in);
  EXPECT_DOUBLE_EQ(mesh.edge_sharpness(0, 1), 2.5);
  EXPECT_DOUBLE_EQ(mesh.edge_sharpness(1, 0), 2.5);  // either direction names the edge
  EXPECT_DOUBLE_EQ(mesh.vertex_sharpness(7), 4.0);
  mesh.set_edge_sharpness(1, 3, 1.0);
  std::vector<CreaseEdge> creases;
  mesh.copy_creases(creases);
  EXPECT_EQ(creases.size(), 2u);
  mesh.set_edge_sharpness(0, 1, 0.0);
  mesh.copy_creases(creases);
  ASSERT_EQ(creases.size(), 1u);
  EXPECT_DOUBLE_EQ(creases[0].sharpness, 1.0);
  EXPECT_THROW(mesh.set_edge_sharpness(0, 7, 1.0), Error);
  EXPECT_THROW(mesh.set_vertex_sharpness(8, 1.0), Error);
  EXPECT_THROW(mesh.set_vertex_sharpness(2, -3.0), Error);
}

TEST(ControlMesh, CopyIsIndependent) {
  ControlMesh a(to_mesh_data(test::cube()));
  ControlMesh b(a);
  b.set_edge_sharpness(0, 1, 3.0);
  EXPECT_DOUBLE_EQ(a.edge_sharpness(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(b.edge_sharpness(0, 1), 3.0);
}

TEST(ControlMesh, SummaryOfClassicShapes) {
  const TopologySummary cube = ControlMesh(to_mesh_data(test::cube())).summary(Scheme::catmull_clark);
  EXPECT_EQ(cube.vertices, 8u);
  EXPECT_EQ(cube.edges, 12u);
  EXPECT_EQ(cube.faces, 6u);
  EXPECT_EQ(cube.euler_characteristic, 2);
  EXPECT_EQ(cube.genus, 0);
  EXPECT_EQ(cube.boundary_loops, 0u);
  EXPECT_EQ(cube.extraordinary_vertices, 8u);  // valence 3 everywhere

  const TopologySummary torus = ControlMesh(to_mesh_data(test::torus(8, 6))).summary(Scheme::catmull_clark);
  EXPECT_EQ(torus.euler_characteristic, 0);
  EXPECT_EQ(torus.genus, 1);
  EXPECT_EQ(torus.extraordinary_vertices, 0u);

  const TopologySummary grid = ControlMesh(to_mesh_data(test::flat_grid(4, 3))).summary(Scheme::catmull_clark);
  EXPECT_EQ(grid.boundary_loops, 1u);
  EXPECT_EQ(grid.boundary_edges, 14u);
  EXPECT_EQ(grid.euler_characteristic, 1);
  EXPECT_EQ(grid.genus, 0);
  EXPECT_EQ(grid.extraordinary_vertices, 0u);

  // Two disjoint cubes: two components, genus undefined.
  test::TestMesh two = test::cube();
  const test::TestMesh second = test::cube();
  for (std::size_t i = 0; i < second.positions.size(); ++i)
    two.positions.push_back(second.positions[i] + (i % 3 == 0 ? 5.0 : 0.0));
  for (int32_t s : second.face_sizes) two.face_sizes.push_back(s);
  for (int32_t v : second.face_vertices) two.face_vertices.push_back(v + 8);
  const TopologySummary pair = ControlMesh(to_mesh_data(two)).summary(Scheme::catmull_clark);
  EXPECT_EQ(pair.components, 2u);
  EXPECT_EQ(pair.euler_characteristic, 4);
  EXPECT_EQ(pair.genus, -1);

  const TopologySummary mixed = ControlMesh(to_mesh_data(test::mixed_polygons())).summary(Scheme::catmull_clark);
  EXPECT_EQ(mixed.non_quad_faces, 2u);
}

}  // namespace
}  // namespace linea::mesh
