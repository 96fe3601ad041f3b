// A control-mesh vertex path carried through uniform refinement to the same edges at level k.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/control_mesh.h"

namespace linea::subdiv {

// Throws Error naming path[i] unless every vertex is a control vertex and
// consecutive vertices (and, when closed, the last and the first) share an
// edge. A closed path needs 3 distinct vertices; a last vertex repeating the
// first is dropped, as the sweep does.
std::vector<int32_t> checked_path(const mesh::ControlMesh& control, const std::vector<int32_t>& path,
                                  bool closed);

// Each refinement step turns [a, b, ...] into [child(a), child(edge ab), child(b), ...]
// (plus the child of the closing edge when closed). `path` is a checked
// level-0 path; `level` is 0..refiner.GetMaxLevel().
std::vector<int32_t> map_path_to_level(const OpenSubdiv::Far::TopologyRefiner& refiner, int level,
                                       std::vector<int32_t> path, bool closed);

// The inverse of one refinement step: the path of level `level - 1` whose
// refinement is `path` (a path of `level`), or nothing when `path` does not
// run along the children of that level's edges from vertex child to vertex
// child. `level` is 1..refiner.GetMaxLevel().
std::optional<std::vector<int32_t>> map_path_to_parent_level(const OpenSubdiv::Far::TopologyRefiner& refiner,
                                                            int level, const std::vector<int32_t>& path,
                                                            bool closed);

}  // namespace linea::subdiv
