// The body OFF and ASCII PLY share: one "x y z" line per vertex, one "n i0 i1 ..." line per face.
#pragma once

#include "core/io/text_sink.h"
#include "core/mesh/mesh_data.h"

namespace linea::io::detail {

void append_vertex_and_face_lines(TextSink& sink, const mesh::MeshData& mesh);

}  // namespace linea::io::detail
