// Persistent control-vertex ids that survive edits: base vertices by base index, new ones by (feature, local index).
#include "core/model/vertex_ids.h"

namespace linea::model {
namespace {

uint64_t key_of(VertexId id) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(id.owner)) << 32) | static_cast<uint32_t>(id.local);
}

VertexId id_of_key(uint64_t key) {
  return {static_cast<int32_t>(key >> 32), static_cast<int32_t>(key & 0xffffffffu)};
}

}  // namespace

std::string describe(VertexId id) {
  if (id.owner == 0) return "base vertex " + std::to_string(id.local);
  return "vertex " + std::to_string(id.local) + " of the entry with id " + std::to_string(id.owner);
}

VertexIds VertexIds::identity(std::size_t count) {
  VertexIds ids;
  ids.id_of_.resize(count);
  for (std::size_t v = 0; v < count; ++v) ids.id_of_[v] = v;
  return ids;
}

VertexId VertexIds::id(int32_t index) const { return id_of_key(id_of_[static_cast<std::size_t>(index)]); }

int32_t VertexIds::index(VertexId id) const {
  const uint64_t key = key_of(id);
  if (id.owner == 0 && id.local >= 0 && static_cast<std::size_t>(id.local) < id_of_.size() &&
      id_of_[static_cast<std::size_t>(id.local)] == key)
    return id.local;
  const auto it = moved_.find(key);
  return it == moved_.end() ? -1 : it->second;
}

void VertexIds::forget(uint64_t key) { moved_.erase(key); }

void VertexIds::place(int32_t index, uint64_t key) {
  id_of_[static_cast<std::size_t>(index)] = key;
  if (key >> 32 == 0 && key == static_cast<uint64_t>(index))
    moved_.erase(key);
  else
    moved_[key] = index;
}

// Removed ids go first (their slots may be reused by added vertices), then
// the added vertices take their slots, then kept vertices move down.
void VertexIds::apply(const mesh::TopologyEdit& edit, int32_t owner) {
  const uint64_t none = ~uint64_t{0};
  for (int32_t v : edit.removed_vertices) {
    forget(id_of_[static_cast<std::size_t>(v)]);
    id_of_[static_cast<std::size_t>(v)] = none;
  }
  if (edit.vertices_after > id_of_.size()) id_of_.resize(edit.vertices_after, none);
  for (std::size_t t = 0; t < edit.added_vertices.size(); ++t)
    place(edit.added_vertices[t], key_of({owner, static_cast<int32_t>(t)}));
  for (const auto& [from, to] : edit.moved_vertices) {
    const uint64_t key = id_of_[static_cast<std::size_t>(from)];
    id_of_[static_cast<std::size_t>(from)] = none;
    place(to, key);
  }
  id_of_.resize(edit.vertices_after);
}

// apply's steps backwards: the added ids go, the moved ones go back up,
// the removed ones come back to their slots.
void VertexIds::revert(const mesh::TopologyEdit& edit, const std::vector<VertexId>& removed) {
  const uint64_t none = ~uint64_t{0};
  for (int32_t v : edit.added_vertices) {
    forget(id_of_[static_cast<std::size_t>(v)]);
    id_of_[static_cast<std::size_t>(v)] = none;
  }
  if (edit.vertices_before > id_of_.size()) id_of_.resize(edit.vertices_before, none);
  for (auto it = edit.moved_vertices.rbegin(); it != edit.moved_vertices.rend(); ++it) {
    const uint64_t key = id_of_[static_cast<std::size_t>(it->second)];
    id_of_[static_cast<std::size_t>(it->second)] = none;
    place(it->first, key);
  }
  for (std::size_t k = 0; k < edit.removed_vertices.size() && k < removed.size(); ++k)
    place(edit.removed_vertices[k], key_of(removed[k]));
  id_of_.resize(edit.vertices_before);
}

}  // namespace linea::model
