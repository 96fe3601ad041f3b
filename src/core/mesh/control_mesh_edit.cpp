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
  for (int32_t t : edit.new_holes) {
    if (t < 0 || static_cast<std::size_t>(t) >= edit.new_faces.size())
      refuse(Status::invalid_argument, "new_holes: " + std::to_string(t) + " is not a position in new_faces");
  }
  for (const auto& p : edit.new_vertices) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      refuse(Status::invalid_argument, "new_vertices: a position is not finite");
  }
  std::unordered_set<uint64_t> new_face_edges;
  for (const auto& loop : edit.new_faces)
    for (std::size_t k = 0; k < loop.size(); ++k) new_face_edges.insert(undirected_edge_key(loop[k], loop[(k + 1) % loop.size()]));
  for (const auto& crease : edit.new_creases) {
    if (!new_face_edges.count(undirected_edge_key(crease.v0, crease.v1)))
      refuse(Status::invalid_argument, "new_creases: (" + std::to_string(crease.v0) + ", " + std::to_string(crease.v1) +
                                           ") is not an edge of a new face");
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

// The report replace_region gives for `edit`, without changing anything: the
// slots the added elements take and the kept elements that move.
TopologyEdit ControlMesh::plan_region(const RegionEdit& edit) const {
  TopologyEdit report;
  report.vertices_before = positions_.size();
  report.faces_before = faces_.size();
  report.removed_faces = edit.remove_faces;
  report.removed_vertices = edit.remove_vertices;
  std::sort(report.removed_faces.begin(), report.removed_faces.end());
  std::sort(report.removed_vertices.begin(), report.removed_vertices.end());
  SlotPlan face_plan = plan_slots(faces_.size(), edit.remove_faces, edit.new_faces.size());
  SlotPlan vertex_plan = plan_slots(positions_.size(), edit.remove_vertices, edit.new_vertices.size());
  report.vertices_after = vertex_plan.new_count;
  report.faces_after = face_plan.new_count;
  report.added_vertices = std::move(vertex_plan.added);
  report.added_faces = std::move(face_plan.added);
  report.moved_vertices = std::move(vertex_plan.moves);
  report.moved_faces = std::move(face_plan.moves);
  return report;
}

// Strong guarantee: everything that allocates (the checks, the slot plans, the
// new loops, the new face lists of every vertex the edit touches, the new
// creases, and room in every container) happens before the first change; the
// changes themselves are swaps, moves, assignments within reserved capacity
// and node moves in the sharpness map, none of which can throw. No step walks
// the whole mesh: the cost follows the edit.
TopologyEdit ControlMesh::replace_region(const RegionEdit& edit, RegionRestore* restore) {
  check_region(edit);
  TopologyEdit report = plan_region(edit);
  const auto old_vertex_count = static_cast<int32_t>(positions_.size());
  auto resolve = [&](int32_t v) { return v < old_vertex_count ? v : report.added_vertices[v - old_vertex_count]; };

  // The new loops in final vertex slots (before the moves).
  std::vector<std::vector<int32_t>> loops(edit.new_faces.size());
  for (std::size_t t = 0; t < loops.size(); ++t) {
    loops[t].reserve(edit.new_faces[t].size());
    for (int32_t v : edit.new_faces[t]) loops[t].push_back(resolve(v));
  }
  // The face list every touched vertex will have: its kept faces in order, then
  // the new faces in order (added vertices start with none).
  const std::unordered_set<int32_t> removed_faces(edit.remove_faces.begin(), edit.remove_faces.end());
  std::unordered_map<int32_t, std::vector<int32_t>> lists;
  auto list_of = [&](int32_t v) -> std::vector<int32_t>& {
    auto [it, fresh] = lists.try_emplace(v);
    if (fresh && v < old_vertex_count)
      for (int32_t f : vertex_faces_[v])
        if (!removed_faces.count(f)) it->second.push_back(f);
    return it->second;
  };
  for (int32_t f : edit.remove_faces)
    for (int32_t v : face(f)) list_of(v);
  for (std::size_t t = 0; t < edit.new_vertices.size(); ++t) lists[report.added_vertices[t]].clear();
  for (std::size_t t = 0; t < loops.size(); ++t)
    for (int32_t v : loops[t]) list_of(v).push_back(report.added_faces[t]);

  // Sharpness: edges of removed faces that no face keeps lose theirs; the new
  // creases are staged in a map of their own and moved over node by node.
  std::unordered_set<uint64_t> new_edges;
  for (const auto& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k) new_edges.insert(undirected_edge_key(loop[k], loop[(k + 1) % loop.size()]));
  auto kept_face_has_edge = [&](int32_t a, int32_t b) {
    for (int32_t f : vertex_faces_[a]) {
      if (removed_faces.count(f)) continue;
      const auto& loop = face(f);
      const auto n = static_cast<std::size_t>(loop.size());
      const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), a) - loop.begin());
      if (loop[(k + 1) % n] == b || loop[(k + n - 1) % n] == b) return true;
    }
    return false;
  };
  std::vector<uint64_t> vanished_creases;
  for (int32_t f : edit.remove_faces) {
    const auto& loop = face(f);
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
      const uint64_t key = undirected_edge_key(a, b);
      if (edge_sharpness_.count(key) && !new_edges.count(key) && !kept_face_has_edge(a, b))
        vanished_creases.push_back(key);
    }
  }
  std::unordered_map<uint64_t, double> staged_creases;
  for (const auto& crease : edit.new_creases)
    if (crease.sharpness > 0.0) staged_creases[undirected_edge_key(resolve(crease.v0), resolve(crease.v1))] = crease.sharpness;

  if (restore) {
    RegionRestore kept;
    for (int32_t v : report.removed_vertices) {
      kept.vertex_positions.push_back(position(v));
      kept.vertex_sharpness.push_back(vertex_sharpness_[v]);
    }
    for (int32_t f : report.removed_faces) {
      kept.face_loops.push_back(face(f));
      kept.face_holes.push_back(hole_[f]);
    }
    for (const auto& [v, list] : lists)
      if (v < old_vertex_count) kept.vertex_faces.emplace_back(v, vertex_faces_[v]);
    std::sort(kept.vertex_faces.begin(), kept.vertex_faces.end());
    std::unordered_set<uint64_t> keys(new_edges);
    for (int32_t f : edit.remove_faces) {
      const auto& loop = face(f);
      for (std::size_t k = 0; k < loop.size(); ++k) keys.insert(undirected_edge_key(loop[k], loop[(k + 1) % loop.size()]));
    }
    for (uint64_t key : keys) {
      const auto it = edge_sharpness_.find(key);
      if (it != edge_sharpness_.end()) kept.creases.emplace_back(key, it->second);
    }
    std::sort(kept.creases.begin(), kept.creases.end());
    *restore = std::move(kept);
  }

  // Room for everything, last: a failed reserve changes nothing either.
  const std::size_t vertex_room = std::max(positions_.size(), report.vertices_after);
  const std::size_t face_room = std::max(faces_.size(), report.faces_after);
  make_room(vertex_room, face_room, staged_creases.size());

  // The grid's update after the commit must not allocate: room for the added
  // vertices now, and where the removed ones were. A grid that could not
  // take a vertex is dropped after the commit instead.
  std::vector<Point3> removed_positions;
  bool grid_kept = false;
  if (VertexGrid* grid = grid_.existing()) {
    removed_positions.reserve(report.removed_vertices.size());
    for (int32_t v : report.removed_vertices) removed_positions.push_back(position(v));
    grid_kept = grid->reserve_for(edit.new_vertices);
  }

  // The commit: nothing below allocates.
  for (int32_t f : edit.remove_faces) face_vertex_count_ -= face(f).size();
  positions_.resize(vertex_room);
  vertex_faces_.resize(vertex_room);
  vertex_sharpness_.resize(vertex_room, 0.0);
  for (std::size_t t = 0; t < edit.new_vertices.size(); ++t) {
    const int32_t slot = report.added_vertices[t];
    positions_[slot] = edit.new_vertices[t];
    vertex_sharpness_[slot] = 0.0;
  }
  for (auto& [v, list] : lists) vertex_faces_[v].swap(list);
  faces_.resize(face_room);
  hole_.resize(face_room, 0);
  for (std::size_t t = 0; t < loops.size(); ++t) {
    const int32_t slot = report.added_faces[t];
    faces_[slot].swap(loops[t]);
    hole_[slot] = 0;
    face_vertex_count_ += faces_[slot].size();
  }
  for (int32_t t : edit.new_holes) hole_[report.added_faces[static_cast<std::size_t>(t)]] = 1;
  for (uint64_t key : vanished_creases) edge_sharpness_.erase(key);
  while (!staged_creases.empty()) {
    auto node = staged_creases.extract(staged_creases.begin());
    const auto it = edge_sharpness_.find(node.key());
    if (it != edge_sharpness_.end()) {
      it->second = node.mapped();
    } else {
      edge_sharpness_.insert(std::move(node));
    }
  }

  for (const auto& [from, to] : report.moved_faces) move_face(from, to);
  faces_.resize(report.faces_after);
  hole_.resize(report.faces_after);
  for (const auto& [from, to] : report.moved_vertices) move_vertex(from, to);
  positions_.resize(report.vertices_after);
  vertex_faces_.resize(report.vertices_after);
  vertex_sharpness_.resize(report.vertices_after);
  if (grid_kept) {
    update_grid(report, removed_positions);
  } else {
    grid_.drop();
  }
  return report;
}

