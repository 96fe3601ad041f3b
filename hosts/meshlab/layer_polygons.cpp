// Reads a MeshLab layer as Linea's polygon arrays and applies Linea's topology edits back to it.
#include "layer_polygons.h"

#include <vcg/complex/allocate.h>

#include <unordered_map>

namespace linea_meshlab {
namespace {

// A directed edge as one hashable key.
uint64_t edge_key(int from, int to) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(from)) << 32) | static_cast<uint32_t>(to);
}

int slot_of(const CMeshO& mesh, const CVertexO* v) { return static_cast<int>(v - &mesh.vert[0]); }

// Appends the polygon `loop` (vertex slots) as a fan of triangles; inner edges are faux,
// so MeshLab's polygonal view and exporters see the polygon again. Returns the new face slots.
std::vector<int> add_polygon(CMeshO& mesh, const std::vector<int>& loop) {
  const size_t triangles = loop.size() - 2;
  const int first = static_cast<int>(mesh.face.size());
  vcg::tri::Allocator<CMeshO>::AddFaces(mesh, triangles);
  std::vector<int> slots;
  for (size_t k = 0; k < triangles; ++k) {
    CFaceO& f = mesh.face[first + k];
    f.V(0) = &mesh.vert[loop[0]];
    f.V(1) = &mesh.vert[loop[k + 1]];
    f.V(2) = &mesh.vert[loop[k + 2]];
    if (k > 0) f.SetF(0);               // from the fan's centre to the previous triangle
    if (k + 1 < triangles) f.SetF(2);   // back to the centre, shared with the next triangle
    slots.push_back(first + static_cast<int>(k));
  }
  return slots;
}

// Reads the edit's lists into plain vectors.
struct EditLists {
  linea_edit_summary summary{};
  std::vector<int32_t> removed_vertices, removed_faces;
  std::vector<int32_t> added_vertex_indices;
  std::vector<double> added_positions;
  std::vector<int32_t> added_face_indices, added_face_sizes, added_face_vertices;
  std::vector<int32_t> moved_vertex_from, moved_vertex_to, moved_face_from, moved_face_to;
};

bool read_edit(linea_edit edit, EditLists* lists, QString* error) {
  linea_edit_summary& s = lists->summary;
  s.struct_size = sizeof(s);
  bool ok = linea_edit_get_summary(edit, &s) == LINEA_OK;
  lists->removed_vertices.resize(s.removed_vertex_count);
  lists->removed_faces.resize(s.removed_face_count);
  lists->added_vertex_indices.resize(s.added_vertex_count);
  lists->added_positions.resize(3 * s.added_vertex_count);
  lists->added_face_indices.resize(s.added_face_count);
  lists->added_face_sizes.resize(s.added_face_count);
  lists->added_face_vertices.resize(s.added_face_vertex_count);
  lists->moved_vertex_from.resize(s.moved_vertex_count);
  lists->moved_vertex_to.resize(s.moved_vertex_count);
  lists->moved_face_from.resize(s.moved_face_count);
  lists->moved_face_to.resize(s.moved_face_count);
  ok = ok && linea_edit_removed(edit, lists->removed_vertices.data(), s.removed_vertex_count,
                                lists->removed_faces.data(), s.removed_face_count) == LINEA_OK;
  ok = ok && linea_edit_added_vertices(edit, lists->added_vertex_indices.data(),
                                       lists->added_positions.data(), s.added_vertex_count) == LINEA_OK;
  ok = ok && linea_edit_added_faces(edit, lists->added_face_indices.data(), lists->added_face_sizes.data(),
                                    s.added_face_count, lists->added_face_vertices.data(),
                                    s.added_face_vertex_count) == LINEA_OK;
  ok = ok && linea_edit_moved(edit, lists->moved_vertex_from.data(), lists->moved_vertex_to.data(),
                              s.moved_vertex_count, lists->moved_face_from.data(), lists->moved_face_to.data(),
                              s.moved_face_count) == LINEA_OK;
  if (!ok) *error = QString("reading Linea's topology edit failed: %1").arg(linea_last_error_message());
  return ok;
}

