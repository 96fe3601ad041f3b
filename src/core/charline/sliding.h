// Sliding parametric points (SPEC §3.5): solve, re-project the targets onto the result, solve again.
#pragma once

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/feature.h"

namespace linea::charline {

struct SlidingOptions {
  int max_rounds = 8;  // solves at most, the first included
  // A sliding line has settled when every constraint point's target is
  // within tolerance x the control net's diagonal of the deformed surface.
  double tolerance = 1e-9;
};

struct SlidingResult {
  CharacterLineResult result;  // the round with the smallest gap
  int rounds = 1;              // solves made
  double largest_gap = 0.0;    // absolute, over the sliding lines' constraint points
  bool settled = true;         // largest_gap within the tolerance
};

// apply_character_line for a feature whose target lines may slide. A
// sliding point is held on the plane through its target with the original
// normal (a first-order "the surface passes through the target"); after each
// solve every sliding target is projected onto the deformed surface
// (Newton from its (u, v)) and the feature is solved again from the
// original surface with the parametric points found (TargetLine::slid),
// until the targets lie on the surface. At a fixed point the projection
// direction is the deformed normal and the plane condition leaves no
// distance along it, so the surface contains the targets while no (u, v)
// was prescribed. Without sliding lines this is one apply_character_line.
// The report's time and solver iterations cover every round. Errors: those
// of apply_character_line (a point that slides out of the limiting line's
// area among them), and Error(invalid_argument) "sliding: ...".
SlidingResult apply_sliding_character_line(const bspline::BSplineSurface& surface,
                                           const CharacterLineFeature& feature,
                                           const AdaptiveOptions& options = {},
                                           int max_refinements = 2,
                                           const SlidingOptions& sliding = {});

}  // namespace linea::charline
