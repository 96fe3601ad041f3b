// How the directrix cuts its 1-ring: the faces on each side of every directrix vertex, and the end anchors.
#include "core/sweep/directrix_split.h"

#include <algorithm>
#include <string>

#include "core/curves/vec3_ops.h"
#include "core/error.h"
#include "core/subdiv/vec3.h"

namespace linea::sweep {
namespace {

[[noreturn]] void refuse(std::size_t i, const std::string& message) {
  throw Error(Status::invalid_argument, "directrix[" + std::to_string(i) + "]: " + message);
}

// The neighbour of `end` that continues the direction from `inner` to `end`
// best, avoiding the directrix itself.
int32_t anchor(const mesh::ControlMesh& mesh, int32_t end, int32_t inner,
               const std::vector<int32_t>& path) {
  const Vec3 direction = subdiv::normalized(curves::sub(mesh.position(end), mesh.position(inner)));
  int32_t best = -1;
  double best_dot = -2.0;
  for (int32_t w : mesh.neighbours(end)) {
    if (std::find(path.begin(), path.end(), w) != path.end()) continue;
    const double d = subdiv::dot(subdiv::normalized(curves::sub(mesh.position(w), mesh.position(end))), direction);
    if (d > best_dot) {
      best_dot = d;
      best = w;
    }
  }
  return best;
}

// Faces of v from the left face of v -> next round to the face holding prev -> v.
SplitVertex split_fan(const mesh::ControlMesh& mesh, int32_t v, int32_t prev, int32_t next, std::size_t i) {
  if (mesh.is_boundary_vertex(v)) refuse(i, "vertex " + std::to_string(v) + " is on the boundary of the surface");
  SplitVertex split;
  split.vertex = v;
  int32_t f = mesh.face_of_directed_edge(v, next);
  if (f < 0) refuse(i, "no face runs from vertex " + std::to_string(v) + " to " + std::to_string(next));
  for (std::size_t guard = 0; guard <= mesh.vertex_faces(v).size(); ++guard) {
    split.left_faces.push_back(f);
    const auto& loop = mesh.face(f);
    const auto k = std::find(loop.begin(), loop.end(), v) - loop.begin();
    const int32_t before = loop[(k + loop.size() - 1) % loop.size()];
    if (before == prev) break;
    f = mesh.face_of_directed_edge(v, before);
    if (f < 0) refuse(i, "the faces around vertex " + std::to_string(v) + " do not close");
  }
  for (int32_t g : mesh.vertex_faces(v))
    if (std::find(split.left_faces.begin(), split.left_faces.end(), g) == split.left_faces.end())
      split.right_faces.push_back(g);
  if (split.right_faces.empty()) refuse(i, "the directrix leaves no face on the right of vertex " + std::to_string(v));
  return split;
}

}  // namespace

DirectrixSplit split_directrix(const mesh::ControlMesh& mesh, const DirectrixPath& path,
                               bool start_collapses, bool end_collapses) {
  DirectrixSplit split;
  split.path = path.vertices;
  split.closed = path.closed;
  const std::size_t n = path.vertices.size();
  const auto& p = path.vertices;
  if (!path.closed) {
    split.start_collapses = start_collapses;
    split.end_collapses = end_collapses;
    if (!start_collapses) {
      split.start_anchor = anchor(mesh, p[0], p[1], p);
      if (split.start_anchor < 0) refuse(0, "no neighbour of the first vertex continues the directrix");
    }
    if (!end_collapses) {
      split.end_anchor = anchor(mesh, p[n - 1], p[n - 2], p);
      if (split.end_anchor < 0) refuse(n - 1, "no neighbour of the last vertex continues the directrix");
    }
    if (split.start_anchor >= 0 && split.start_anchor == split.end_anchor)
      refuse(0, "both ends of the directrix would continue to the same vertex " + std::to_string(split.start_anchor));
  }
  split.columns.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool first = i == 0, last = i + 1 == n;
    if (!path.closed && ((first && start_collapses) || (last && end_collapses))) continue;
    const int32_t prev = first ? (path.closed ? p[n - 1] : split.start_anchor) : p[i - 1];
    const int32_t next = last ? (path.closed ? p[0] : split.end_anchor) : p[i + 1];
    split.columns[i] = split_fan(mesh, p[i], prev, next, i);
  }
  return split;
}

}  // namespace linea::sweep