// Where each element lives after the edit: kept ones where they were, or
// where a moved pair sends them; added ones filled in by the caller.
template <typename Slot>
bool follow_kept(const std::vector<Slot>& before, size_t after_count, const std::vector<int32_t>& removed,
                 const std::vector<int32_t>& from, const std::vector<int32_t>& to, std::vector<Slot>* after,
                 std::vector<bool>* filled) {
  std::vector<bool> gone(before.size(), false);
  for (int32_t r : removed) gone[r] = true;
  std::vector<bool> moves(before.size(), false);
  for (int32_t f : from) moves[f] = true;
  after->assign(after_count, Slot());
  filled->assign(after_count, false);
  for (size_t i = 0; i < before.size(); ++i) {
    if (gone[i] || moves[i]) continue;
    if (i >= after_count) return false;
    (*after)[i] = before[i];
    (*filled)[i] = true;
  }
  for (size_t k = 0; k < from.size(); ++k) {
    (*after)[to[k]] = before[from[k]];
    (*filled)[to[k]] = true;
  }
  return true;
}

}  // namespace

bool read_layer_polygons(const CMeshO& mesh, LayerPolygons* polygons, QString* error) {
  *polygons = LayerPolygons();
  std::vector<int> linea_vertex(mesh.vert.size(), -1);
  for (size_t i = 0; i < mesh.vert.size(); ++i) {
    if (mesh.vert[i].IsD()) continue;
    linea_vertex[i] = static_cast<int>(polygons->vertex_slot.size());
    polygons->vertex_slot.push_back(static_cast<int>(i));
    for (int c = 0; c < 3; ++c) polygons->positions.push_back(mesh.vert[i].cP()[c]);
  }
  // The triangle across each directed edge, to cross faux edges.
  std::unordered_map<uint64_t, int> triangle_of_edge;
  for (size_t f = 0; f < mesh.face.size(); ++f) {
    if (mesh.face[f].IsD()) continue;
    for (int e = 0; e < 3; ++e)
      triangle_of_edge[edge_key(slot_of(mesh, mesh.face[f].cV(e)), slot_of(mesh, mesh.face[f].cV((e + 1) % 3)))] =
          static_cast<int>(f);
  }
  std::vector<bool> visited(mesh.face.size(), false);
  for (size_t seed = 0; seed < mesh.face.size(); ++seed) {
    if (mesh.face[seed].IsD() || visited[seed]) continue;
    // The triangles of one polygon, and its boundary as directed edges.
    std::vector<int> group{static_cast<int>(seed)};
    visited[seed] = true;
    std::unordered_map<int, int> next_vertex;
    int start = -1;
    for (size_t g = 0; g < group.size(); ++g) {
      const CFaceO& f = mesh.face[group[g]];
      for (int e = 0; e < 3; ++e) {
        const int a = slot_of(mesh, f.cV(e)), b = slot_of(mesh, f.cV((e + 1) % 3));
        auto across = f.IsF(e) ? triangle_of_edge.find(edge_key(b, a)) : triangle_of_edge.end();
        if (across != triangle_of_edge.end()) {
          if (!visited[across->second]) {
            visited[across->second] = true;
            group.push_back(across->second);
          }
          continue;
        }
        if (next_vertex.count(a)) {
          *error = QString("the polygon of triangle %1 passes through vertex %2 twice; "
                           "clear its faux edges (or triangulate the layer) first")
                       .arg(seed).arg(a);
          return false;
        }
        next_vertex[a] = b;
        if (start < 0) start = a;
      }
    }
    std::vector<int32_t> loop;
    for (int v = start; loop.size() <= next_vertex.size();) {
      loop.push_back(linea_vertex[v]);
      auto step = next_vertex.find(v);
      if (step == next_vertex.end()) break;
      v = step->second;
      if (v == start) break;
    }
    if (start < 0 || loop.size() != next_vertex.size() || loop.size() < 3) {
      *error = QString("the triangles joined by faux edges around triangle %1 do not have one boundary loop; "
                       "clear its faux edges (or triangulate the layer) first")
                   .arg(seed);
      return false;
    }
    polygons->face_sizes.push_back(static_cast<int32_t>(loop.size()));
    polygons->face_vertices.insert(polygons->face_vertices.end(), loop.begin(), loop.end());
    polygons->face_slots.push_back(std::move(group));
  }
  return true;
}

