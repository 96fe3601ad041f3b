// Validation of raw mesh arrays: every rule a 2-manifold control mesh must obey.
#include "core/mesh/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh/edge_table.h"

namespace linea::mesh {
namespace {

[[noreturn]] void fail(Status status, const std::string& message) {
  throw Error(status, message);
}

void check_arrays(const MeshData& mesh) {
  if (mesh.positions.size() % 3 != 0)
    fail(Status::invalid_argument, "positions: the coordinate count is not a multiple of 3");
  if (mesh.vertex_count() == 0) fail(Status::invalid_argument, "positions: the mesh has no vertices");
  if (mesh.face_count() == 0) fail(Status::invalid_argument, "face_sizes: the mesh has no faces");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i])) {
      std::ostringstream msg;
      msg << "positions: vertex " << i / 3 << " has a non-finite coordinate ("
          << mesh.positions[i] << ")";
      fail(Status::invalid_argument, msg.str());
    }
  }
  std::size_t total = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    if (mesh.face_sizes[f] < 3) {
      fail(Status::invalid_mesh, "face_sizes: face " + std::to_string(f) + " has " +
                                     std::to_string(mesh.face_sizes[f]) +
                                     " vertices; a face needs at least 3");
    }
    total += static_cast<std::size_t>(mesh.face_sizes[f]);
  }
  if (total != mesh.face_vertices.size()) {
    fail(Status::invalid_argument, "face_vertices: the face sizes add up to " +
                                       std::to_string(total) + " indices but " +
                                       std::to_string(mesh.face_vertices.size()) +
                                       " were given");
  }
  const auto vertex_count = static_cast<int64_t>(mesh.vertex_count());
  std::size_t offset = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const int32_t n = mesh.face_sizes[f];
    for (int32_t k = 0; k < n; ++k) {
      const int32_t v = mesh.face_vertices[offset + k];
      if (v < 0 || v >= vertex_count) {
        fail(Status::invalid_argument, "face_vertices: face " + std::to_string(f) +
                                           " refers to vertex " + std::to_string(v) +
                                           ", outside 0.." + std::to_string(vertex_count - 1));
      }
      for (int32_t j = 0; j < k; ++j) {
        if (mesh.face_vertices[offset + j] == v) {
          fail(Status::invalid_mesh, "face_vertices: face " + std::to_string(f) +
                                         " uses vertex " + std::to_string(v) + " twice");
        }
      }
    }
    offset += static_cast<std::size_t>(n);
  }
}

void check_edges(const EdgeTable& edges) {
  for (const auto& problem : edges.problems()) {
    const std::string edge =
        "(" + std::to_string(problem.v0) + ", " + std::to_string(problem.v1) + ")";
    switch (problem.kind) {
      case EdgeTable::Problem::more_than_two_faces:
        fail(Status::invalid_mesh, "face_vertices: edge " + edge +
                                       " is non-manifold: it is shared by more than two faces");
      case EdgeTable::Problem::same_direction:
        fail(Status::invalid_mesh, "face_vertices: faces " + std::to_string(problem.face0) +
                                       " and " + std::to_string(problem.face1) +
                                       " traverse edge " + edge +
                                       " in the same direction (inconsistent orientation)");
    }
  }
}

// A vertex is manifold when its corners form a single fan: walking from one
// corner across shared edges must reach every corner of the vertex.
void check_vertex_fans(const MeshData& mesh, const EdgeTable& edges) {
  const std::size_t vertex_count = mesh.vertex_count();
  std::vector<int32_t> corner_count(vertex_count, 0);
  for (int32_t v : mesh.face_vertices) ++corner_count[v];
  std::vector<bool> walked(vertex_count, false);
  const FaceCorners corners(mesh.face_sizes, mesh.face_vertices);
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    for (int32_t k = 0; k < mesh.face_sizes[f]; ++k) {
      const int32_t v = corners.vertex(f, k);
      if (walked[v]) continue;
      walked[v] = true;
      int32_t count = 1;
      // Across the outgoing edge v->n the neighbour holds n->v; its corner
      // after n is v again. Stop at a boundary or back at the start face.
      bool closed = false;
      for (Corner c{f, k};;) {
        const auto across = edges.face_of(corners.vertex(c.face, c.index + 1), v);
        if (!across) break;
        if (across->face == f) { closed = true; break; }
        c = Corner{across->face, across->corner + 1};
        if (++count > corner_count[v]) break;
      }
      // An open fan is walked the other way too: across the incoming edge
      // p->v the neighbour holds v->p, whose corner is v itself.
      for (Corner c{f, k}; !closed;) {
        const auto across = edges.face_of(v, corners.vertex(c.face, c.index - 1));
        if (!across || across->face == f) break;
        c = Corner{across->face, across->corner};
        if (++count > corner_count[v]) break;
      }
      if (count != corner_count[v]) {
        fail(Status::invalid_mesh, "face_vertices: vertex " + std::to_string(v) +
                                       " is non-manifold: its faces form more than one fan");
      }
    }
  }
}

void check_tags(const MeshData& mesh, const EdgeTable& edges) {
  const auto vertex_count = static_cast<int64_t>(mesh.vertex_count());
  for (const auto& crease : mesh.creases) {
    const std::string edge =
        "(" + std::to_string(crease.v0) + ", " + std::to_string(crease.v1) + ")";
    if (!std::isfinite(crease.sharpness) || crease.sharpness < 0.0)
      fail(Status::invalid_argument, "creases: edge " + edge + " has an invalid sharpness");
    if (crease.v0 < 0 || crease.v1 < 0 || crease.v0 >= vertex_count || crease.v1 >= vertex_count ||
        !edges.has_edge(crease.v0, crease.v1)) {
      fail(Status::invalid_argument, "creases: edge " + edge + " is not an edge of the mesh");
    }
  }
  for (const auto& corner : mesh.corners) {
    if (corner.vertex < 0 || corner.vertex >= vertex_count)
      fail(Status::invalid_argument,
           "corners: vertex " + std::to_string(corner.vertex) + " does not exist");
    if (!std::isfinite(corner.sharpness) || corner.sharpness < 0.0)
      fail(Status::invalid_argument,
           "corners: vertex " + std::to_string(corner.vertex) + " has an invalid sharpness");
  }
  for (int32_t face : mesh.holes) {
    if (face < 0 || face >= static_cast<int64_t>(mesh.face_count()))
      fail(Status::invalid_argument, "holes: face " + std::to_string(face) + " does not exist");
  }
}

}  // namespace

void check_mesh_data(const MeshData& mesh) {
  check_arrays(mesh);
  const EdgeTable edges(mesh.face_sizes, mesh.face_vertices);
  check_edges(edges);
  check_vertex_fans(mesh, edges);
  check_tags(mesh, edges);
}

}  // namespace linea::mesh
