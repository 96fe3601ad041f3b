// The character-line pipeline on a B-spline surface: plan, network, adaptive solve, refinement.
#include "core/charline/feature.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/bspline/knot_insertion.h"
#include "core/charline/workspace.h"
#include "core/error.h"
#include "core/fdm/equilibrium.h"

namespace linea::charline {

namespace {

std::vector<double> midpoints(const bspline::KnotVector& knots, double lo, double hi) {
  std::vector<double> result;
  const std::vector<double>& k = knots.knots();
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    if (k[i + 1] > k[i] && k[i] < hi && k[i + 1] > lo) result.push_back(0.5 * (k[i] + k[i + 1]));
  }
  return result;
}

double largest(const AdaptiveResult& adaptive) {
  double d = 0.0;
  for (const LineDeviation& x : adaptive.deviations) d = std::max(d, x.max_distance);
  return d;
}

// The solver's refusals of a constraint set ("constraints: over-constrained
// ...", dependent rows, rows only fixed nodes reach).
bool is_refusal(const Error& error) {
  return error.status() == Status::invalid_argument &&
         std::string(error.what()).rfind("constraints: ", 0) == 0;
}

// refine_area over the (u, v) box of the area's polygons together.
bspline::BSplineSurface refine_box_of(const bspline::BSplineSurface& surface,
                                    const fdm::ParamArea& area, int& added) {
  double u0 = area[0][0][0], u1 = u0, v0 = area[0][0][1], v1 = v0;
  for (const std::vector<fdm::ParamPoint>& polygon : area) {
    for (const fdm::ParamPoint& p : polygon) {
      u0 = std::min(u0, p[0]);
      u1 = std::max(u1, p[0]);
      v0 = std::min(v0, p[1]);
      v1 = std::max(v1, p[1]);
    }
  }
  return refine_area(surface, u0, u1, v0, v1, added);
}

bool wild(const AdaptiveResult& adaptive, const AdaptiveOptions& options) {
  return options.max_amplification > 0.0 && adaptive.amplification > options.max_amplification;
}

}  // namespace

bspline::BSplineSurface refine_area(const bspline::BSplineSurface& surface, double u0, double u1,
                                    double v0, double v1, int& added) {
  const std::vector<double> ku = midpoints(surface.knots_u(), u0, u1);
  const std::vector<double> kv = midpoints(surface.knots_v(), v0, v1);
  added = static_cast<int>(ku.size() + kv.size());
  bspline::BSplineSurface refined =
      ku.empty() ? surface : bspline::refine_knots(surface, bspline::Direction::u, ku);
  return kv.empty() ? refined : bspline::refine_knots(refined, bspline::Direction::v, kv);
}

CharacterLineResult apply_character_line(const bspline::BSplineSurface& surface,
                                         const CharacterLineFeature& feature,
                                         const AdaptiveOptions& options, int max_refinements) {
  if (max_refinements < 0) {
    throw Error(Status::invalid_argument, "max_refinements: must be >= 0");
  }
  const auto start = std::chrono::steady_clock::now();
  // The buffers kept with the surface; without a slot (or when another
  // thread holds it, see ScratchSlot) this call's own.
  bspline::ScratchSlot::Lease lease(surface.scratch_slot());
  Workspace own_workspace;
  Workspace& workspace = lease.held() ? lease.content<Workspace>() : own_workspace;
  std::optional<CharacterLineResult> best;
  bspline::BSplineSurface current = surface;
  int knots_added = 0;
  for (int refinement = 0;; ++refinement) {
    FeaturePlan plan = plan_feature(current, feature);
    const fdm::Equilibrium equilibrium(build_network(current, feature, plan));
    AdaptiveResult adaptive;
    try {
      adaptive = solve_adaptive(equilibrium, current, plan, options, &workspace);
    } catch (const Error& error) {
      // The first solve refused as over-constrained or rank deficient: the
      // area has too few free control points for the constraints, which is
      // what knot insertion remedies. Anything else, or no refinement left
      // and no earlier attempt, is the caller's error.
      if (!is_refusal(error) || (refinement >= max_refinements && !best)) throw;
      if (refinement >= max_refinements) break;
      int added = 0;
      current = refine_box_of(current, plan.area, added);
      if (added == 0) {
        if (!best) throw;
        break;
      }
      knots_added += added;
      continue;
    }
    bspline::BSplineSurface deformed = current.with_control_points(adaptive.solve.control_points);
    FeatureReport report = make_report(deformed, plan, equilibrium, adaptive, 0.0);
    report.knots_added = knots_added;
    // A sane attempt (within max_amplification) beats a wild one whatever
    // their deviations: a wild one meets the lines by swinging the net.
    const bool sane = !wild(adaptive, options);
    const bool better = !best || (sane && wild(best->adaptive, options)) ||
                        (sane == !wild(best->adaptive, options) &&
                         largest(adaptive) < largest(best->adaptive));
    const StopReason reason = adaptive.reason;
    fdm::ParamArea area = plan.area;
    if (better) {
      best = CharacterLineResult{current, std::move(deformed), std::move(plan), std::move(adaptive),
                                 std::move(report)};
    }
    if (reason != StopReason::no_progress || refinement >= max_refinements) break;
    int added = 0;
    current = refine_box_of(current, area, added);
    if (added == 0) break;
    knots_added += added;
  }
  best->report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  best->surface.share_scratch_of(surface);  // also after knot insertion
  return std::move(*best);
}

}  // namespace linea::charline
