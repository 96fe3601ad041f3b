// One feature definition inserted at several selections at once (the prototype's "Create pattern").
#pragma once

#include <memory>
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

// insert_pattern in two steps (as prepare_insertion and commit_insertion):
// the first builds everything aside and changes nothing, the second applies
// it and throws (out of memory) only before its first change.
struct PreparedPattern {
  PatternResult result;               // the diagnostics, or every member's insertion as it will be
  std::vector<AddedGeometry> added;   // per member: what it adds, in indices after the pattern
  mesh::RegionEdit combined;          // the members as one edit, which the commit applies
  std::unique_ptr<subdiv::Surface> replacement;  // or: the surface with every member, made aside
};
PreparedPattern prepare_pattern_insertion(const subdiv::Surface& surface, const FeatureParams& params,
                                          const std::vector<DirectrixParams>& selections);
// `prepared` must hold no diagnostics.
void commit_pattern_insertion(subdiv::Surface& surface, PreparedPattern& prepared);

}  // namespace linea::sweep
