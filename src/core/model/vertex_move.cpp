// A direct control-point edit done as an index-preserving local edit of the control mesh.
#include "core/model/vertex_move.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace linea::model {

// replace_region gives added elements the lowest freed slots in order, so
// re-adding the vertex and its faces (in ascending face order) puts every
// one back at its old index and nothing else moves.
mesh::TopologyEdit move_control_vertex(subdiv::Surface& surface, int32_t vertex, const mesh::Point3& position) {
  const mesh::ControlMesh& mesh = surface.control_mesh();
  if (vertex < 0 || static_cast<std::size_t>(vertex) >= mesh.vertex_count())
    throw Error(Status::out_of_range, "vertex: " + std::to_string(vertex) + " is not a control vertex (the mesh has " +
                                          std::to_string(mesh.vertex_count()) + ")");
  for (double c : position)
    if (!std::isfinite(c)) throw Error(Status::invalid_argument, "position: every coordinate must be finite");
  std::vector<int32_t> faces = mesh.vertex_faces(vertex);
  std::sort(faces.begin(), faces.end());
  for (int32_t f : faces)
    if (mesh.is_hole(f))
      throw Error(Status::unsupported, "vertex: " + std::to_string(vertex) + " is a corner of hole face " +
                                           std::to_string(f) + ", whose points are not moved by hand");
  const double corner = mesh.vertex_sharpness(vertex);
  mesh::RegionEdit edit;
  edit.remove_faces = faces;
  edit.remove_vertices = {vertex};
  edit.new_vertices = {position};
  const auto replacement = static_cast<int32_t>(mesh.vertex_count());
  for (int32_t f : faces) {
    std::vector<int32_t> loop = mesh.face(f);
    std::replace(loop.begin(), loop.end(), vertex, replacement);
    edit.new_faces.push_back(std::move(loop));
  }
  mesh::TopologyEdit report = surface.replace_region(edit);
  if (corner > 0.0) surface.set_vertex_sharpness(vertex, corner);
  return report;
}

}  // namespace linea::model
