// The quality report of a character-line deformation (SPEC §3.8): deviations, counts, curvature.
#pragma once

#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/fdm/equilibrium.h"

namespace linea::charline {

struct LineReport {
  std::string name;
  bool limiting = false;
  int position_constraints = 0;
  int tangency_constraints = 0;
  double max_deviation = 0.0;       // absolute
  double relative_deviation = 0.0;  // max_deviation / diagonal
};

struct FeatureReport {
  std::vector<LineReport> lines;  // in plan order: the targets, then the limiting lines
  double diagonal = 0.0;          // of the original control net's bounding box
  int solve_iterations = 0;       // over all solves
  int adaptive_steps = 0;
  int constraints_added = 0;
  StopReason stop = StopReason::success;
  std::string stop_message;
  int free_nodes = 0;
  int fixed_nodes = 0;
  // Gaussian curvature range of the deformed surface over samples of the
  // deformation area (points with a degenerate tangent plane are skipped).
  double gaussian_min = 0.0;
  double gaussian_max = 0.0;
  double seconds = 0.0;  // wall time the caller measured
  int knots_added = 0;   // by apply_character_line's knot-insertion fallback (SPEC §3.9)
  // AdaptiveResult::amplification: how far the control points moved over
  // how far the constraint points had to (about 1 to 2 on a sane deformation).
  double amplification = 0.0;
};

// Collects the report; `samples_per_span` is sample_polygon's density for
// the curvature range.
FeatureReport make_report(const bspline::BSplineSurface& deformed, const FeaturePlan& plan,
                          const fdm::Equilibrium& equilibrium, const AdaptiveResult& adaptive,
                          double seconds, int samples_per_span = 4);

// A few human-readable lines (for logs and the future CLI).
std::string format_report(const FeatureReport& report);

}  // namespace linea::charline
