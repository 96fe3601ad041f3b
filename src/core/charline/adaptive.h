// Auto-adaptive constraint insertion (SPEC §3.7): add points where the surface misses a line.
#pragma once

#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/character_line.h"
#include "core/charline/projection.h"
#include "core/charline/workspace.h"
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
  // than min_spacing x the local knot span (mean of the u and v span widths).
  // Off by default: a spacing rule only guesses how many points the net can
  // follow, and on a refined net it blocks points the net follows well (the
  // Fig. 10 case stalled at about one point per span); max_amplification
  // measures it instead.
  double min_spacing = 0.0;
  // The largest amplification a solve may have: how far its control points
  // move relative to the farthest a constraint point must move (see
  // AdaptiveResult::amplification). A surface point is a convex combination
  // of control points, so meeting a line moves the net about as far as the
  // line asks (1 to 2 times on smooth deformations); when the constraints
  // are denser than the net's free control points can follow, the minimum-norm
  // solve still meets them but swings the net many times farther between the
  // lines. A solve above the bound is refused like an over-constrained one
  // (no_progress), which is apply_character_line's cue to insert knots.
  // 0 disables the guard.
  double max_amplification = 4.0;
  fdm::SolveOptions solve;
};

// How far the deformed surface is from one line.
struct IntervalDeviation {
  double max_distance = 0.0;    // absolute
  double worst_fraction = 0.0;  // arc-length fraction of the worst sample
};
// Where a sample of the line landed on the surface; fraction is unwrapped
// (a closed line's closing interval runs past 1), so samples are sorted.
struct FootPoint {
  double fraction = 0.0;
  double u = 0.0;
  double v = 0.0;
};
struct LineDeviation {
  double max_distance = 0.0;    // absolute, over the whole line
  double worst_fraction = 0.0;  // arc-length fraction of the worst sample
  // One entry per interval between consecutive constraint points.
  std::vector<IntervalDeviation> intervals;
  // Every sample's foot point, in order: the next measurement starts there.
  std::vector<FootPoint> feet;
};

// Samples the line's geometry samples_per_interval times between every two
// consecutive constraint points (ends included; for a closed line also from
// the last point round to the first) and projects each sample onto
// `deformed`, starting Newton from the (u, v) interpolated between the two
// points, which keeps it in the right valley and cheap. Newton stops once
// its step is below 1e-12 of the domain or can no longer lower the squared
// distance by more than its rounding (the distance is settled long before
// round-off). With `previous` (a measurement of the same line on a
// nearby surface, e.g. the previous adaptive step) each sample starts from
// the foot point interpolated between the previous samples around it
// instead; where that Newton does not converge or ends on the domain
// boundary, the start between the two points is tried as well and the
// nearer foot point kept. `bases`, when given, receives the surface bases
// at every foot point (one per entry of the result's feet); with
// `previous_bases` (those of `previous`, on a surface with the same knots)
// a sample that starts exactly at a previous foot point takes them instead
// of computing them again. The result is the same with or without them.
LineDeviation measure_deviation(const bspline::BSplineSurface& deformed, const PlannedLine& line,
                                int samples_per_interval, const LineDeviation* previous = nullptr,
                                const std::vector<PointBases>* previous_bases = nullptr,
                                std::vector<PointBases>* bases = nullptr);

struct AdaptiveResult {
  fdm::SolveResult solve;                 // the accepted solve
  std::vector<LineDeviation> deviations;  // per plan line, for the accepted solve
  double diagonal = 0.0;                  // of the original control net
  double epsilon = 0.0;                   // epsilon_max x diagonal
  int steps = 0;                          // insertion steps up to the accepted state
  int steps_tried = 0;                    // insertion steps solved in all
  int constraints_added = 0;              // points added up to the accepted state
  int total_iterations = 0;               // solver iterations over all solves
  // Of the accepted solve: its largest free control-point displacement over
  // the largest distance from a constraint point's target to the original
  // surface point it pairs with (0 when no point has to move).
  double amplification = 0.0;
  StopReason reason = StopReason::success;
  std::string message;  // one sentence saying why it stopped
};

// Solves the plan's constraints on `original` (its net must match the
// equilibrium's network), then, while some line deviates by more than
// epsilon, adds a constraint point at the worst sample of every interval
// (between two consecutive constraint points) that deviates by more than
// epsilon (of the line's kind: tangency where both neighbours have it) and solves again with
// the same Equilibrium: the free/fixed split does not change, so Dl stays
// factored. A solve whose amplification exceeds options.max_amplification
// is refused (the first one too: the loop then stops at once with
// no_progress and that state). The best state seen (lowest largest deviation) is what is
// returned: the loop ends with no_progress after more than `patience`
// steps in a row without a new best, or when a step cannot be taken (the
// worst samples are already constraint points, the solver refuses the
// added rows as over-constrained, or does not converge). `plan` ends up
// with the points of the returned state. Errors: those of the
// first solve, and Error(invalid_argument) "options: ...". `workspace`,
// when given, holds the loop's large scratch buffers (kept by the caller
// between calls); the result does not depend on it.
AdaptiveResult solve_adaptive(const fdm::Equilibrium& equilibrium,
                              const bspline::BSplineSurface& original, FeaturePlan& plan,
                              const AdaptiveOptions& options = {},
                              Workspace* workspace = nullptr);

}  // namespace linea::charline
