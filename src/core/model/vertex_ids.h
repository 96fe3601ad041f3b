// Persistent control-vertex ids that survive edits: base vertices by base index, new ones by (feature, local index).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/mesh/region_edit.h"

namespace linea::model {

// owner 0 is the base mesh (local = the base index); owner f > 0 is the
// history entry with id f (local = the position of the vertex among the
// vertices that entry added, in the order its edit lists them).
struct VertexId {
  int32_t owner = 0;
  int32_t local = 0;
  bool operator==(const VertexId& o) const { return owner == o.owner && local == o.local; }
  bool operator!=(const VertexId& o) const { return !(*this == o); }
};

std::string describe(VertexId id);  // "base vertex 12" / "vertex 3 of feature id 2"

// The two-way map between current control-vertex indices and persistent ids.
// A base vertex still at its base index costs no map entry, so the table of
// a large untouched mesh is one flat vector and an edit updates it in
// O(size of the edit).
class VertexIds {
 public:
  static VertexIds identity(std::size_t count);

  std::size_t size() const { return id_of_.size(); }
  VertexId id(int32_t index) const;
  int32_t index(VertexId id) const;  // -1 when the vertex no longer exists

  // Follows a control-mesh edit made by the history entry `owner`.
  void apply(const mesh::TopologyEdit& edit, int32_t owner);
  // Undoes apply(edit, owner) (the mesh reverted the edit in place):
  // `removed` are the ids edit.removed_vertices had before it, in that order.
  void revert(const mesh::TopologyEdit& edit, const std::vector<VertexId>& removed);

 private:
  void forget(uint64_t key);
  void place(int32_t index, uint64_t key);

  std::vector<uint64_t> id_of_;
  std::unordered_map<uint64_t, int32_t> moved_;  // ids not at the index their key names
};

}  // namespace linea::model
