// Reverting a region edit in place: the control mesh given back as it was before the edit, in O(size of the edit).
#include <algorithm>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/mesh/control_mesh.h"

namespace linea::mesh {
namespace {

[[noreturn]] void refuse(const std::string& message) { throw Error(Status::invalid_argument, message); }

std::vector<std::pair<int32_t, int32_t>> reversed_moves(const std::vector<std::pair<int32_t, int32_t>>& moves) {
  std::vector<std::pair<int32_t, int32_t>> back;
  back.reserve(moves.size());
  for (auto it = moves.rbegin(); it != moves.rend(); ++it) back.emplace_back(it->second, it->first);
  return back;
}

std::vector<int32_t> sorted(std::vector<int32_t> values) {
  std::sort(values.begin(), values.end());
  return values;
}

}  // namespace

TopologyEdit inverse_edit(const TopologyEdit& edit) {
  TopologyEdit inverse;
  inverse.vertices_before = edit.vertices_after;
  inverse.vertices_after = edit.vertices_before;
  inverse.faces_before = edit.faces_after;
  inverse.faces_after = edit.faces_before;
  inverse.removed_vertices = sorted(edit.added_vertices);
  inverse.removed_faces = sorted(edit.added_faces);
  inverse.added_vertices = edit.removed_vertices;
  inverse.added_faces = edit.removed_faces;
  inverse.moved_vertices = reversed_moves(edit.moved_vertices);
  inverse.moved_faces = reversed_moves(edit.moved_faces);
  return inverse;
}

// The forward edit's commit run backwards: the kept vertices and faces move
// back up, the new faces' creases go and the old ones come back, the new
// faces and vertices give their slots back to the removed ones, every
// rewritten face list takes its old order again, and the arrays shrink or
// grow to their old sizes. As in replace_region, everything that allocates
// happens before the first change, and the changes cannot throw.
void ControlMesh::revert_region(const TopologyEdit& report, RegionRestore restore) {
  const std::size_t vertices_before = report.vertices_before, faces_before = report.faces_before;
  if (positions_.size() != report.vertices_after || faces_.size() != report.faces_after)
    refuse("report: the mesh has " + std::to_string(positions_.size()) + " vertices and " +
           std::to_string(faces_.size()) + " faces, not the " + std::to_string(report.vertices_after) + " and " +
           std::to_string(report.faces_after) + " the edit left");
  if (restore.vertex_positions.size() != report.removed_vertices.size() ||
      restore.vertex_sharpness.size() != report.removed_vertices.size() ||
      restore.face_loops.size() != report.removed_faces.size() ||
      restore.face_holes.size() != report.removed_faces.size())
    refuse("restore: it does not hold the " + std::to_string(report.removed_vertices.size()) + " vertices and " +
           std::to_string(report.removed_faces.size()) + " faces the edit removed");
  const std::size_t vertex_room = std::max(vertices_before, positions_.size());
  const std::size_t face_room = std::max(faces_before, faces_.size());
  auto in_range = [](int32_t index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) < size; };
  for (int32_t v : report.added_vertices)
    if (!in_range(v, positions_.size())) refuse("report: added vertex " + std::to_string(v) + " is not in the mesh");
  for (int32_t f : report.added_faces)
    if (!in_range(f, faces_.size())) refuse("report: added face " + std::to_string(f) + " is not in the mesh");
  for (int32_t v : report.removed_vertices)
    if (!in_range(v, vertices_before)) refuse("report: removed vertex " + std::to_string(v) + " is past the old end");
  for (int32_t f : report.removed_faces)
    if (!in_range(f, faces_before)) refuse("report: removed face " + std::to_string(f) + " is past the old end");
  for (const auto& [from, to] : report.moved_vertices)
    if (!in_range(to, positions_.size()) || !in_range(from, vertex_room))
      refuse("report: vertex move " + std::to_string(from) + " -> " + std::to_string(to) + " does not fit the mesh");
  for (const auto& [from, to] : report.moved_faces)
    if (!in_range(to, faces_.size()) || !in_range(from, face_room))
      refuse("report: face move " + std::to_string(from) + " -> " + std::to_string(to) + " does not fit the mesh");
  for (const auto& [v, list] : restore.vertex_faces)
    if (!in_range(v, vertices_before)) refuse("restore: vertex " + std::to_string(v) + " is past the old end");

