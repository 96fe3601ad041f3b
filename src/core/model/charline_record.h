// What a recorded character line's last solve read and gave, and whether that result still holds on another mesh.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/bspline_model/charline_params.h"
#include "core/mesh/mesh_data.h"
#include "core/model/charline_entry.h"
#include "core/model/vertex_ids.h"
#include "core/subdiv/surface.h"
#include "core/subdiv_charline/solve_footprint.h"

namespace linea::model {

// A character line as last applied: the control mesh it was applied to and
// its ids, the parameters, the moved vertices (the result), and what the
// solve read there (the footprint and `read`). The result holds on any mesh
// that agrees with `before` on everything the solve read (charline_reusable).
struct CharlineRecord {
  std::shared_ptr<const mesh::MeshData> before;
  VertexIds ids;
  bspline_model::CharlineParams params;
  CharlineSolution solution;
  subdiv_charline::SolveFootprint footprint;
  // Ascending: the control vertices of the limit patches of the near faces
  // (every vertex of a face that shares a vertex with one), the free nodes
  // and their neighbours along edges (the fixed ends of their bars).
  std::vector<int32_t> read;
};

// Solves `params` on `surface` (solve_charline) and records it; `ids` are
// the surface's. Throws what solve_charline throws.
std::shared_ptr<const CharlineRecord> solve_and_record(const subdiv::Surface& surface, const VertexIds& ids,
                                                       const bspline_model::CharlineParams& params);

// Whether solving `record.params` on `now` (options `options`) gives
// `record.solution` bit for bit, without solving: `now` must hold every
// vertex of `read` at the same index with the same position, the same faces
// round it, creases and holes (a vertex whose position, face, crease or
// hole changed is "dirty"), and the same bounding-box diagonal. The closest-point
// searches read the whole mesh's sample clouds, so the faces whose limit
// patch holds a dirty vertex are evaluated on `now`: none may touch a free
// node, have a cloud sample within a recorded reach, or a support sample
// inside the area's balls. O(mesh) comparisons (and OpenSubdiv's topology
// of `now` when a vertex is dirty) plus the limit patches of the dirty faces.
bool charline_reusable(const CharlineRecord& record, const mesh::MeshData& now,
                       const subdiv::SurfaceOptions& options);

// The record re-applied on `now` (after charline_reusable said yes): the
// same result and footprint, `now` and `ids` as the mesh it stands on.
std::shared_ptr<const CharlineRecord> reapplied_record(const CharlineRecord& record, mesh::MeshData now,
                                                       const VertexIds& ids);

}  // namespace linea::model
