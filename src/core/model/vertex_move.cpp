// A direct control-point edit done as an index-preserving local edit of the control mesh.
#include "core/model/vertex_move.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/subdiv/refined_levels.h"

namespace linea::model {

// replace_region gives added elements the lowest freed slots in order, so
// re-adding the vertices (in ascending index order) and their faces (in
// ascending face order) puts every one back at its old index and nothing
// else moves.
void move_control_vertices(subdiv::Surface& surface, const std::vector<int32_t>& vertices,
                           const std::vector<mesh::Point3>& positions) {
  const mesh::ControlMesh& mesh = surface.control_mesh();
  std::vector<std::pair<int32_t, mesh::Point3>> moves;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int32_t v = vertices[i];
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertex_count())
      throw Error(Status::out_of_range, "vertex: " + std::to_string(v) + " is not a control vertex (the mesh has " +
                                            std::to_string(mesh.vertex_count()) + ")");
    for (double c : positions.at(i))
      if (!std::isfinite(c)) throw Error(Status::invalid_argument, "position: every coordinate must be finite");
    moves.emplace_back(v, positions[i]);
  }
  std::sort(moves.begin(), moves.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::unordered_map<int32_t, int32_t> replacement;
  const auto count = static_cast<int32_t>(mesh.vertex_count());
  mesh::RegionEdit edit;
  std::vector<std::pair<int32_t, double>> corners;
  for (const auto& [v, p] : moves) {
    if (!replacement.emplace(v, count + static_cast<int32_t>(edit.new_vertices.size())).second)
      throw Error(Status::invalid_argument, "vertex: " + std::to_string(v) + " is listed twice");
    edit.remove_vertices.push_back(v);
    edit.new_vertices.push_back(p);
    edit.remove_faces.insert(edit.remove_faces.end(), mesh.vertex_faces(v).begin(), mesh.vertex_faces(v).end());
    if (mesh.vertex_sharpness(v) > 0.0) corners.emplace_back(v, mesh.vertex_sharpness(v));
  }
  std::sort(edit.remove_faces.begin(), edit.remove_faces.end());
  edit.remove_faces.erase(std::unique(edit.remove_faces.begin(), edit.remove_faces.end()), edit.remove_faces.end());
  for (int32_t f : edit.remove_faces) {
    if (mesh.is_hole(f))
      throw Error(Status::unsupported, "vertex: a moved vertex is a corner of hole face " + std::to_string(f) +
                                           ", whose points are not moved by hand");
    std::vector<int32_t> loop = mesh.face(f);
    for (int32_t& w : loop) {
      const auto it = replacement.find(w);
      if (it != replacement.end()) w = it->second;
    }
    edit.new_faces.push_back(std::move(loop));
  }
  // The topology comes back as it was, so the refined levels are kept and
  // only what depends on the moved vertices is recomputed (after the edit,
  // without failing: a restore out of memory drops them).
  std::vector<int32_t> moved;
  moved.reserve(moves.size());
  for (const auto& move : moves) moved.push_back(move.first);
  std::unique_ptr<subdiv::RefinedLevels> levels = surface.release_refined_levels();
  try {
    surface.replace_region(edit);
  } catch (...) {
    surface.restore_refined_levels(std::move(levels), {});  // nothing changed
    throw;
  }
  for (const auto& [v, sharpness] : corners) surface.set_vertex_sharpness(v, sharpness);
  surface.restore_refined_levels(std::move(levels), moved);
}

mesh::TopologyEdit moved_vertices_edit(const mesh::ControlMesh& mesh, const std::vector<int32_t>& vertices) {
  mesh::TopologyEdit edit;
  edit.vertices_before = edit.vertices_after = mesh.vertex_count();
  edit.faces_before = edit.faces_after = mesh.face_count();
  edit.removed_vertices = edit.added_vertices = vertices;
  for (int32_t v : vertices)
    edit.removed_faces.insert(edit.removed_faces.end(), mesh.vertex_faces(v).begin(), mesh.vertex_faces(v).end());
  std::sort(edit.removed_faces.begin(), edit.removed_faces.end());
  edit.removed_faces.erase(std::unique(edit.removed_faces.begin(), edit.removed_faces.end()), edit.removed_faces.end());
  edit.added_faces = edit.removed_faces;
  return edit;
}

mesh::TopologyEdit move_control_vertex(subdiv::Surface& surface, int32_t vertex, const mesh::Point3& position) {
  const mesh::ControlMesh& mesh = surface.control_mesh();
  if (vertex < 0 || static_cast<std::size_t>(vertex) >= mesh.vertex_count())
    throw Error(Status::out_of_range, "vertex: " + std::to_string(vertex) + " is not a control vertex (the mesh has " +
                                          std::to_string(mesh.vertex_count()) + ")");
  // Made first: once the vertex has moved nothing may fail.
  mesh::TopologyEdit report = moved_vertices_edit(mesh, {vertex});
  move_control_vertices(surface, {vertex}, {position});
  return report;
}

}  // namespace linea::model
