// Automatic fixing of the control points whose basis functions do not reach a deformation area.
#pragma once

#include <array>
#include <vector>

#include "core/bspline/bspline_surface.h"

namespace linea::fdm {

using ParamPoint = std::array<double, 2>;  // (u, v)

// A deformation area bounded by several closed parametric polygons: the
// region inside an odd number of them (even-odd rule), so a polygon inside
// another makes a hole and disjoint polygons make separate areas.
using ParamArea = std::vector<std::vector<ParamPoint>>;

// Is `p` inside an odd number of the area's polygons?
bool inside_area(const ParamArea& area, const ParamPoint& p);

// The largest value of each control point's basis function R_k (rational
// if the surface is) over the sample points: one value per node, in the
// net's flat order. A node whose function vanishes at every sample gets 0.
std::vector<double> max_influence(const bspline::BSplineSurface& surface,
                                  const std::vector<ParamPoint>& samples);

// Fixed flags (true = fixed) for a deformation area given by sample points:
// a node stays free when its basis function exceeds `threshold` at some
// sample. threshold = 0 is the binary support test (free iff R_k > 0
// somewhere in the area); a threshold > 0 also fixes the nodes whose
// influence on the area is too small to matter, keeping the deformation
// closer to the area (seed §4.2.2). Errors: Error(invalid_argument)
// "samples: ..." / "threshold: ..." (threshold must be in [0, 1)), and the
// surface's parameter errors prefixed "samples[K]: ".
std::vector<bool> fixed_outside_samples(const bspline::BSplineSurface& surface,
                                        const std::vector<ParamPoint>& samples,
                                        double threshold = 0.0);

// The same for a closed parametric polygon (vertices in order, at least 3,
// the last joined to the first; the region it encloses by the even-odd
// rule). With threshold = 0 the test is exact: node (i, j) is free iff the
// region meets the open support (u_i, u_{i+p+1}) x (v_j, v_{j+q+1}) of its
// basis function. With threshold > 0 the maximum is taken over samples of
// the region: `samples_per_span` x `samples_per_span` per knot-span cell
// inside the polygon, plus the polygon's edges at the same density.
std::vector<bool> fixed_outside_polygon(const bspline::BSplineSurface& surface,
                                        const std::vector<ParamPoint>& polygon,
                                        double threshold = 0.0, int samples_per_span = 8);

// The sample points fixed_outside_polygon uses for a threshold > 0.
std::vector<ParamPoint> sample_polygon(const bspline::BSplineSurface& surface,
                                       const std::vector<ParamPoint>& polygon,
                                       int samples_per_span = 8);

// fixed_outside_polygon and sample_polygon for an area of several polygons
// (the region by the even-odd rule; every polygon's edges are sampled).
// Errors name the polygon: "area: ..." (none), "area[K]: ..." (fewer than 3
// vertices), "area[K][J].u" / ".v" (outside the parameter domain).
std::vector<bool> fixed_outside_area(const bspline::BSplineSurface& surface, const ParamArea& area,
                                     double threshold = 0.0, int samples_per_span = 8);
std::vector<ParamPoint> sample_area(const bspline::BSplineSurface& surface, const ParamArea& area,
                                    int samples_per_span = 8);

}  // namespace linea::fdm