  // The new faces' edges in the numbering before the moves (a moved vertex
  // back at its old slot): their creases go, the old ones come back.
  std::unordered_map<int32_t, int32_t> moved_back;
  for (const auto& [from, to] : report.moved_vertices) moved_back[to] = from;
  auto before_move = [&](int32_t v) {
    const auto it = moved_back.find(v);
    return it == moved_back.end() ? v : it->second;
  };
  std::vector<uint64_t> erased;
  for (int32_t f : report.added_faces) {
    const auto& loop = faces_[static_cast<std::size_t>(f)];
    for (std::size_t k = 0; k < loop.size(); ++k)
      erased.push_back(undirected_edge_key(before_move(loop[k]), before_move(loop[(k + 1) % loop.size()])));
  }
  for (const auto& loop : restore.face_loops)
    for (std::size_t k = 0; k < loop.size(); ++k) erased.push_back(undirected_edge_key(loop[k], loop[(k + 1) % loop.size()]));
  std::unordered_map<uint64_t, double> staged(restore.creases.begin(), restore.creases.end());
  make_room(vertex_room, face_room, staged.size());

  // The grid follows without allocating: room for the vertices coming back,
  // and the positions of those leaving, read before they are overwritten.
  std::vector<Point3> added_positions;
  bool grid_kept = false;
  if (VertexGrid* grid = grid_.existing()) {
    added_positions.reserve(report.added_vertices.size());
    for (int32_t v : report.added_vertices) added_positions.push_back(position(v));
    grid_kept = grid->reserve_for(restore.vertex_positions);
  }

  // The commit: nothing below allocates.
  positions_.resize(vertex_room);
  vertex_faces_.resize(vertex_room);
  vertex_sharpness_.resize(vertex_room, 0.0);
  for (auto it = report.moved_vertices.rbegin(); it != report.moved_vertices.rend(); ++it)
    move_vertex(it->second, it->first);
  faces_.resize(face_room);
  hole_.resize(face_room, 0);
  for (auto it = report.moved_faces.rbegin(); it != report.moved_faces.rend(); ++it) move_face(it->second, it->first);
  for (uint64_t key : erased) edge_sharpness_.erase(key);
  while (!staged.empty()) edge_sharpness_.insert(staged.extract(staged.begin()));
  for (int32_t f : report.added_faces) {
    face_vertex_count_ -= faces_[static_cast<std::size_t>(f)].size();
    std::vector<int32_t>().swap(faces_[static_cast<std::size_t>(f)]);
    hole_[static_cast<std::size_t>(f)] = 0;
  }
  for (std::size_t k = 0; k < report.removed_faces.size(); ++k) {
    const auto slot = static_cast<std::size_t>(report.removed_faces[k]);
    faces_[slot].swap(restore.face_loops[k]);
    hole_[slot] = restore.face_holes[k];
    face_vertex_count_ += faces_[slot].size();
  }
  for (int32_t v : report.added_vertices) vertex_faces_[static_cast<std::size_t>(v)].clear();
  for (std::size_t k = 0; k < report.removed_vertices.size(); ++k) {
    const auto slot = static_cast<std::size_t>(report.removed_vertices[k]);
    positions_[slot] = restore.vertex_positions[k];
    vertex_sharpness_[slot] = restore.vertex_sharpness[k];
  }
  for (auto& [v, list] : restore.vertex_faces) vertex_faces_[static_cast<std::size_t>(v)].swap(list);
  faces_.resize(faces_before);
  hole_.resize(faces_before);
  positions_.resize(vertices_before);
  vertex_faces_.resize(vertices_before);
  vertex_sharpness_.resize(vertices_before);

  if (!grid_kept) {
    grid_.drop();
    return;
  }
  VertexGrid& grid = *grid_.existing();
  for (std::size_t k = 0; k < report.added_vertices.size(); ++k) grid.erase(report.added_vertices[k], added_positions[k]);
  for (auto it = report.moved_vertices.rbegin(); it != report.moved_vertices.rend(); ++it) {
    grid.erase(it->second, position(it->first));
    grid.insert(it->first, position(it->first));
  }
  for (int32_t v : report.removed_vertices) grid.insert(v, position(v));
}

}  // namespace linea::mesh
