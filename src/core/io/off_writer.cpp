// Writes MeshData as an OFF file.
#include <ostream>

#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/text_sink.h"
#include "core/io/vertex_face_lines.h"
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

  detail::append_vertex_and_face_lines(sink, mesh);
  sink.flush();
}

}  // namespace linea::io
