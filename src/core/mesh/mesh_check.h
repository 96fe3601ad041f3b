// Validation of raw mesh arrays before a surface is built from them.
#pragma once

#include "core/mesh/mesh_data.h"

namespace linea::mesh {

// Throws linea::Error naming the first offending element: empty mesh,
// non-finite coordinates, faces with < 3 vertices, out-of-range or repeated
// indices, non-manifold or inconsistently oriented edges, non-manifold
// vertices, creases on edges that do not exist, bad sharpness values, holes
// out of range. Returns normally when the mesh can become a surface.
void check_mesh_data(const MeshData& mesh);

}  // namespace linea::mesh