bool apply_edit(CMeshO& mesh, LayerPolygons* polygons, linea_edit edit, QString* error) {
  EditLists e;
  if (!read_edit(edit, &e, error)) return false;
  const linea_edit_summary& s = e.summary;
  if (s.vertices_before != polygons->vertex_slot.size() || s.faces_before != polygons->face_slots.size()) {
    *error = QString("Linea's edit is for a mesh of %1 vertices and %2 faces, the layer has %3 and %4")
                 .arg(s.vertices_before).arg(s.faces_before)
                 .arg(polygons->vertex_slot.size()).arg(polygons->face_slots.size());
    return false;
  }
  std::vector<int> vertex_slot;
  std::vector<std::vector<int>> face_slots;
  std::vector<bool> vertex_filled, face_filled;
  if (!follow_kept(polygons->vertex_slot, s.vertices_after, e.removed_vertices, e.moved_vertex_from,
                   e.moved_vertex_to, &vertex_slot, &vertex_filled) ||
      !follow_kept(polygons->face_slots, s.faces_after, e.removed_faces, e.moved_face_from, e.moved_face_to,
                   &face_slots, &face_filled)) {
    *error = "Linea's edit keeps an element beyond the mesh's new size";
    return false;
  }
  for (int32_t f : e.removed_faces)
    for (int slot : polygons->face_slots[f]) vcg::tri::Allocator<CMeshO>::DeleteFace(mesh, mesh.face[slot]);
  for (int32_t v : e.removed_vertices)
    vcg::tri::Allocator<CMeshO>::DeleteVertex(mesh, mesh.vert[polygons->vertex_slot[v]]);

  // Slots (indices), not pointers: appending may move the vectors.
  const int first_vertex = static_cast<int>(mesh.vert.size());
  vcg::tri::Allocator<CMeshO>::AddVertices(mesh, s.added_vertex_count);
  for (size_t k = 0; k < s.added_vertex_count; ++k) {
    CVertexO& v = mesh.vert[first_vertex + k];
    v.P() = Point3m(Scalarm(e.added_positions[3 * k]), Scalarm(e.added_positions[3 * k + 1]),
                    Scalarm(e.added_positions[3 * k + 2]));
    vertex_slot[e.added_vertex_indices[k]] = first_vertex + static_cast<int>(k);
    vertex_filled[e.added_vertex_indices[k]] = true;
  }
  size_t offset = 0;
  for (size_t k = 0; k < s.added_face_count; ++k) {
    std::vector<int> loop;
    for (int32_t j = 0; j < e.added_face_sizes[k]; ++j) loop.push_back(vertex_slot[e.added_face_vertices[offset + j]]);
    offset += e.added_face_sizes[k];
    face_slots[e.added_face_indices[k]] = add_polygon(mesh, loop);
    face_filled[e.added_face_indices[k]] = true;
  }
  for (bool filled : vertex_filled)
    if (!filled) *error = "Linea's edit leaves a vertex index without an element";
  for (bool filled : face_filled)
    if (!filled) *error = "Linea's edit leaves a face index without an element";
  if (!error->isEmpty()) return false;

  polygons->vertex_slot = std::move(vertex_slot);
  polygons->face_slots = std::move(face_slots);
  // The arrays are Linea's input, now held by the surface itself: they are not kept in step.
  polygons->positions.clear();
  polygons->face_sizes.clear();
  polygons->face_vertices.clear();
  return true;
}

void fill_layer(CMeshO& mesh, const std::vector<double>& positions, const std::vector<int32_t>& face_sizes,
                const std::vector<int32_t>& face_vertices) {
  const size_t vertex_count = positions.size() / 3;
  vcg::tri::Allocator<CMeshO>::AddVertices(mesh, vertex_count);
  for (size_t i = 0; i < vertex_count; ++i)
    mesh.vert[i].P() = Point3m(Scalarm(positions[3 * i]), Scalarm(positions[3 * i + 1]), Scalarm(positions[3 * i + 2]));
  size_t offset = 0;
  for (int32_t size : face_sizes) {
    std::vector<int> loop(face_vertices.begin() + offset, face_vertices.begin() + offset + size);
    add_polygon(mesh, loop);
    offset += size;
  }
}

}  // namespace linea_meshlab
