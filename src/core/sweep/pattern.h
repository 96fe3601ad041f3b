// One feature definition inserted at several selections at once (the prototype's "Create pattern").
#pragma once

#include <vector>

#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"

namespace linea::sweep {

struct PatternResult {
  std::vector<Diagnostic> diagnostics;     // empty when every member was inserted
  std::vector<InsertionResult> insertions;  // one per selection, in order
};

// Inserts `params` once per directrix in `selections` (params.directrix is
// ignored). All or nothing: every member is checked and built on the
// surface as it is before anything changes, and members whose
// neighbourhoods (the faces their insertion reads or replaces) overlap are
// refused, so that inserting one cannot change another. The members then go
// in as one edit of the control mesh, giving what inserting them in turn
// gives, so that running out of memory leaves the surface as it was.
// Diagnostics name the member: "selections[2].directrix[0]".
PatternResult insert_pattern(subdiv::Surface& surface, const FeatureParams& params,
                             const std::vector<DirectrixParams>& selections);

}  // namespace linea::sweep
