// C entry points for linea_edit: the topology edit an insertion made, for hosts to apply.
#include <linea/linea.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "capi/handles.h"

using linea::Error;
using linea::Status;
using linea::capi::edit_of;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;

namespace {

// Copies `values` into an optional caller buffer (its capacity checked before).
void copy_optional(const std::vector<int32_t>& values, int32_t* out) {
  if (out) std::copy(values.begin(), values.end(), out);
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_edit_get_summary(linea_edit edit, linea_edit_summary* summary) {
  return guarded([&] {
    const auto& e = edit_of(edit);
    require(summary, "summary");
    if (summary->struct_size < offsetof(linea_edit_summary, insert_ms) + sizeof(double) ||
        summary->struct_size > (std::size_t{1} << 16))
      throw Error(Status::invalid_argument, "summary.struct_size: set it to sizeof(linea_edit_summary) before the call");
    linea_edit_summary s;
    std::memset(&s, 0, sizeof(s));
    s.struct_size = sizeof(s);
    s.vertices_before = e.edit.vertices_before;
    s.vertices_after = e.edit.vertices_after;
    s.faces_before = e.edit.faces_before;
    s.faces_after = e.edit.faces_after;
    s.removed_vertex_count = e.edit.removed_vertices.size();
    s.added_vertex_count = e.edit.added_vertices.size();
    s.removed_face_count = e.edit.removed_faces.size();
    s.added_face_count = e.edit.added_faces.size();
    for (const auto& loop : e.added_loops) s.added_face_vertex_count += loop.size();
    s.moved_vertex_count = e.edit.moved_vertices.size();
    s.moved_face_count = e.edit.moved_faces.size();
    s.influence_face_count = e.influence_faces;
    s.insert_ms = e.insert_ms;
    s.insertion_level = e.insertion_level;
    s.directrix_embedding = e.directrix_embedding;
    linea::capi::copy_out(summary, s);
  });
}

LINEA_API linea_status linea_edit_removed(linea_edit edit, int32_t* vertices, size_t vertex_capacity,
                                          int32_t* faces, size_t face_capacity) {
  return guarded([&] {
    const auto& e = edit_of(edit);
    if (vertices) require_capacity(vertex_capacity, e.edit.removed_vertices.size(), "vertex_capacity", "indices");
    if (faces) require_capacity(face_capacity, e.edit.removed_faces.size(), "face_capacity", "indices");
    copy_optional(e.edit.removed_vertices, vertices);
    copy_optional(e.edit.removed_faces, faces);
  });
}

LINEA_API linea_status linea_edit_added_vertices(linea_edit edit, int32_t* indices, double* positions,
                                                 size_t capacity) {
  return guarded([&] {
    const auto& e = edit_of(edit);
    require(indices, "indices");
    require(positions, "positions");
    require_capacity(capacity, e.edit.added_vertices.size(), "capacity", "vertices");
    std::copy(e.edit.added_vertices.begin(), e.edit.added_vertices.end(), indices);
    for (std::size_t i = 0; i < e.added_positions.size(); ++i)
      std::copy(e.added_positions[i].begin(), e.added_positions[i].end(), positions + 3 * i);
  });
}

LINEA_API linea_status linea_edit_added_faces(linea_edit edit, int32_t* indices, int32_t* face_sizes,
                                              size_t face_capacity, int32_t* face_vertices,
                                              size_t face_vertex_capacity) {
  return guarded([&] {
    const auto& e = edit_of(edit);
    require(indices, "indices");
    require(face_sizes, "face_sizes");
    require(face_vertices, "face_vertices");
    std::size_t corners = 0;
    for (const auto& loop : e.added_loops) corners += loop.size();
    require_capacity(face_capacity, e.added_loops.size(), "face_capacity", "faces");
    require_capacity(face_vertex_capacity, corners, "face_vertex_capacity", "indices");
    std::copy(e.edit.added_faces.begin(), e.edit.added_faces.end(), indices);
    for (const auto& loop : e.added_loops) {
      *face_sizes++ = static_cast<int32_t>(loop.size());
      face_vertices = std::copy(loop.begin(), loop.end(), face_vertices);
    }
  });
}

LINEA_API linea_status linea_edit_moved(linea_edit edit, int32_t* vertex_from, int32_t* vertex_to,
                                        size_t vertex_capacity, int32_t* face_from, int32_t* face_to,
                                        size_t face_capacity) {
  return guarded([&] {
    const auto& e = edit_of(edit);
    const auto& vm = e.edit.moved_vertices;
    const auto& fm = e.edit.moved_faces;
    if (vertex_from || vertex_to) require_capacity(vertex_capacity, vm.size(), "vertex_capacity", "pairs");
    if (face_from || face_to) require_capacity(face_capacity, fm.size(), "face_capacity", "pairs");
    for (std::size_t i = 0; i < vm.size(); ++i) {
      if (vertex_from) vertex_from[i] = vm[i].first;
      if (vertex_to) vertex_to[i] = vm[i].second;
    }
    for (std::size_t i = 0; i < fm.size(); ++i) {
      if (face_from) face_from[i] = fm[i].first;
      if (face_to) face_to[i] = fm[i].second;
    }
  });
}

LINEA_API void linea_edit_release(linea_edit edit) {
  if (edit == nullptr) return;
  guarded([&] {
    edit_of(edit);
    linea::capi::unregister_handle(edit);
    delete edit;
  });
}

}  // extern "C"