// Room in every array for `vertex_room` vertices and `face_room` faces, and
// in the sharpness map for `new_creases` more. The map only grows when it
// must, so that its order stays as it was otherwise; re-keying a node keeps
// the size, so moved vertices need no room of their own.
void ControlMesh::make_room(std::size_t vertex_room, std::size_t face_room, std::size_t new_creases) {
  positions_.reserve(vertex_room);
  vertex_faces_.reserve(vertex_room);
  vertex_sharpness_.reserve(vertex_room);
  faces_.reserve(face_room);
  hole_.reserve(face_room);
  const std::size_t creases_after = edge_sharpness_.size() + new_creases + 1;
  if (static_cast<double>(creases_after) >
      static_cast<double>(edge_sharpness_.bucket_count()) * edge_sharpness_.max_load_factor())
    edge_sharpness_.reserve(creases_after);
}

// The same steps as the commit, in its order: removed vertices leave, added
// ones take their slots (in the room reserve_for made), and the moved ones
// change their index within their cell.
void ControlMesh::update_grid(const TopologyEdit& report, const std::vector<Point3>& removed_positions) noexcept {
  VertexGrid& grid = *grid_.existing();
  for (std::size_t k = 0; k < report.removed_vertices.size(); ++k)
    grid.erase(report.removed_vertices[k], removed_positions[k]);
  for (int32_t v : report.added_vertices) grid.insert(v, position(v));
  for (const auto& [from, to] : report.moved_vertices) {
    grid.erase(from, position(to));
    grid.insert(to, position(to));
  }
}

