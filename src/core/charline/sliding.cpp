// Sliding parametric points (SPEC §3.5): solve, re-project the targets onto the result, solve again.
#include "core/charline/sliding.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "core/charline/projection.h"
#include "core/error.h"

namespace linea::charline {

SlidingResult apply_sliding_character_line(const bspline::BSplineSurface& surface,
                                           const CharacterLineFeature& feature,
                                           const AdaptiveOptions& options, int max_refinements,
                                           const SlidingOptions& sliding) {
  if (sliding.max_rounds < 1) {
    throw Error(Status::invalid_argument, "sliding: max_rounds must be >= 1");
  }
  if (!(std::isfinite(sliding.tolerance) && sliding.tolerance > 0.0)) {
    throw Error(Status::invalid_argument, "sliding: tolerance must be finite and > 0");
  }
  const auto start = std::chrono::steady_clock::now();
  const bool any = std::any_of(feature.targets.begin(), feature.targets.end(),
                               [](const TargetLine& t) { return t.sliding; });
  CharacterLineFeature current = feature;
  std::optional<SlidingResult> best;
  int iterations = 0;
  for (int round = 1; round <= sliding.max_rounds; ++round) {
    CharacterLineResult result =
        apply_character_line(surface, current, options, max_refinements);
    iterations += result.report.solve_iterations;
    double gap = 0.0;
    for (std::size_t k = 0; any && k < current.targets.size(); ++k) {
      if (!current.targets[k].sliding) continue;
      std::vector<SlidPoint> slid;
      for (const PlannedPoint& p : result.plan.lines[k].points) {
        const SurfaceProjection on = project_point_from(result.surface, p.target, p.u, p.v);
        gap = std::max(gap, on.distance);
        slid.push_back({p.fraction, on.u, on.v});
      }
      current.targets[k].slid = std::move(slid);
    }
    const bool settled = gap <= sliding.tolerance * result.report.diagonal;
    if (!best || gap < best->largest_gap) {
      best = SlidingResult{std::move(result), round, gap, settled};
    }
    best->rounds = round;
    if (settled) break;
  }
  best->result.report.solve_iterations = iterations;
  best->result.report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::move(*best);
}

}  // namespace linea::charline
