// The editable control mesh: built from validated arrays into OpenMesh, read back as arrays.
#include "core/mesh/control_mesh.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/mesh/mesh_check.h"

namespace linea::mesh {
namespace {

constexpr const char* edge_sharpness_name = "linea:edge_sharpness";
constexpr const char* vertex_sharpness_name = "linea:vertex_sharpness";
constexpr const char* hole_name = "linea:hole";

std::string edge_name(int32_t v0, int32_t v1) {
  return "(" + std::to_string(v0) + ", " + std::to_string(v1) + ")";
}

void check_sharpness(double sharpness, const char* parameter) {
  if (!std::isfinite(sharpness) || sharpness < 0.0) {
    throw Error(Status::invalid_argument,
                std::string(parameter) + ": sharpness must be a finite value >= 0");
  }
}

}  // namespace

ControlMesh::ControlMesh(const MeshData& data) {
  check_mesh_data(data);
  mesh_.add_property(edge_sharpness_, edge_sharpness_name);
  mesh_.add_property(vertex_sharpness_, vertex_sharpness_name);
  mesh_.add_property(hole_, hole_name);
  const std::size_t vertex_count = data.vertex_count();
  mesh_.reserve(vertex_count, data.face_vertices.size() / 2 + vertex_count, data.face_count());
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const double* p = &data.positions[3 * v];
    const auto vh = mesh_.add_vertex(HalfedgeMesh::Point(p[0], p[1], p[2]));
    mesh_.property(vertex_sharpness_, vh) = 0.0;
  }
  std::vector<HalfedgeMesh::VertexHandle> loop;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < data.face_count(); ++f) {
    loop.clear();
    for (int32_t k = 0; k < data.face_sizes[f]; ++k)
      loop.push_back(mesh_.vertex_handle(static_cast<unsigned>(data.face_vertices[offset + k])));
    offset += static_cast<std::size_t>(data.face_sizes[f]);
    const auto fh = mesh_.add_face(loop);
    if (!fh.is_valid()) {
      throw Error(Status::invalid_mesh,
                  "face_vertices: face " + std::to_string(f) +
                      " cannot join its neighbours into a 2-manifold surface");
    }
    mesh_.property(hole_, fh) = false;
  }
  for (auto eh : mesh_.edges()) mesh_.property(edge_sharpness_, eh) = 0.0;
  for (const auto& crease : data.creases)
    mesh_.property(edge_sharpness_, edge_between(crease.v0, crease.v1)) = crease.sharpness;
  for (const auto& corner : data.corners)
    mesh_.property(vertex_sharpness_, mesh_.vertex_handle(corner.vertex)) = corner.sharpness;
  for (int32_t face : data.holes) mesh_.property(hole_, mesh_.face_handle(face)) = true;
}

ControlMesh::ControlMesh(const ControlMesh& other) : mesh_(other.mesh_) { bind_properties(); }

ControlMesh& ControlMesh::operator=(const ControlMesh& other) {
  if (this != &other) {
    mesh_ = other.mesh_;
    bind_properties();
  }
  return *this;
}

// OpenMesh copies properties with the mesh; the handles are found again by name.
void ControlMesh::bind_properties() {
  mesh_.get_property_handle(edge_sharpness_, edge_sharpness_name);
  mesh_.get_property_handle(vertex_sharpness_, vertex_sharpness_name);
  mesh_.get_property_handle(hole_, hole_name);
}

void ControlMesh::copy_positions(std::vector<double>& out) const {
  out.resize(3 * mesh_.n_vertices());
  for (auto vh : mesh_.all_vertices()) {
    const auto& p = mesh_.point(vh);
    const std::size_t i = 3 * static_cast<std::size_t>(vh.idx());
    out[i] = p[0];
    out[i + 1] = p[1];
    out[i + 2] = p[2];
  }
}

void ControlMesh::copy_faces(std::vector<int32_t>& sizes, std::vector<int32_t>& vertices) const {
  sizes.clear();
  vertices.clear();
  sizes.reserve(mesh_.n_faces());
  vertices.reserve(4 * mesh_.n_faces());
  for (auto fh : mesh_.all_faces()) {
    int32_t n = 0;
    for (auto vh : mesh_.fv_range(fh)) {
      vertices.push_back(vh.idx());
      ++n;
    }
    sizes.push_back(n);
  }
}

void ControlMesh::copy_creases(std::vector<CreaseEdge>& creases) const {
  creases.clear();
  for (auto eh : mesh_.all_edges()) {
    const double s = mesh_.property(edge_sharpness_, eh);
    if (s > 0.0) {
      const auto he = mesh_.halfedge_handle(eh, 0);
      creases.push_back({mesh_.from_vertex_handle(he).idx(), mesh_.to_vertex_handle(he).idx(), s});
    }
  }
}

void ControlMesh::copy_corners(std::vector<CornerVertex>& corners) const {
  corners.clear();
  for (auto vh : mesh_.all_vertices()) {
    const double s = mesh_.property(vertex_sharpness_, vh);
    if (s > 0.0) corners.push_back({vh.idx(), s});
  }
}

