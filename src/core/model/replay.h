// Applying one history entry to a surface: resolving its vertex ids, building it, or failing it cleanly.
#pragma once

#include "core/model/history_entry.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"

namespace linea::model {

// Applies `entry` to `surface`, whose vertex ids are `ids`; the caller
// follows a sweep's edit in them (follow_ids), so that an owner applying
// the entry in place can do it without failing. Everything that allocates
// happens before the surface changes: a throwing call changes nothing. An
// entry that does not fit (a vertex it names is gone, a check fails)
// changes nothing and comes back failed with its diagnostics; a suppressed
// one comes back suppressed.
// A character line with the `previous` record of its last application
// re-applies that result when the record's parameters are the entry's and
// charline_reusable says the surface still agrees with everything it read.
Applied apply_entry(subdiv::Surface& surface, const VertexIds& ids, const Entry& entry,
                    const CharlineRecord* previous = nullptr);
// Follows in `ids` what applying `entry` gave: only a sweep renumbers (a
// control-point move and a crease keep every index, and a moved vertex
// keeps its identity).
void follow_ids(VertexIds& ids, const Entry& entry, const Applied& applied);

// The sweep parameters of `entry` with its directrix as current indices.
sweep::FeatureParams resolved_params(const Entry& entry, const std::vector<int32_t>& directrix);

}  // namespace linea::model
