// Local replacement of faces and vertices in a control mesh, in O(size of the edit).
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/mesh/control_mesh.h"

namespace linea::mesh {
namespace {

[[noreturn]] void refuse(Status status, const std::string& message) { throw Error(status, message); }

// Which slots the added elements take and which kept elements move, so that
// indices stay compact: added elements take the lowest freed slots; kept
// elements beyond the new end move into the freed slots still open below it.
struct SlotPlan {
  std::vector<int32_t> added;                      // slot of added element t
  std::vector<std::pair<int32_t, int32_t>> moves;  // kept element: from -> to
  std::size_t new_count = 0;
};

SlotPlan plan_slots(std::size_t count, std::vector<int32_t> freed, std::size_t added) {
  std::sort(freed.begin(), freed.end());
  SlotPlan plan;
  plan.new_count = count - freed.size() + added;
  for (std::size_t t = 0; t < added; ++t)
    plan.added.push_back(t < freed.size() ? freed[t] : static_cast<int32_t>(count - freed.size() + t));
  std::vector<int32_t> open;  // freed slots below the new end that nothing added took
  for (std::size_t t = added; t < freed.size(); ++t)
    if (static_cast<std::size_t>(freed[t]) < plan.new_count) open.push_back(freed[t]);
  std::unordered_set<int32_t> is_freed(freed.begin(), freed.end());
  std::size_t next_open = 0;
  for (std::size_t from = plan.new_count; from < count && next_open < open.size(); ++from) {
    if (is_freed.count(static_cast<int32_t>(from))) continue;
    plan.moves.emplace_back(static_cast<int32_t>(from), open[next_open++]);
  }
  return plan;
}

// The corners of vertex v in the faces around it after an edit: each face
// gives the vertex before v and the one after it in its loop.
struct FanCorner {
  int32_t prev, next;
};

// A vertex is manifold when its corners chain into a single fan: every
// "next" and every "prev" appears once, and following next -> prev visits all.
bool single_fan(const std::vector<FanCorner>& corners) {
  if (corners.empty()) return true;  // an isolated vertex is allowed
  std::unordered_map<int32_t, std::size_t> by_prev;
  std::unordered_set<int32_t> nexts;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (!by_prev.emplace(corners[i].prev, i).second) return false;
    if (!nexts.insert(corners[i].next).second) return false;
  }
  std::size_t start = 0, open_starts = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (!nexts.count(corners[i].prev)) {  // nothing before it: an open fan starts here
      start = i;
      ++open_starts;
    }
  }
  if (open_starts > 1) return false;
  std::size_t visited = 1;
  for (std::size_t i = start;; ++visited) {
    const auto it = by_prev.find(corners[i].next);
    if (it == by_prev.end() || it->second == start) break;
    i = it->second;
    if (visited > corners.size()) return false;
  }
  return visited == corners.size();
}

}  // namespace

void ControlMesh::check_region(const RegionEdit& edit) const {
  const auto vertex_count = static_cast<int64_t>(positions_.size());
  const auto new_count = static_cast<int64_t>(edit.new_vertices.size());
  std::unordered_set<int32_t> removed_faces, removed_vertices;
  for (int32_t f : edit.remove_faces) {
    if (f < 0 || static_cast<std::size_t>(f) >= faces_.size() || !removed_faces.insert(f).second)
      refuse(Status::invalid_argument, "remove_faces: face " + std::to_string(f) +
                                           " does not exist or is listed twice");
  }
  for (int32_t v : edit.remove_vertices) {
    if (v < 0 || v >= vertex_count || !removed_vertices.insert(v).second)
      refuse(Status::invalid_argument, "remove_vertices: vertex " + std::to_string(v) +
                                           " does not exist or is listed twice");
    for (int32_t f : vertex_faces(v)) {
      if (!removed_faces.count(f))
        refuse(Status::invalid_argument, "remove_vertices: vertex " + std::to_string(v) +
                                             " is still used by face " + std::to_string(f));
    }
  }
  for (const auto& p : edit.new_vertices) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      refuse(Status::invalid_argument, "new_vertices: a position is not finite");
  }
  // Corners after the edit, for every vertex the edit touches.
  std::unordered_map<int32_t, std::vector<FanCorner>> fans;
  auto add_corners = [&](const std::vector<int32_t>& loop) {
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) fans[loop[k]].push_back({loop[(k + n - 1) % n], loop[(k + 1) % n]});
  };
  for (std::size_t i = 0; i < edit.new_faces.size(); ++i) {
    const auto& loop = edit.new_faces[i];
    if (loop.size() < 3) refuse(Status::invalid_mesh, "new_faces: face " + std::to_string(i) + " has fewer than 3 vertices");
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int32_t v = loop[k];
      if (v < 0 || v >= vertex_count + new_count || removed_vertices.count(v))
        refuse(Status::invalid_argument, "new_faces: face " + std::to_string(i) + " refers to vertex " +
                                             std::to_string(v) + ", which does not exist after the edit");
      if (std::count(loop.begin(), loop.end(), v) > 1)
        refuse(Status::invalid_mesh, "new_faces: face " + std::to_string(i) + " uses vertex " +
                                         std::to_string(v) + " twice");
    }
    add_corners(loop);
  }
  std::unordered_set<int32_t> touched;
  for (int32_t f : edit.remove_faces)
    for (int32_t v : face(f)) touched.insert(v);
  for (const auto& [v, corners] : fans) touched.insert(v);
  for (int32_t v : touched) {
    if (v >= vertex_count || removed_vertices.count(v)) continue;
    for (int32_t f : vertex_faces(v)) {
      if (removed_faces.count(f)) continue;
      const auto& loop = face(f);
      const std::size_t n = loop.size();
      const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), v) - loop.begin());
      fans[v].push_back({loop[(k + n - 1) % n], loop[(k + 1) % n]});
    }
  }
  for (const auto& [v, corners] : fans) {
    if (!single_fan(corners))
      refuse(Status::invalid_mesh, "new_faces: the edit would make vertex " + std::to_string(v) +
                                       " non-manifold (its faces would not form a single fan)");
  }
}

