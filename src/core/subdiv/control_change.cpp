// The difference between two control meshes under a vertex correspondence, as a change the refined levels follow.
#include "core/subdiv/control_change.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <unordered_set>

#include "core/error.h"

namespace linea::subdiv {
namespace {

// The face of `before` whose loop is `loop` (already in before's indices), or -1.
int32_t same_face(const mesh::ControlMesh& before, const std::vector<int32_t>& loop) {
  for (int32_t f : before.vertex_faces(loop[0]))
    if (before.face(f) == loop) return f;
  return -1;
}

double crease_at(const mesh::ControlMesh& mesh, int32_t a, int32_t b) {
  return a >= 0 && b >= 0 && mesh.has_edge(a, b) ? mesh.edge_sharpness(a, b) : -1.0;
}

}  // namespace

ControlChange control_change(const mesh::ControlMesh& before, const mesh::ControlMesh& after,
                             const std::vector<int32_t>& before_vertex) {
  ControlChange change;
  mesh::TopologyEdit& edit = change.edit;
  edit.vertices_before = before.vertex_count();
  edit.vertices_after = after.vertex_count();
  edit.faces_before = before.face_count();
  edit.faces_after = after.face_count();
  if (before_vertex.size() != after.vertex_count())
    throw Error(Status::invalid_argument, "before_vertex: one entry per vertex of the mesh after is needed");
  std::vector<int32_t> after_vertex(before.vertex_count(), -1);
  for (std::size_t v = 0; v < before_vertex.size(); ++v) {
    const int32_t old = before_vertex[v];
    if (old < 0) {
      edit.added_vertices.push_back(static_cast<int32_t>(v));
      continue;
    }
    if (static_cast<std::size_t>(old) >= after_vertex.size() || after_vertex[static_cast<std::size_t>(old)] >= 0)
      throw Error(Status::invalid_argument, "before_vertex[" + std::to_string(v) + "]: " + std::to_string(old) +
                                                " is out of range or names a vertex twice");
    after_vertex[static_cast<std::size_t>(old)] = static_cast<int32_t>(v);
    if (old != static_cast<int32_t>(v)) edit.moved_vertices.emplace_back(old, static_cast<int32_t>(v));
  }
  for (std::size_t old = 0; old < after_vertex.size(); ++old)
    if (after_vertex[old] < 0) edit.removed_vertices.push_back(static_cast<int32_t>(old));

  std::unordered_set<int32_t> seeds;
  std::vector<char> matched(before.face_count(), 0);
  std::vector<int32_t> loop;
  for (int32_t g = 0; g < static_cast<int32_t>(after.face_count()); ++g) {
    loop = after.face(g);
    bool mapped = true;
    for (int32_t& v : loop) {
      v = before_vertex[static_cast<std::size_t>(v)];
      mapped = mapped && v >= 0;
    }
    const int32_t f = mapped ? same_face(before, loop) : -1;
    if (f >= 0 && !matched[static_cast<std::size_t>(f)] && before.is_hole(f) == after.is_hole(g)) {
      matched[static_cast<std::size_t>(f)] = 1;
      if (f != g) edit.moved_faces.emplace_back(f, g);
      continue;
    }
    edit.added_faces.push_back(g);
    for (int32_t v : after.face(g)) seeds.insert(v);
  }
  for (int32_t f = 0; f < static_cast<int32_t>(before.face_count()); ++f) {
    if (matched[static_cast<std::size_t>(f)]) continue;
    edit.removed_faces.push_back(f);
    for (int32_t v : before.face(f))
      if (after_vertex[static_cast<std::size_t>(v)] >= 0) seeds.insert(after_vertex[static_cast<std::size_t>(v)]);
  }
  for (std::size_t v = 0; v < before_vertex.size(); ++v) {
    const int32_t old = before_vertex[v];
    if (old < 0) continue;
    const auto i = static_cast<int32_t>(v);
    if (std::memcmp(after.position(i).data(), before.position(old).data(), sizeof(mesh::Point3)) != 0 ||
        after.vertex_sharpness(i) != before.vertex_sharpness(old))
      seeds.insert(i);
  }
  // A crease set, changed or cleared on an edge both meshes have.
  std::vector<mesh::CreaseEdge> creases;
  after.copy_creases(creases);
  for (const auto& c : creases) {
    const int32_t a = before_vertex[static_cast<std::size_t>(c.v0)], b = before_vertex[static_cast<std::size_t>(c.v1)];
    if (crease_at(before, a, b) != c.sharpness) seeds.insert({c.v0, c.v1});
  }
  before.copy_creases(creases);
  for (const auto& c : creases) {
    const int32_t a = after_vertex[static_cast<std::size_t>(c.v0)], b = after_vertex[static_cast<std::size_t>(c.v1)];
    if (a >= 0 && b >= 0 && crease_at(after, a, b) != c.sharpness) seeds.insert({a, b});
  }
  change.seeds.assign(seeds.begin(), seeds.end());
  std::sort(change.seeds.begin(), change.seeds.end());
  return change;
}

}  // namespace linea::subdiv
