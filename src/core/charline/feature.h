// The character-line pipeline on a B-spline surface: plan, network, adaptive solve, refinement.
#pragma once

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/report.h"

namespace linea::charline {

struct CharacterLineResult {
  // The surface the plan refers to: the input, or the input with knots
  // inserted in the area (the same shape, a finer net) after a fallback.
  bspline::BSplineSurface original;
  bspline::BSplineSurface surface;  // the deformed surface (original's knots and weights)
  FeaturePlan plan;                 // with the points the adaptive loop added
  AdaptiveResult adaptive;
  FeatureReport report;
};

// The knots that halve every non-empty span of `surface` meeting the
// parameter box [u0, u1] x [v0, v1], inserted in u and in v (the shape is
// unchanged). `added` receives the number of knots inserted.
bspline::BSplineSurface refine_area(const bspline::BSplineSurface& surface, double u0, double u1,
                                    double v0, double v1, int& added);

// plan_feature, build_network, one Equilibrium (Dl factored once), then
// solve_adaptive and make_report. Knot-insertion fallback (SPEC §3.9): when
// the adaptive loop stops with no_progress (the points cannot be made
// denser or the solver finds them over-constrained: the area has too few
// control points), the spans inside the limiting lines' (u, v) box are
// halved, the network is rebuilt and the feature solved again, at most
// `max_refinements` times; report.knots_added counts the knots. The best
// attempt (lowest largest deviation) is returned. `surface` is not changed;
// errors are those of the steps, thrown before anything is returned.
// The call's large scratch buffers (a Workspace) are kept in the surface's
// scratch slot when it has one (BSplineSurface::keep_scratch), so that a
// repeated call reuses them; the result's surface shares that slot.
CharacterLineResult apply_character_line(const bspline::BSplineSurface& surface,
                                         const CharacterLineFeature& feature,
                                         const AdaptiveOptions& options = {},
                                         int max_refinements = 2);

}  // namespace linea::charline
