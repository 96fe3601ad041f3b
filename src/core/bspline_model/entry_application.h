// Applying one history entry to a B-spline surface, strictly (throwing) or as a regeneration does (marking it failed).
#pragma once

#include "core/bspline/bspline_surface.h"
#include "core/bspline_model/history_entry.h"

namespace linea::bspline_model {

// Applies `entry` to `surface` (unless suppressed) and says what it did.
// Throws the core's Error (naming the parameter) when the entry does not
// fit; `surface` and `entry` are then unchanged. A control-point move
// finds its point by its knot windows and keeps its (i, j) there (a move
// without windows takes those of (i, j)), also when suppressed.
Applied apply_strictly(bspline::BSplineSurface& surface, Entry& entry);

// The same, but an entry that does not fit is returned as failed with its
// diagnostics and leaves `surface` unchanged. Only running out of memory throws.
Applied apply_or_fail(bspline::BSplineSurface& surface, Entry& entry);

}  // namespace linea::bspline_model