void ControlMesh::move_face(int32_t from, int32_t to) noexcept {
  faces_[to] = std::move(faces_[from]);
  hole_[to] = hole_[from];
  for (int32_t v : faces_[to]) std::replace(vertex_faces_[v].begin(), vertex_faces_[v].end(), from, to);
}

// Edges keep their sharpness under the new name: the map's nodes are re-keyed
// in place (extracted and inserted again), so nothing is allocated.
void ControlMesh::move_vertex(int32_t from, int32_t to) noexcept {
  positions_[to] = positions_[from];
  vertex_sharpness_[to] = vertex_sharpness_[from];
  vertex_faces_[to] = std::move(vertex_faces_[from]);
  vertex_faces_[from].clear();
  for (int32_t f : vertex_faces_[to]) {
    for (int32_t w : faces_[f]) {
      if (w == from) continue;
      const auto it = edge_sharpness_.find(undirected_edge_key(from, w));
      if (it == edge_sharpness_.end()) continue;
      auto node = edge_sharpness_.extract(it);
      node.key() = undirected_edge_key(to, w);
      edge_sharpness_.insert(std::move(node));
    }
  }
  for (int32_t f : vertex_faces_[to]) std::replace(faces_[f].begin(), faces_[f].end(), from, to);
}

}  // namespace linea::mesh
