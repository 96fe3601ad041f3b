// Writes MeshData as an ASCII PLY file with double coordinates.
#include <algorithm>
#include <ostream>

#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/text_sink.h"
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
