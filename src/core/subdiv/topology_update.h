// Updating Linea's own refined levels locally after a control-mesh edit, with OpenSubdiv refining a patch around it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/editable_levels.h"
#include "core/subdiv/refined_update.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

// A replacement of control faces and vertices (mesh::TopologyEdit) with what
// the refined levels need besides: the kept control vertices whose
// neighbourhood changed (the vertices of removed faces that remain, and those
// of the added faces), indices after the edit.
struct ControlChange {
  mesh::TopologyEdit edit;
  std::vector<int32_t> seeds;
};

// Brings `levels` and `positions` (levels 1..L, 3 doubles per vertex slot)
// from the control mesh before `change` to `control`, the mesh after it:
// the descendants of removed faces and vertices are removed, those of the
// added faces made, and every refined vertex whose value depends on a seed
// is recomputed. Topology, sharpness and values of what is made or
// recomputed come from OpenSubdiv refining the faces within three rings of
// the seeds and matching the patch's levels to `levels` component by
// component; every other refined vertex keeps its slot and its bits. It
// edits in place: when it throws (out of memory) the levels are unusable
// and the caller drops them. Returns how many refined vertices got a value.
std::size_t update_refined_topology(EditableLevels& levels, std::vector<std::vector<double>>& positions,
                                    const mesh::ControlMesh& control, const SurfaceOptions& options,
                                    const ControlChange& change);

// refined_update.h's plan for levels held by Linea: the topology is kept, the
// refined vertices depending on `moved` get the patch's values. `vertices`
// are slots. Allocates; changes nothing.
RefinedUpdate plan_editable_update(const EditableLevels& levels, const mesh::ControlMesh& control,
                                   const SurfaceOptions& options, const std::vector<int32_t>& moved);

}  // namespace linea::subdiv
