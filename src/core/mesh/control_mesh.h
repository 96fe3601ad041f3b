// The editable control mesh of a surface: an OpenMesh half-edge mesh with crease sharpness.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <cstdint>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::mesh {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
};
using HalfedgeMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

// Topological summary of a control mesh (what `linea info` prints).
struct TopologySummary {
  std::size_t vertices = 0, faces = 0, edges = 0;
  std::size_t boundary_edges = 0, boundary_loops = 0, components = 0;
  int32_t euler_characteristic = 0;
  int32_t genus = -1;  // -1 when not connected
  std::size_t crease_edges = 0, corner_vertices = 0;
  std::size_t extraordinary_vertices = 0, non_quad_faces = 0;
};

// Vertex and face indices are those of the MeshData it was built from; the
// face loops start at the same vertex. Sharpness lives on edges/vertices so
// that it follows the topology through local edits.
class ControlMesh {
 public:
  // Validates (check_mesh_data) and builds; throws linea::Error.
  explicit ControlMesh(const MeshData& data);
  ControlMesh(const ControlMesh& other);
  ControlMesh& operator=(const ControlMesh& other);

  MeshData to_mesh_data() const;  // creases, corners, holes included
  const HalfedgeMesh& halfedge_mesh() const { return mesh_; }

  std::size_t vertex_count() const { return mesh_.n_vertices(); }
  std::size_t face_count() const { return mesh_.n_faces(); }
  void copy_positions(std::vector<double>& out) const;
  void copy_faces(std::vector<int32_t>& sizes, std::vector<int32_t>& vertices) const;
  void copy_creases(std::vector<CreaseEdge>& creases) const;
  void copy_corners(std::vector<CornerVertex>& corners) const;
  std::vector<int32_t> holes() const;

  // Throws Error(out_of_range / invalid_argument) naming the vertex or edge.
  double edge_sharpness(int32_t v0, int32_t v1) const;
  void set_edge_sharpness(int32_t v0, int32_t v1, double sharpness);
  double vertex_sharpness(int32_t v) const;
  void set_vertex_sharpness(int32_t v, double sharpness);

  TopologySummary summary(Scheme scheme) const;

 private:
  void bind_properties();
  HalfedgeMesh::EdgeHandle edge_between(int32_t v0, int32_t v1) const;
  HalfedgeMesh::VertexHandle vertex_handle(int32_t v, const char* parameter) const;

  HalfedgeMesh mesh_;
  OpenMesh::EPropHandleT<double> edge_sharpness_;
  OpenMesh::VPropHandleT<double> vertex_sharpness_;
  OpenMesh::FPropHandleT<bool> hole_;
};

}  // namespace linea::mesh
