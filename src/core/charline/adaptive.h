// Auto-adaptive constraint insertion (SPEC §3.7): add points where the surface misses a line.
// line.
#pragma once

#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/character_line.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/solver.h"

namespace linea::charline {

enum class StopReason {
  success,      // every line within epsilon_max
  no_progress,  // a step did not reduce the deviation, or could not be taken
  max_steps,    // the step budget ran out first
};
const char* stop_reason_name(StopReason reason);

struct AdaptiveOptions {
  // Relative to the bounding-box diagonal of the original control net.
  double epsilon_max = 1e-4;
  int max_steps = 20;             // 0 = measure only, never add points
  int samples_per_interval = 16;  // samples between two consecutive constraint points
  // Insertion steps in a row without a new best deviation before giving up.
  int patience = 3;
  // No point is added closer (in (u, v)) to a neighbouring constraint point
  // than min_spacing x the local knot span (mean of the u and v span widths): more points than a
  // span's few degrees of freedom can follow make the minimum-norm deformation oscillate wildly
  // between the lines while the lines themselves are met (seen on the Fig. 10 case). The remedy for
  // more accuracy is knot insertion (SPEC §3.9, apply_character_line), not more points. 0
  // disables the guard.
  double min_spacing = 0.5;
  fdm::SolveOptions solve;
};

// How far the deformed surface is from one line.
struct IntervalDeviation {
  double max_distance = 0.0;    // absolute
  double worst_fraction = 0.0;  // arc-length fraction of the worst sample
};
struct LineDeviation {
  double max_distance = 0.0;    // absolute, over the whole line
  double worst_fraction = 0.0;  // arc-length fraction of the worst sample
  // One entry per interval between consecutive constraint points.
  std::vector<IntervalDeviation> intervals;
};

// Samples the line's geometry samples_per_interval times between every two
// consecutive constraint points (ends included; for a closed line also from
// the last point round to the first) and projects each sample onto
// `deformed`, starting Newton from the (u, v) interpolated between the two
// points, which keeps it in the right valley and cheap.
LineDeviation measure_deviation(const bspline::BSplineSurface& deformed, const PlannedLine& line,
                                int samples_per_interval);

struct AdaptiveResult {
  fdm::SolveResult solve;                 // the accepted solve
  std::vector<LineDeviation> deviations;  // per plan line, for the accepted solve
  double diagonal = 0.0;                  // of the original control net
  double epsilon = 0.0;                   // epsilon_max x diagonal
  int steps = 0;                          // insertion steps up to the accepted state
  int steps_tried = 0;                    // insertion steps solved in all
  int constraints_added = 0;              // points added up to the accepted state
  int total_iterations = 0;               // solver iterations over all solves
  StopReason reason = StopReason::success;
  std::string message;  // one sentence saying why it stopped
};

// Solves the plan's constraints on `original` (its net must match the
// equilibrium's network), then, while some line deviates by more than
// epsilon, adds a constraint point at the worst sample of every interval
// (between two consecutive constraint points) that deviates by more than
// epsilon (of the line's kind: tangency where both neighbours have it) and solves again with
// the same Equilibrium: the free/fixed split does not change, so Dl stays
// factored. The best state seen (lowest largest deviation) is what is
// returned: the loop ends with no_progress after more than `patience`
// steps in a row without a new best, or when a step cannot be taken (the
// worst samples are already constraint points, the solver refuses the
// added rows as over-constrained, or does not converge). `plan` ends up
// with the points of the returned state. Errors: those of the
// first solve, and Error(invalid_argument) "options: ...".
AdaptiveResult solve_adaptive(const fdm::Equilibrium& equilibrium,
                              const bspline::BSplineSurface& original, FeaturePlan& plan,
                              const AdaptiveOptions& options = {});

}  // namespace linea::charline
