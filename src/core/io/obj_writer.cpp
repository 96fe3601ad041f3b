// Writes MeshData as OBJ with OpenSubdiv tags for creases, corners, holes and boundary rule.
#include <ostream>

#include "core/io/mesh_io.h"
#include "core/io/number_text.h"
#include "core/io/obj_tags.h"
#include "core/io/text_sink.h"
#include "core/io/writer_checks.h"

namespace linea::io {

void write_obj(std::ostream& out, const mesh::MeshData& mesh) {
  detail::check_writable(mesh, "OBJ");
  detail::TextSink sink(out);
  std::string& text = sink.text();
  text += "# written by Linea";
  sink.end_line();

  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    text += 'v';
    for (int axis = 0; axis < 3; ++axis) {
      text += ' ';
      detail::append_double(text, mesh.positions[3 * v + static_cast<std::size_t>(axis)]);
    }
    sink.end_line();
  }

  std::size_t offset = 0;
  for (std::int32_t size : mesh.face_sizes) {
    text += 'f';
    for (std::int32_t k = 0; k < size; ++k) {
      text += ' ';
      detail::append_integer(text, std::int64_t{mesh.face_vertices[offset++]} + 1);
    }
    sink.end_line();
  }

  // Tags use 0-based indices, as OpenSubdiv's shapes do.
  for (const mesh::CreaseEdge& crease : mesh.creases) {
    text += "t crease 2/1/0 ";
    detail::append_integer(text, crease.v0);
    text += ' ';
    detail::append_integer(text, crease.v1);
    text += ' ';
    detail::append_double(text, crease.sharpness);
    sink.end_line();
  }
  for (const mesh::CornerVertex& corner : mesh.corners) {
    text += "t corner 1/1/0 ";
    detail::append_integer(text, corner.vertex);
    text += ' ';
    detail::append_double(text, corner.sharpness);
    sink.end_line();
  }
  if (!mesh.holes.empty()) {
    text += "t hole ";
    detail::append_integer(text, static_cast<std::int64_t>(mesh.holes.size()));
    text += "/0/0";
    for (std::int32_t face : mesh.holes) {
      text += ' ';
      detail::append_integer(text, face);
    }
    sink.end_line();
  }
  if (mesh.boundary) {
    text += "t interpolateboundary 1/0/0 ";
    detail::append_integer(text, detail::boundary_tag_value(*mesh.boundary));
    sink.end_line();
  }
  sink.flush();
}

}  // namespace linea::io
