// The consistency a writer needs from MeshData before it indexes into the arrays.
#pragma once

#include "core/mesh/mesh_data.h"

namespace linea::io::detail {

// Throws Status::invalid_mesh "cannot write FORMAT: ..." if the positions are
// not xyz triples or not finite, the face sizes do not add up to the face
// loops, a face has fewer than 3 vertices, or an index (face, crease, corner,
// hole) is out of range. Whatever a reader produces passes.
void check_writable(const mesh::MeshData& mesh, const char* format);

}  // namespace linea::io::detail
