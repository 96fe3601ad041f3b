// The Linea side of lineaSweep: the host mesh copied into a linea_surface, the feature inserted, the edits read back.
#pragma once

#include <string>
#include <vector>

#include "crease_table.h"
#include "mesh_edit.h"
#include "sweep_request.h"
#include "sweep_selection.h"

namespace linea_maya {

// Inserts the feature (one path: linea_surface_insert_sweep; several: a
// pattern at each; -pattern: a generated pattern) into a surface made from
// the selected mesh, and reads one MeshEdit per member, in the order they
// apply, and Linea's crease table after them all (the edits carry no
// creases). The host mesh is only read. On failure @p errors holds every
// line to display (each Linea diagnostic with its parameter).
MStatus insert_with_linea(const SweepRequest& request, const SweepSelection& selection,
                          std::vector<MeshEdit>& edits, CreaseTable& creasesAfter,
                          std::vector<std::string>& errors);

}  // namespace linea_maya
