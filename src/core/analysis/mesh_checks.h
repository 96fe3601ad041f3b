// Input checks shared by the analysis and render code: meshes and per-vertex fields.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::analysis {

// Throws Error(invalid_argument) naming `name` for an empty mesh, non-finite
// positions, faces with fewer than 3 vertices or indices out of range.
void check_polygon_mesh(const mesh::MeshData& mesh, const std::string& name);
// Throws unless `field` has `vertex_count` finite values.
void check_vertex_field(const std::vector<double>& field, std::size_t vertex_count,
                        const std::string& name);

}  // namespace linea::analysis
