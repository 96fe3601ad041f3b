// The editable control mesh: validated arrays kept as compact face loops with adjacency.
#include "core/mesh/control_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_set>

#include "core/error.h"
#include "core/mesh/mesh_check.h"

namespace linea::mesh {
namespace {

std::string edge_name(int32_t v0, int32_t v1) {
  return "(" + std::to_string(v0) + ", " + std::to_string(v1) + ")";
}

void check_sharpness(double sharpness, const char* parameter) {
  if (!std::isfinite(sharpness) || sharpness < 0.0) {
    throw Error(Status::invalid_argument,
                std::string(parameter) + ": sharpness must be a finite value >= 0");
  }
}

// Position of v in a face loop, or -1.
int32_t corner_of(const std::vector<int32_t>& loop, int32_t v) {
  const auto it = std::find(loop.begin(), loop.end(), v);
  return it == loop.end() ? -1 : static_cast<int32_t>(it - loop.begin());
}

// Union-find over vertices, for connected components.
int32_t find_root(std::vector<int32_t>& parent, int32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

ControlMesh::ControlMesh(const MeshData& data) {
  check_mesh_data(data);
  const std::size_t vertex_count = data.vertex_count();
  // Headroom for the features to come: a vector that must grow copies the
  // whole mesh, which would make one insertion cost O(mesh) now and then.
  const auto headroom = [](std::size_t n) { return n + n / 8 + 64; };
  positions_.reserve(headroom(vertex_count));
  vertex_faces_.reserve(headroom(vertex_count));
  vertex_sharpness_.reserve(headroom(vertex_count));
  faces_.reserve(headroom(data.face_count()));
  hole_.reserve(headroom(data.face_count()));
  positions_.resize(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v)
    positions_[v] = {data.positions[3 * v], data.positions[3 * v + 1], data.positions[3 * v + 2]};
  faces_.resize(data.face_count());
  vertex_faces_.resize(vertex_count);
  std::size_t offset = 0;
  for (std::size_t f = 0; f < data.face_count(); ++f) {
    const auto n = static_cast<std::size_t>(data.face_sizes[f]);
    faces_[f].assign(data.face_vertices.begin() + offset, data.face_vertices.begin() + offset + n);
    for (int32_t v : faces_[f]) vertex_faces_[v].push_back(static_cast<int32_t>(f));
    offset += n;
  }
  face_vertex_count_ = offset;
  hole_.assign(data.face_count(), 0);
  for (int32_t f : data.holes) hole_[f] = 1;
  vertex_sharpness_.assign(vertex_count, 0.0);
  for (const auto& corner : data.corners) vertex_sharpness_[corner.vertex] = corner.sharpness;
  for (const auto& crease : data.creases) {
    if (crease.sharpness > 0.0) edge_sharpness_[undirected_edge_key(crease.v0, crease.v1)] = crease.sharpness;
  }
}

EdgeFaces ControlMesh::edge_faces(int32_t a, int32_t b) const {
  EdgeFaces result;
  if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= positions_.size() ||
      static_cast<std::size_t>(b) >= positions_.size())
    return result;
  for (int32_t f : vertex_faces(a)) {
    const auto& loop = face(f);
    const auto n = static_cast<int32_t>(loop.size());
    const int32_t k = corner_of(loop, a);
    if (loop[(k + 1) % n] == b || loop[(k + n - 1) % n] == b) {
      if (result.count < 2) result.faces[result.count] = f;
      ++result.count;
    }
  }
  return result;
}

int32_t ControlMesh::face_of_directed_edge(int32_t a, int32_t b) const {
  if (a < 0 || static_cast<std::size_t>(a) >= positions_.size()) return -1;
  for (int32_t f : vertex_faces(a)) {
    const auto& loop = face(f);
    const int32_t k = corner_of(loop, a);
    if (loop[(k + 1) % loop.size()] == b) return f;
  }
  return -1;
}

std::vector<int32_t> ControlMesh::neighbours(int32_t v) const {
  std::vector<int32_t> out;
  for (int32_t f : vertex_faces(v)) {
    const auto& loop = face(f);
    const auto n = static_cast<int32_t>(loop.size());
    const int32_t k = corner_of(loop, v);
    for (int32_t w : {loop[(k + 1) % n], loop[(k + n - 1) % n]})
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

bool ControlMesh::is_boundary_vertex(int32_t v) const {
  // v is on the boundary when one of its edges has a single face.
  for (int32_t f : vertex_faces(v)) {
    const auto& loop = face(f);
    const auto n = static_cast<int32_t>(loop.size());
    const int32_t k = corner_of(loop, v);
    if (is_boundary_edge(v, loop[(k + 1) % n])) return true;
  }
  return false;
}

std::size_t ControlMesh::valence(int32_t v) const {
  // A manifold fan of k faces has k edges when closed and k + 1 when open.
  const std::size_t faces = vertex_faces(v).size();
  return faces == 0 ? 0 : faces + (is_boundary_vertex(v) ? 1 : 0);
}

int32_t ControlMesh::nearest_vertex(const Point3& p) const {
  auto isolated = [this](int32_t v) { return vertex_faces_[static_cast<std::size_t>(v)].empty(); };
  const int32_t found = grid_.get(positions_).nearest(p, positions_, isolated);
  if (found != -2) return found;
  // The walk the grid stands in for: far queries and coordinates out of the
  // grid's range.
  int32_t best = -1;
  double best_squared = INFINITY;
  for (int32_t v = 0; v < static_cast<int32_t>(positions_.size()); ++v) {
    const Point3& q = positions_[static_cast<std::size_t>(v)];
    const double x = q[0] - p[0], y = q[1] - p[1], z = q[2] - p[2];
    const double squared = x * x + y * y + z * z;
    if (squared < best_squared && !isolated(v)) {
      best_squared = squared;
      best = v;
    }
  }
  return best;
}

void ControlMesh::copy_positions(std::vector<double>& out) const {
  out.resize(3 * positions_.size());
  for (std::size_t v = 0; v < positions_.size(); ++v)
    std::copy(positions_[v].begin(), positions_[v].end(), out.begin() + 3 * v);
}

void ControlMesh::copy_faces(std::vector<int32_t>& sizes, std::vector<int32_t>& vertices) const {
  sizes.resize(faces_.size());
  vertices.clear();
  vertices.reserve(face_vertex_count_);
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    sizes[f] = static_cast<int32_t>(faces_[f].size());
    vertices.insert(vertices.end(), faces_[f].begin(), faces_[f].end());
  }
}

// Creases are listed in a deterministic order (by vertex pair), whatever the map's order.
void ControlMesh::copy_creases(std::vector<CreaseEdge>& creases) const {
  creases.clear();
  creases.reserve(edge_sharpness_.size());
  for (const auto& [key, sharpness] : edge_sharpness_)
    creases.push_back({static_cast<int32_t>(key >> 32), static_cast<int32_t>(key & 0xffffffffu), sharpness});
  std::sort(creases.begin(), creases.end(), [](const CreaseEdge& x, const CreaseEdge& y) {
    return x.v0 < y.v0 || (x.v0 == y.v0 && x.v1 < y.v1);
  });
}

void ControlMesh::copy_corners(std::vector<CornerVertex>& corners) const {
  corners.clear();
  for (std::size_t v = 0; v < vertex_sharpness_.size(); ++v)
    if (vertex_sharpness_[v] > 0.0) corners.push_back({static_cast<int32_t>(v), vertex_sharpness_[v]});
}

std::vector<int32_t> ControlMesh::holes() const {
  std::vector<int32_t> out;
  for (std::size_t f = 0; f < hole_.size(); ++f)
    if (hole_[f]) out.push_back(static_cast<int32_t>(f));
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

void ControlMesh::check_vertex(int32_t v, const char* parameter) const {
  if (v < 0 || static_cast<std::size_t>(v) >= positions_.size()) {
    throw Error(Status::out_of_range, std::string(parameter) + ": vertex " + std::to_string(v) +
                                          " does not exist (the mesh has " +
                                          std::to_string(positions_.size()) + " vertices)");
  }
}

void ControlMesh::check_edge(int32_t v0, int32_t v1) const {
  check_vertex(v0, "v0");
  check_vertex(v1, "v1");
  if (!has_edge(v0, v1)) {
    throw Error(Status::invalid_argument,
                "v0, v1: " + edge_name(v0, v1) + " is not an edge of the control mesh");
  }
}

double ControlMesh::edge_sharpness(int32_t v0, int32_t v1) const {
  check_edge(v0, v1);
  const auto it = edge_sharpness_.find(undirected_edge_key(v0, v1));
  return it == edge_sharpness_.end() ? 0.0 : it->second;
}

void ControlMesh::set_edge_sharpness(int32_t v0, int32_t v1, double sharpness) {
  check_sharpness(sharpness, "sharpness");
  check_edge(v0, v1);
  if (sharpness > 0.0) {
    edge_sharpness_[undirected_edge_key(v0, v1)] = sharpness;
  } else {
    edge_sharpness_.erase(undirected_edge_key(v0, v1));
  }
}

double ControlMesh::vertex_sharpness(int32_t v) const {
  check_vertex(v, "v");
  return vertex_sharpness_[v];
}

void ControlMesh::set_vertex_sharpness(int32_t v, double sharpness) {
  check_sharpness(sharpness, "sharpness");
  check_vertex(v, "v");
  vertex_sharpness_[v] = sharpness;
}

MeshData ControlMesh::extract_faces(const std::vector<int32_t>& faces,
                                   std::vector<int32_t>& global_vertices) const {
  MeshData data;
  std::unordered_map<int32_t, int32_t> local;
  const std::unordered_set<int32_t> chosen(faces.begin(), faces.end());
  global_vertices.clear();
  for (int32_t f : faces) {
    const auto& loop = face(f);
    data.face_sizes.push_back(static_cast<int32_t>(loop.size()));
    for (int32_t v : loop) {
      const auto [it, inserted] = local.emplace(v, static_cast<int32_t>(global_vertices.size()));
      if (inserted) {
        global_vertices.push_back(v);
        data.positions.insert(data.positions.end(), position(v).begin(), position(v).end());
        if (vertex_sharpness_[v] > 0.0) data.corners.push_back({it->second, vertex_sharpness_[v]});
      }
      data.face_vertices.push_back(it->second);
    }
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
      const auto sharp = edge_sharpness_.find(undirected_edge_key(a, b));
      // Each edge once: from the face that runs a -> b with a < b, or from its only chosen face.
      if (sharp != edge_sharpness_.end() && (a < b || !chosen.count(face_of_directed_edge(b, a))))
        data.creases.push_back({local[a], local[b], sharp->second});
    }
    if (hole_[f]) data.holes.push_back(static_cast<int32_t>(data.face_sizes.size()) - 1);
  }
  return data;
}

TopologySummary ControlMesh::summary(Scheme scheme) const {
  TopologySummary s;
  s.vertices = positions_.size();
  s.faces = faces_.size();
  s.crease_edges = edge_sharpness_.size();
  // Edges: each interior edge is seen twice (once per direction), a boundary
  // edge once; boundary edges also give each boundary vertex its successor.
  std::unordered_map<int32_t, int32_t> boundary_next;
  for (const auto& loop : faces_) {
    if (loop.size() != 4) ++s.non_quad_faces;
    const auto n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const int32_t a = loop[k], b = loop[(k + 1) % n];
      if (is_boundary_edge(a, b)) {
        ++s.edges;
        ++s.boundary_edges;
        boundary_next[a] = b;
      } else if (a < b) {
        ++s.edges;
      }
    }
  }
  std::unordered_map<int32_t, bool> walked;
  for (const auto& [start, next] : boundary_next) {
    if (walked[start]) continue;
    ++s.boundary_loops;
    for (int32_t v = start; !walked[v]; v = boundary_next[v]) walked[v] = true;
  }
  const std::size_t regular_interior = scheme == Scheme::loop ? 6 : 4;
  const std::size_t regular_boundary = scheme == Scheme::loop ? 4 : 3;
  std::size_t used_vertices = 0;
  std::vector<int32_t> parent(positions_.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t v = 0; v < positions_.size(); ++v) {
    if (vertex_faces_[v].empty()) continue;
    ++used_vertices;
    const bool boundary = boundary_next.count(static_cast<int32_t>(v)) > 0;
    const std::size_t valence = vertex_faces_[v].size() + (boundary ? 1 : 0);
    // A boundary vertex of valence 2 is a regular corner under edge-and-corner rules.
    const bool regular = boundary ? (valence == regular_boundary || valence == 2)
                                  : valence == regular_interior;
    if (!regular) ++s.extraordinary_vertices;
    if (vertex_sharpness_[v] > 0.0) ++s.corner_vertices;
  }
  // Manifold vertices join their faces across edges, so joining the vertices
  // of every face gives the components of the face graph.
  for (const auto& loop : faces_)
    for (std::size_t k = 1; k < loop.size(); ++k)
      parent[find_root(parent, loop[k])] = find_root(parent, loop[0]);
  for (std::size_t v = 0; v < positions_.size(); ++v)
    if (!vertex_faces_[v].empty() && find_root(parent, static_cast<int32_t>(v)) == static_cast<int32_t>(v))
      ++s.components;
  s.euler_characteristic = static_cast<int32_t>(used_vertices) - static_cast<int32_t>(s.edges) +
                           static_cast<int32_t>(s.faces);
  if (s.components == 1)
    s.genus = (2 - s.euler_characteristic - static_cast<int32_t>(s.boundary_loops)) / 2;
  return s;
}

}  // namespace linea::mesh
