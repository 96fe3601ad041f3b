// Boehm knot insertion and knot refinement of a BSplineSurface in u or v; the shape is unchanged.
#pragma once

#include <vector>

#include "core/bspline/bspline_surface.h"

namespace linea::bspline {

enum class Direction { u, v };

// The surface with `knot` inserted `times` more times into the knot vector
// of `direction` (The NURBS Book A5.1 applied to every row or column of the
// net, in homogeneous coordinates for NURBS). It evaluates to the same
// surface, up to rounding. The knot must be strictly inside the domain and
// its multiplicity after insertion at most the degree; times >= 1. Errors:
// Error(invalid_argument / out_of_range) "knot: ..." or "times: ...".
BSplineSurface insert_knot(const BSplineSurface& surface, Direction direction, double knot,
                           int times = 1);

// Inserts every value of `knots` (any order; a value may repeat, each
// occurrence is one insertion) into the knot vector of `direction`. The same
// rules apply as for insert_knot, checked for the whole list before anything
// is done; errors name the list entry: "knots[3]: ...".
BSplineSurface refine_knots(const BSplineSurface& surface, Direction direction,
                            std::vector<double> knots);

}  // namespace linea::bspline
