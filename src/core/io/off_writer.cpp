// Writes MeshData as an OFF file.
#include <ostream>

#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/text_sink.h"
#include "core/io/writer_checks.h"

namespace linea::io {

void write_off(std::ostream& out, const mesh::MeshData& mesh) {
  detail::check_writable(mesh, "OFF");
  detail::TextSink sink(out);
  std::string& text = sink.text();
  text += "OFF";
  sink.end_line();
  // The edge count is not needed by readers; 0 is the customary "not given".
  detail::append_integer(text, static_cast<std::int64_t>(mesh.vertex_count()));
  text += ' ';
  detail::append_integer(text, static_cast<std::int64_t>(mesh.face_count()));
  text += " 0";
  sink.end_line();

  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis > 0) text += ' ';
      detail::append_double(text, mesh.positions[3 * v + static_cast<std::size_t>(axis)]);
    }
    sink.end_line();
  }
  std::size_t offset = 0;
  for (std::int32_t size : mesh.face_sizes) {
    detail::append_integer(text, size);
    for (std::int32_t k = 0; k < size; ++k) {
      text += ' ';
      detail::append_integer(text, mesh.face_vertices[offset++]);
    }
    sink.end_line();
  }
  sink.flush();
}

}  // namespace linea::io