TopologyEdit ControlMesh::replace_region(const RegionEdit& edit) {
  check_region(edit);
  TopologyEdit report;
  report.vertices_before = positions_.size();
  report.faces_before = faces_.size();
  report.removed_faces = edit.remove_faces;
  report.removed_vertices = edit.remove_vertices;
  std::sort(report.removed_faces.begin(), report.removed_faces.end());
  std::sort(report.removed_vertices.begin(), report.removed_vertices.end());
  const SlotPlan face_plan = plan_slots(faces_.size(), edit.remove_faces, edit.new_faces.size());
  const SlotPlan vertex_plan =
      plan_slots(positions_.size(), edit.remove_vertices, edit.new_vertices.size());
  const auto old_vertex_count = static_cast<int32_t>(positions_.size());

  // Edges of removed faces may disappear; their sharpness goes with them below.
  std::vector<std::pair<int32_t, int32_t>> old_edges;
  for (int32_t f : edit.remove_faces) {
    const auto& loop = face(f);
    for (std::size_t k = 0; k < loop.size(); ++k) old_edges.emplace_back(loop[k], loop[(k + 1) % loop.size()]);
    for (int32_t v : loop) {
      auto& list = vertex_faces_[v];
      list.erase(std::find(list.begin(), list.end(), f));
    }
    face_vertex_count_ -= loop.size();
  }
  // New vertices take their slots (freed ones are unused by now).
  positions_.resize(std::max(positions_.size(), vertex_plan.new_count));
  vertex_faces_.resize(positions_.size());
  vertex_sharpness_.resize(positions_.size(), 0.0);
  for (std::size_t t = 0; t < edit.new_vertices.size(); ++t) {
    const int32_t slot = vertex_plan.added[t];
    positions_[slot] = edit.new_vertices[t];
    vertex_faces_[slot].clear();
    vertex_sharpness_[slot] = 0.0;
  }
  auto resolve = [&](int32_t v) { return v < old_vertex_count ? v : vertex_plan.added[v - old_vertex_count]; };
  faces_.resize(std::max(faces_.size(), face_plan.new_count));
  hole_.resize(faces_.size(), 0);
  for (std::size_t t = 0; t < edit.new_faces.size(); ++t) {
    const int32_t slot = face_plan.added[t];
    auto& loop = faces_[slot];
    loop.clear();
    for (int32_t v : edit.new_faces[t]) loop.push_back(resolve(v));
    hole_[slot] = 0;
    for (int32_t v : loop) vertex_faces_[v].push_back(slot);
    face_vertex_count_ += loop.size();
  }
  for (const auto& [a, b] : old_edges)
    if (!has_edge(a, b)) edge_sharpness_.erase(undirected_edge_key(a, b));
  for (const auto& crease : edit.new_creases)
    if (crease.sharpness > 0.0) edge_sharpness_[undirected_edge_key(resolve(crease.v0), resolve(crease.v1))] = crease.sharpness;

  for (const auto& [from, to] : face_plan.moves) move_face(from, to);
  faces_.resize(face_plan.new_count);
  hole_.resize(face_plan.new_count);
  for (const auto& [from, to] : vertex_plan.moves) move_vertex(from, to);
  positions_.resize(vertex_plan.new_count);
  vertex_faces_.resize(vertex_plan.new_count);
  vertex_sharpness_.resize(vertex_plan.new_count);

  report.vertices_after = positions_.size();
  report.faces_after = faces_.size();
  report.added_vertices = vertex_plan.added;
  report.added_faces = face_plan.added;
  report.moved_vertices = vertex_plan.moves;
  report.moved_faces = face_plan.moves;
  return report;
}

void ControlMesh::move_face(int32_t from, int32_t to) {
  faces_[to] = std::move(faces_[from]);
  hole_[to] = hole_[from];
  for (int32_t v : faces_[to]) std::replace(vertex_faces_[v].begin(), vertex_faces_[v].end(), from, to);
}

void ControlMesh::move_vertex(int32_t from, int32_t to) {
  positions_[to] = positions_[from];
  vertex_sharpness_[to] = vertex_sharpness_[from];
  vertex_faces_[to] = std::move(vertex_faces_[from]);
  vertex_faces_[from].clear();
  // Re-key the sharpness of its edges, then rename it in its faces.
  for (int32_t f : vertex_faces_[to]) {
    for (int32_t w : faces_[f]) {
      if (w == from) continue;
      const auto it = edge_sharpness_.find(undirected_edge_key(from, w));
      if (it == edge_sharpness_.end()) continue;
      const double sharpness = it->second;
      edge_sharpness_.erase(it);
      edge_sharpness_[undirected_edge_key(to, w)] = sharpness;
    }
  }
  for (int32_t f : vertex_faces_[to]) std::replace(faces_[f].begin(), faces_[f].end(), from, to);
}

}  // namespace linea::mesh
