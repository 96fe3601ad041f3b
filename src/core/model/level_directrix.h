// A directrix given at a refined insertion level, kept in the history as the control-mesh path it refines from.
#pragma once

#include <cstdint>
#include <vector>

#include "core/subdiv/surface.h"

namespace linea::model {

// An insertion at level k >= 1 names level-k vertices, which every later
// regeneration numbers afresh; the history keeps instead the control-mesh
// path whose refinement to level k is the directrix (its vertices as
// persistent ids, like any other path), and carries it to level k again
// when it applies the entry.

// The control-mesh path whose refinement to `level` is `path` (closed when
// `closed`), a path of level-`level` vertices numbered as an insertion at
// that level on `surface` reads them: the surface's own level when it holds
// it, else a fresh refinement. Throws Error(invalid_argument)
// "params.directrix: ..." when the path does not run along the children of
// control-mesh edges from vertex child to vertex child.
std::vector<int32_t> control_path_of_level_path(const subdiv::Surface& surface, int32_t level,
                                                const std::vector<int32_t>& path, bool closed);

// The level-`level` path of a control-mesh path on `surface`, numbered as
// an insertion at that level reads it. Throws Error naming the path's
// vertex when it is no edge path of the control mesh.
std::vector<int32_t> level_path_of_control_path(const subdiv::Surface& surface, int32_t level,
                                                const std::vector<int32_t>& path, bool closed);

}  // namespace linea::model
