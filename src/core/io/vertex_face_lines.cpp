// The body OFF and ASCII PLY share: one "x y z" line per vertex, one "n i0 i1 ..." line per face.
#include "core/io/vertex_face_lines.h"

#include "core/io/number_text.h"

namespace linea::io::detail {

void append_vertex_and_face_lines(TextSink& sink, const mesh::MeshData& mesh) {
  std::string& text = sink.text();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis > 0) text += ' ';
      append_double(text, mesh.positions[3 * v + static_cast<std::size_t>(axis)]);
    }
    sink.end_line();
  }
  std::size_t offset = 0;
  for (std::int32_t size : mesh.face_sizes) {
    append_integer(text, size);
    for (std::int32_t k = 0; k < size; ++k) {
      text += ' ';
      append_integer(text, mesh.face_vertices[offset++]);
    }
    sink.end_line();
  }
}

}  // namespace linea::io::detail
