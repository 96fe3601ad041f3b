// Recomputing only the refined vertices that depend on moved control vertices, with OpenSubdiv's own rules on a local patch.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/refined_levels.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

// New positions for some vertices of each refined level (or, when too much
// moved for a local update to pay, every position of every level).
struct RefinedUpdate {
  std::vector<std::vector<int32_t>> vertices;  // per level 1..L (index 0 unused)
  std::vector<std::vector<double>> positions;  // 3 per listed vertex, or whole levels when `whole`
  bool whole = false;
  std::size_t recomputed() const;  // how many refined vertices get a new position
};

// `levels` was refined from a control mesh with the topology of `control`
// (faces, holes, creases, corners) whose vertices differed only in the
// positions of `moved`. A refined vertex depends on the control vertices of
// the faces that share a vertex with the face it lies in, so the ones to
// recompute are found level by level through OpenSubdiv's child relations
// (the children of the faces, edges and vertices of every face touching a
// vertex already affected), and their values come from refining the faces
// within three rings of `moved`, which hold everything those vertices read,
// creases and their decay included. Allocates; changes nothing.
RefinedUpdate plan_refined_update(const RefinedLevels& levels, const mesh::ControlMesh& control,
                                  const SurfaceOptions& options, const std::vector<int32_t>& moved);

// The faces within `rings` rings of `vertices` (a face is in the next ring
// when it shares a vertex with one in the last), in mesh order.
std::vector<int32_t> faces_around(const mesh::ControlMesh& control, const std::vector<int32_t>& vertices, int rings);

// The vertices of level l + 1 whose value depends on `affected` vertices
// of `level` (l): the children of every face touching one, of its edges and
// of its vertices, and of the affected vertices themselves; sorted. (Loop
// has no face-child vertices.)
std::vector<Far::Index> next_affected(const Far::TopologyLevel& level, const std::vector<Far::Index>& affected,
                                      bool loop);

// Writes the planned positions; allocates nothing.
void apply_refined_update(RefinedLevels& levels, RefinedUpdate& update) noexcept;

}  // namespace linea::subdiv
