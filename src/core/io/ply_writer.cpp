// Writes MeshData as an ASCII PLY file with double coordinates.
#include <algorithm>
#include <ostream>

#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/text_sink.h"
#include "core/io/vertex_face_lines.h"
#include "core/io/writer_checks.h"

namespace linea::io {

void write_ply(std::ostream& out, const mesh::MeshData& mesh) {
  detail::check_writable(mesh, "PLY");
  const std::int32_t largest_face =
      mesh.face_sizes.empty() ? 0
                              : *std::max_element(mesh.face_sizes.begin(), mesh.face_sizes.end());

  detail::TextSink sink(out);
  std::string& text = sink.text();
  text += "ply\nformat ascii 1.0\ncomment written by Linea\nelement vertex ";
  detail::append_integer(text, static_cast<std::int64_t>(mesh.vertex_count()));
  // double, not float: coordinates must survive write→read bit for bit.
  text += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  detail::append_integer(text, static_cast<std::int64_t>(mesh.face_count()));
  // uchar counts are what most tools expect; wider only when a face needs it.
  text += largest_face <= 255 ? "\nproperty list uchar int vertex_indices"
                              : "\nproperty list int int vertex_indices";
  text += "\nend_header";
  sink.end_line();

  detail::append_vertex_and_face_lines(sink, mesh);
  sink.flush();
}

}  // namespace linea::io