std::vector<int32_t> ControlMesh::holes() const {
  std::vector<int32_t> out;
  for (auto fh : mesh_.all_faces())
    if (mesh_.property(hole_, fh)) out.push_back(fh.idx());
  return out;
}

MeshData ControlMesh::to_mesh_data() const {
  MeshData data;
  copy_positions(data.positions);
  copy_faces(data.face_sizes, data.face_vertices);
  copy_creases(data.creases);
  copy_corners(data.corners);
  data.holes = holes();
  return data;
}

HalfedgeMesh::VertexHandle ControlMesh::vertex_handle(int32_t v, const char* parameter) const {
  if (v < 0 || static_cast<std::size_t>(v) >= mesh_.n_vertices()) {
    throw Error(Status::out_of_range, std::string(parameter) + ": vertex " + std::to_string(v) +
                                          " does not exist (the mesh has " +
                                          std::to_string(mesh_.n_vertices()) + " vertices)");
  }
  return mesh_.vertex_handle(static_cast<unsigned>(v));
}

HalfedgeMesh::EdgeHandle ControlMesh::edge_between(int32_t v0, int32_t v1) const {
  const auto a = vertex_handle(v0, "v0");
  const auto b = vertex_handle(v1, "v1");
  const auto he = mesh_.find_halfedge(a, b);
  if (!he.is_valid()) {
    throw Error(Status::invalid_argument,
                "v0, v1: " + edge_name(v0, v1) + " is not an edge of the control mesh");
  }
  return mesh_.edge_handle(he);
}

double ControlMesh::edge_sharpness(int32_t v0, int32_t v1) const {
  return mesh_.property(edge_sharpness_, edge_between(v0, v1));
}

void ControlMesh::set_edge_sharpness(int32_t v0, int32_t v1, double sharpness) {
  check_sharpness(sharpness, "sharpness");
  const auto eh = edge_between(v0, v1);
  mesh_.property(edge_sharpness_, eh) = sharpness;
}

double ControlMesh::vertex_sharpness(int32_t v) const {
  return mesh_.property(vertex_sharpness_, vertex_handle(v, "v"));
}

void ControlMesh::set_vertex_sharpness(int32_t v, double sharpness) {
  check_sharpness(sharpness, "sharpness");
  const auto vh = vertex_handle(v, "v");
  mesh_.property(vertex_sharpness_, vh) = sharpness;
}

TopologySummary ControlMesh::summary(Scheme scheme) const {
  TopologySummary s;
  s.vertices = mesh_.n_vertices();
  s.faces = mesh_.n_faces();
  s.edges = mesh_.n_edges();
  std::size_t used_vertices = 0;
  const unsigned regular_interior = scheme == Scheme::loop ? 6 : 4;
  const unsigned regular_boundary = scheme == Scheme::loop ? 4 : 3;
  for (auto vh : mesh_.all_vertices()) {
    if (mesh_.is_isolated(vh)) continue;
    ++used_vertices;
    const unsigned valence = mesh_.valence(vh);
    const bool boundary = mesh_.is_boundary(vh);
    // A boundary vertex of valence 2 is a regular corner under edge-and-corner rules.
    const bool regular = boundary ? (valence == regular_boundary || valence == 2)
                                  : valence == regular_interior;
    if (!regular) ++s.extraordinary_vertices;
    if (mesh_.property(vertex_sharpness_, vh) > 0.0) ++s.corner_vertices;
  }
  for (auto eh : mesh_.all_edges()) {
    if (mesh_.is_boundary(eh)) ++s.boundary_edges;
    if (mesh_.property(edge_sharpness_, eh) > 0.0) ++s.crease_edges;
  }
  for (auto fh : mesh_.all_faces())
    if (mesh_.valence(fh) != 4) ++s.non_quad_faces;

  // Boundary loops: follow next_halfedge along boundary halfedges.
  std::vector<bool> seen(mesh_.n_halfedges(), false);
  for (auto he : mesh_.all_halfedges()) {
    if (!mesh_.is_boundary(he) || seen[he.idx()]) continue;
    ++s.boundary_loops;
    for (auto h = he; !seen[h.idx()]; h = mesh_.next_halfedge_handle(h)) seen[h.idx()] = true;
  }
  // Components by faces: flood fill across edges.
  std::vector<bool> reached(mesh_.n_faces(), false);
  std::vector<HalfedgeMesh::FaceHandle> stack;
  for (auto start : mesh_.all_faces()) {
    if (reached[start.idx()]) continue;
    ++s.components;
    reached[start.idx()] = true;
    stack.push_back(start);
    while (!stack.empty()) {
      const auto fh = stack.back();
      stack.pop_back();
      for (auto neighbour : mesh_.ff_range(fh)) {
        if (!reached[neighbour.idx()]) {
          reached[neighbour.idx()] = true;
          stack.push_back(neighbour);
        }
      }
    }
  }
  s.euler_characteristic =
      static_cast<int32_t>(used_vertices) - static_cast<int32_t>(s.edges) + static_cast<int32_t>(s.faces);
  if (s.components == 1)
    s.genus = (2 - s.euler_characteristic - static_cast<int32_t>(s.boundary_loops)) / 2;
  return s;
}

}  // namespace linea::mesh
