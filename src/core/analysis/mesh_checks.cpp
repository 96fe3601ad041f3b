// Input checks shared by the analysis and render code: meshes and per-vertex fields.
#include "core/analysis/mesh_checks.h"

#include <cmath>

#include "core/error.h"

namespace linea::analysis {

void check_polygon_mesh(const mesh::MeshData& mesh, const std::string& name) {
  if (mesh.positions.size() % 3 != 0) {
    throw Error(Status::invalid_argument, name + ".positions: size " +
                                              std::to_string(mesh.positions.size()) +
                                              " is not a multiple of 3");
  }
  if (mesh.face_sizes.empty() || mesh.positions.empty()) {
    throw Error(Status::invalid_argument, name + ": is empty (no vertices or no faces)");
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i])) {
      throw Error(Status::invalid_argument, name + ".positions: vertex " + std::to_string(i / 3) +
                                                " has a non-finite coordinate");
    }
  }
  std::size_t total = 0;
  for (std::size_t f = 0; f < mesh.face_sizes.size(); ++f) {
    if (mesh.face_sizes[f] < 3) {
      throw Error(Status::invalid_argument, name + ".face_sizes: face " + std::to_string(f) +
                                                " has fewer than 3 vertices");
    }
    total += static_cast<std::size_t>(mesh.face_sizes[f]);
  }
  if (total != mesh.face_vertices.size()) {
    throw Error(Status::invalid_argument, name + ".face_vertices: has " +
                                              std::to_string(mesh.face_vertices.size()) +
                                              " entries, the face sizes add up to " +
                                              std::to_string(total));
  }
  const auto count = static_cast<int64_t>(mesh.vertex_count());
  for (int32_t v : mesh.face_vertices) {
    if (v < 0 || v >= count) {
      throw Error(Status::invalid_argument, name + ".face_vertices: index " + std::to_string(v) +
                                                " is not a vertex (there are " +
                                                std::to_string(count) + ")");
    }
  }
}

void check_vertex_field(const std::vector<double>& field, std::size_t vertex_count,
                        const std::string& name) {
  if (field.size() != vertex_count) {
    throw Error(Status::invalid_argument, name + ": has " + std::to_string(field.size()) +
                                              " values for " + std::to_string(vertex_count) +
                                              " vertices");
  }
  for (std::size_t i = 0; i < field.size(); ++i) {
    if (!std::isfinite(field[i])) {
      throw Error(Status::invalid_argument,
                  name + ": value " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace linea::analysis
