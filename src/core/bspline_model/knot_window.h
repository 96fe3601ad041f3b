// A control point named by its knot window: the name a knot insertion keeps while it renumbers the net.
#pragma once

#include <vector>

#include "core/bspline/knot_vector.h"

namespace linea::bspline_model {

// Control point i of a degree-p spline on knots t is the blossom (polar
// form) of the spline at its window (t_{i+1}, ..., t_{i+p}). A knot
// insertion leaves the spline as it is, so a point of the new net whose
// window the old net also has is the same point (the p - 1 points whose
// windows straddle the new knot are replaced by p new ones; the others
// keep their windows and shift by at most one). No two points of a valid
// knot vector have the same window: that would take a run of p + 1 equal
// knots starting after t_0, which clamping and the interior limit of p
// repeats rule out.
std::vector<double> knot_window(const bspline::KnotVector& knots, int i);

// The point whose window equals `window` knot for knot, or -1 when the
// knot vector has none (another degree, or a knot missing or added).
int point_with_window(const bspline::KnotVector& knots, const std::vector<double>& window);

}  // namespace linea::bspline_model
