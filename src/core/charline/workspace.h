// Workspace: what a character-line call keeps between calls in its surface's scratch slot.
#pragma once

#include <vector>

#include "core/bspline/scratch_slot.h"
#include "core/charline/projection.h"
#include "core/fdm/workspace.h"

namespace linea::charline {

// The surface bases at the foot points of one measurement, per line.
using LineBases = std::vector<std::vector<PointBases>>;

// The large buffers of apply_character_line: the FDM solver's, and the two
// sets of foot-point bases the adaptive loop alternates between (each some
// hundred kilobytes per line at 50 x 50). Scratch only (see fdm::Workspace):
// every call starts from nothing and reads only what it wrote.
struct Workspace : bspline::SolverScratch {
  fdm::Workspace fdm;
  LineBases bases;       // of the last measurement
  LineBases next_bases;  // being filled by the current one
};

}  // namespace linea::charline
