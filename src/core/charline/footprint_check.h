// Whether a character line's recorded solve on one B-spline surface gives the same result on
// another, without solving.
#pragma once

#include "core/bspline/bspline_surface.h"
#include "core/charline/solve_footprint.h"

namespace linea::charline {

// True when solving the same feature on `now` reads exactly what the solve
// recorded in `footprint` read on `before`, so that its result holds on
// `now` bit for bit. `now` must have `before`'s frame (degrees, knots,
// weights) and the same bounding box of the net; every control point that
// differs ("dirty") must lie outside the read nodes and influence no noted
// cell (its basis support, span_u in i..i + p, span_v in j..j + q); a seed
// of a searched grid whose point changed may not have been a search's
// nearest and must stay farther than every search's nearest. False for an
// incomplete footprint unless the nets are the same bits. O(net)
// comparisons plus the dirty points' supports and seeds.
bool footprint_holds(const SolveFootprint& footprint, const bspline::BSplineSurface& before,
                     const bspline::BSplineSurface& now);

}  // namespace linea::charline
