// One step of a B-spline surface's history: what the user defined, and what applying it gave.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/bspline_model/charline_params.h"
#include "core/bspline_model/net_change.h"
#include "core/charline/report.h"
#include "core/charline/solve_footprint.h"
#include "core/sweep/diagnostic.h"

namespace linea::bspline_model {

// The numeric values are those of the C enum linea_history_kind.
enum class EntryKind : int { control_point_move = 1, character_line = 3 };

// The numeric values are those of the C enum linea_entry_state.
enum class EntryState : int { active = 0, suppressed = 1, failed = 2 };

// The defining data of an entry: everything a model file stores.
struct Entry {
  int32_t id = 0;  // stable and unique in its model
  EntryKind kind = EntryKind::character_line;
  bool suppressed = false;
  CharlineParams params;  // character_line
  // control_point_move: the point it moves is the one with these knot
  // windows (knot_window.h) in the net just before it, the name that
  // survives a knot insertion before it; (i, j) is where that point stood
  // the last time the history found it there. Empty windows (a move read
  // from a file that did not keep them, or whose (i, j) the net never had)
  // are taken from (i, j) the first time that names a point.
  int32_t i = 0, j = 0;
  std::vector<double> window_u, window_v;
  Vec3 position{};  // control_point_move: where it goes
};

// What applying an entry gave on the surface as it stood before it.
struct Applied {
  EntryState state = EntryState::active;
  std::vector<sweep::Diagnostic> diagnostics;  // why it failed (empty otherwise)
  NetChange change;                            // what it changed (empty unless active)
  charline::FeatureReport report;              // a character line's report
  // What an active character line's solve read on the surface before it
  // (charline::footprint_holds tells where its result still holds).
  std::shared_ptr<const charline::SolveFootprint> footprint;
  int32_t count_u = 0, count_v = 0;            // the net size before the entry
};

}  // namespace linea::bspline_model
