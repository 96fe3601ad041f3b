// Auto-adaptive constraint insertion (SPEC §3.7): add points where the surface misses a line.
#include "core/charline/adaptive.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "core/charline/projection.h"
#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::charline {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::success:
      return "success";
    case StopReason::no_progress:
      return "no_progress";
    case StopReason::max_steps:
      return "max_steps";
  }
  return "unknown";
}

namespace {

// curves::point_at_length(polyline, s) from the polyline's cumulative
// lengths, computed once per measured line instead of once per sample: the
// same arithmetic, so the same point.
Vec3 point_at_length(const curves::Polyline& polyline, const std::vector<double>& lengths,
                     double s) {
  const double total = lengths.back();
  const std::size_t segments = polyline.segment_count();
  if (segments == 0 || total == 0.0) return polyline.points.front();
  if (polyline.closed) {
    s = std::fmod(s, total);
    if (s < 0.0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  const auto it = std::upper_bound(lengths.begin() + 1, lengths.end(), s);
  const std::size_t segment =
      std::min<std::size_t>(static_cast<std::size_t>(it - lengths.begin()) - 1, segments - 1);
  const double span = lengths[segment + 1] - lengths[segment];
  const double t = span > 0.0 ? (s - lengths[segment]) / span : 0.0;
  return curves::lerp(polyline.points[segment],
                      polyline.points[(segment + 1) % polyline.points.size()], t);
}

// point_at_fraction(polyline, fraction) without the tangent (two more walks
// along the polyline) and the checks (the plan made them): the same point
// and fraction. `lengths` are the polyline's cumulative lengths.
LinePoint sample_at(const curves::Polyline& polyline, const std::vector<double>& lengths,
                    double fraction) {
  LinePoint sample;
  sample.fraction =
      polyline.closed ? fraction - std::floor(fraction) : std::clamp(fraction, 0.0, 1.0);
  sample.point = point_at_length(polyline, lengths, sample.fraction * lengths.back());
  return sample;
}

}  // namespace

namespace {

// The measurement's Newton tolerance, relative to the domain: far below any
// deviation bound, far above round-off.
constexpr double kSettled = 1e-12;

// The foot point interpolated in fraction between the previous samples
// around `fraction` (tried one turn either way on a closed line); false when
// the previous measurement does not reach that far. `exact` is the index of
// the previous foot point taken as it is, or -1 for an interpolated one.
bool previous_foot(const std::vector<FootPoint>& feet, bool closed, double fraction, double& u,
                   double& v, std::ptrdiff_t& exact) {
  exact = -1;
  if (feet.empty()) return false;
  for (const double shift : {0.0, -1.0, 1.0}) {
    const double f = fraction + shift;
    if (f < feet.front().fraction || f > feet.back().fraction) {
      if (!closed) return false;
      continue;
    }
    const auto at = std::lower_bound(feet.begin(), feet.end(), f,
                                     [](const FootPoint& p, double x) { return p.fraction < x; });
    if (at == feet.begin() || at->fraction == f) {
      u = at->u;
      v = at->v;
      exact = at - feet.begin();
      return true;
    }
    const FootPoint& a = *(at - 1);
    const double t = (f - a.fraction) / (at->fraction - a.fraction);
    u = a.u + t * (at->u - a.u);
    v = a.v + t * (at->v - a.v);
    return true;
  }
  return false;
}

// Bit for bit (0.0 and -0.0 differ), as the inputs of a repeated
// projection must be.
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool on_boundary(const bspline::BSplineSurface& surface, const SurfaceProjection& p) {
  return p.u <= surface.u_start() || p.u >= surface.u_end() || p.v <= surface.v_start() ||
         p.v >= surface.v_end();
}

}  // namespace

LineDeviation measure_deviation(const bspline::BSplineSurface& deformed, const PlannedLine& line,
                                int samples_per_interval, const LineDeviation* previous,
                                const std::vector<PointBases>* previous_bases,
                                std::vector<PointBases>* bases) {
  if (bases != nullptr) bases->clear();
  LineDeviation result;
  const std::size_t n = line.points.size();
  if (n == 0) return result;
  if (line.geometry.points.empty()) {
    throw Error(Status::invalid_argument, "line: point_at_length: the polyline has no points");
  }
  // length(geometry) is the last of them (the same sums).
  const std::vector<double> lengths = curves::cumulative_lengths(line.geometry);
  const std::size_t intervals = line.geometry.closed ? n : n - 1;
  result.feet.reserve(intervals * static_cast<std::size_t>(samples_per_interval + 1));
  if (bases != nullptr) bases->reserve(result.feet.capacity());
  const bool reuse = previous != nullptr && previous_bases != nullptr &&
                     previous_bases->size() == previous->feet.size();
  // The inputs of the projection of an interval's last sample: that sample
  // is usually the next interval's first (fa + (fb - fa) rounds to fb), and
  // a projection of the same inputs gives the same foot point, so the first
  // sample takes it again instead of evaluating it again (it read the same,
  // already noted, cells).
  struct LastProjection {
    bool valid = false;
    Vec3 query{};
    double u0 = 0.0, v0 = 0.0, cold_u = 0.0, cold_v = 0.0;
    bool warm = false;
    bool cold_tried = false;  // the cold start's result was compared too
    const PointBases* start = nullptr;
    SurfaceProjection projection;
  } last;
  for (std::size_t a = 0; a < intervals; ++a) {
    const PlannedPoint& p = line.points[a];
    const PlannedPoint& q = line.points[(a + 1) % n];
    double fa = p.fraction, fb = q.fraction;
    if (fb <= fa) fb += 1.0;  // the closing interval of a closed line
    IntervalDeviation interval;
    for (int s = 0; s <= samples_per_interval; ++s) {
      const double t = static_cast<double>(s) / samples_per_interval;
      const double fraction = fa + t * (fb - fa);
      const LinePoint sample = sample_at(line.geometry, lengths, fraction);
      const double cold_u = p.u + t * (q.u - p.u), cold_v = p.v + t * (q.v - p.v);
      double u0 = cold_u, v0 = cold_v;
      std::ptrdiff_t exact = -1;
      const bool warm = previous != nullptr && previous_foot(previous->feet, line.geometry.closed,
                                                             fraction, u0, v0, exact);
      const PointBases* start = warm && reuse && exact >= 0
                                    ? &(*previous_bases)[static_cast<std::size_t>(exact)]
                                    : nullptr;
      const bool same_as_last =
          s == 0 && last.valid && same_bits(last.query, sample.point) && same_bits(last.u0, u0) &&
          same_bits(last.v0, v0) && last.warm == warm && last.start == start &&
          (!last.cold_tried || (same_bits(last.cold_u, cold_u) && same_bits(last.cold_v, cold_v)));
      SurfaceProjection projection;
      if (same_as_last) {
        projection = last.projection;
        // The last entry's bases are those of this foot point.
        if (bases != nullptr) bases->push_back(bases->back());
      } else {
        PointBases* end = bases != nullptr ? &bases->emplace_back() : nullptr;
        projection = project_point_from(deformed, sample.point, u0, v0, kSettled, start, end);
        const bool cold_tried = warm && (!projection.converged || on_boundary(deformed, projection));
        if (cold_tried) {
          PointBases cold_end;
          const SurfaceProjection cold =
              project_point_from(deformed, sample.point, cold_u, cold_v, kSettled, nullptr,
                                 end != nullptr ? &cold_end : nullptr);
          if (cold.distance < projection.distance) {
            projection = cold;
            if (end != nullptr) *end = cold_end;
          }
        }
        if (s == samples_per_interval) {
          last = {true, sample.point, u0, v0, cold_u, cold_v, warm, cold_tried, start, projection};
        }
      }
      result.feet.push_back({fraction, projection.u, projection.v});
      if (projection.distance > interval.max_distance) {
        interval.max_distance = projection.distance;
        interval.worst_fraction = sample.fraction;
      }
    }
    if (interval.max_distance > result.max_distance) {
      result.max_distance = interval.max_distance;
      result.worst_fraction = interval.worst_fraction;
    }
    result.intervals.push_back(interval);
  }
  return result;
}

namespace {

double largest(const std::vector<LineDeviation>& deviations) {
  double d = 0.0;
  for (const LineDeviation& x : deviations) d = std::max(d, x.max_distance);
  return d;
}

// `previous` is the last measurement (empty before the first): each line
// starts from its foot points, with their bases in `workspace.bases` (every
// deformed surface of the loop has the knots of the original), which then
// become those of this measurement. The two sets of bases swap places, so
// their memory serves every measurement.
std::vector<LineDeviation> measure_all(const bspline::BSplineSurface& deformed,
                                       const FeaturePlan& plan, int samples, Workspace& workspace,
                                       const std::vector<LineDeviation>& previous = {}) {
  std::vector<LineDeviation> result;
  const LineBases& bases = workspace.bases;
  LineBases& next = workspace.next_bases;
  next.resize(plan.lines.size());  // each filled afresh by measure_deviation
  for (std::size_t i = 0; i < plan.lines.size(); ++i) {
    const bool warm = i < previous.size();
    result.push_back(measure_deviation(deformed, plan.lines[i], samples,
                                       warm ? &previous[i] : nullptr,
                                       warm && i < bases.size() ? &bases[i] : nullptr, &next[i]));
  }
  workspace.bases.swap(next);
  return result;
}

std::string sci(double x) {
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << x;
  return out.str();
}

// Inserts a point at `fraction` into the line's sorted points; false when a
// point is already there (the worst sample is a constraint point: adding it
// again would be a redundant row and cannot help).
bool insert_point(const bspline::BSplineSurface& original, const ProjectionSeeds& seeds,
                  PlannedLine& line, double fraction, double min_spacing) {
  auto& pts = line.points;
  auto at = std::lower_bound(pts.begin(), pts.end(), fraction,
                             [](const PlannedPoint& p, double f) { return p.fraction < f; });
  const double gap = 1e-9;
  if (at != pts.end() && std::abs(at->fraction - fraction) < gap) return false;
  if (at != pts.begin() && std::abs((at - 1)->fraction - fraction) < gap) return false;
  // Tangency where the neighbours have it, so relaxed ends stay relaxed.
  const PlannedPoint& before = at == pts.begin() ? pts.back() : *(at - 1);
  const PlannedPoint& after = at == pts.end() ? pts.front() : *at;
  const bool tangency = before.tangency && after.tangency;
  const PlannedPoint p = plan_point(original, line, fraction, tangency, &seeds);
  // The local knot span: refined areas allow denser points.
  const auto& ku = original.knots_u();
  const auto& kv = original.knots_v();
  const int su = ku.find_span(p.u, "u"), sv = kv.find_span(p.v, "v");
  const double span =
      0.5 * ((ku[static_cast<std::size_t>(su + 1)] - ku[static_cast<std::size_t>(su)]) +
             (kv[static_cast<std::size_t>(sv + 1)] - kv[static_cast<std::size_t>(sv)]));
  for (const PlannedPoint* q : {&before, &after}) {
    if (std::hypot(p.u - q->u, p.v - q->v) < min_spacing * span) return false;
  }
  pts.insert(at, p);
  return true;
}

// The farthest any constraint point must move: from the original surface
// point to its target.
double largest_demand(const bspline::BSplineSurface& original, const FeaturePlan& plan) {
  double d = 0.0;
  for (const PlannedLine& line : plan.lines) {
    for (const PlannedPoint& p : line.points) {
      const Vec3 at = original.point(p.u, p.v);
      d = std::max(d, std::sqrt((at[0] - p.target[0]) * (at[0] - p.target[0]) +
                                (at[1] - p.target[1]) * (at[1] - p.target[1]) +
                                (at[2] - p.target[2]) * (at[2] - p.target[2])));
    }
  }
  return d;
}

double amplification(const fdm::SolveResult& solve, double demand) {
  return demand > 0.0 ? solve.max_free_change / demand : 0.0;
}

bool too_wild(double amplification, const AdaptiveOptions& options) {
  return options.max_amplification > 0.0 && amplification > options.max_amplification;
}

std::string wild_message(double amplification, const AdaptiveOptions& options) {
  return "the control points move " + sci(amplification) +
         " times as far as the constraint points must (more than max_amplification " +
         sci(options.max_amplification) +
         "): the constraints are denser than the free control points can follow";
}

}  // namespace

AdaptiveResult solve_adaptive(const fdm::Equilibrium& equilibrium,
                              const bspline::BSplineSurface& original, FeaturePlan& plan,
                              const AdaptiveOptions& options, Workspace* kept_workspace) {
  if (!(std::isfinite(options.epsilon_max) && options.epsilon_max > 0.0)) {
    throw Error(Status::invalid_argument, "options: epsilon_max must be finite and > 0");
  }
  if (options.max_steps < 0)
    throw Error(Status::invalid_argument, "options: max_steps must be >= 0");
  if (!(options.min_spacing >= 0.0 && std::isfinite(options.min_spacing))) {
    throw Error(Status::invalid_argument, "options: min_spacing must be finite and >= 0");
  }
  if (!(options.max_amplification >= 0.0 && std::isfinite(options.max_amplification))) {
    throw Error(Status::invalid_argument, "options: max_amplification must be finite and >= 0");
  }
  if (options.patience < 0) throw Error(Status::invalid_argument, "options: patience must be >= 0");
  if (options.samples_per_interval < 1) {
    throw Error(Status::invalid_argument, "options: samples_per_interval must be >= 1");
  }
  AdaptiveResult result;
  result.diagonal = curves::bounding_box_diagonal(original.control_points());
  result.epsilon = options.epsilon_max * result.diagonal;
  Workspace own_workspace;
  Workspace& workspace = kept_workspace != nullptr ? *kept_workspace : own_workspace;
  // Every solve keeps the points of the previous one: their Dl⁻¹ solves are reused.
  fdm::Responses responses(&workspace.fdm);

  result.solve = fdm::solve(equilibrium, original, build_constraints(plan), options.solve,
                            &responses, &workspace.fdm);
  result.total_iterations = result.solve.iterations;
  result.deviations = measure_all(original.with_control_points(result.solve.control_points), plan,
                                  options.samples_per_interval, workspace);
  double demand = largest_demand(original, plan);
  result.amplification = amplification(result.solve, demand);
  if (too_wild(result.amplification, options)) {
    result.reason = StopReason::no_progress;
    result.message = "no progress: " + wild_message(result.amplification, options);
    return result;
  }

  // The best state so far: insertions may make things worse for a step or
  // two (a new constraint point pulls the net into a new "tent" before its
  // neighbours follow), so up to options.patience steps without a new best
  // are tolerated; the loop then falls back to the best plan.
  FeaturePlan best_plan = plan;
  AdaptiveResult best = result;
  int stalled = 0;
  int steps = 0;
  // The inserted points are planned on `original`: one seed grid for all.
  std::optional<ProjectionSeeds> seeds;
  int added_total = 0;
  while (true) {
    const double current = largest(result.deviations);
    if (current <= result.epsilon) {
      best = result;
      best_plan = plan;
      best.reason = StopReason::success;
      best.message = "every line is within " + sci(options.epsilon_max) +
                     " of the diagonal (largest deviation " + sci(current / result.diagonal) +
                     ") after " + std::to_string(steps) + " insertion step(s)";
      break;
    }
    if (steps >= options.max_steps) {
      best.reason = StopReason::max_steps;
      best.message = "stopped after the maximum of " + std::to_string(options.max_steps) +
                     " insertion step(s) with a largest relative deviation of " +
                     sci(largest(best.deviations) / result.diagonal) + " > " +
                     sci(options.epsilon_max);
      break;
    }
    int added = 0;
    for (std::size_t i = 0; i < plan.lines.size(); ++i) {
      // Every interval over the bound gets a point: one point per line and
      // step converges far more slowly and oscillates more.
      for (const IntervalDeviation& interval : result.deviations[i].intervals) {
        if (interval.max_distance <= result.epsilon) continue;
        if (!seeds) seeds.emplace(original);
        if (insert_point(original, *seeds, plan.lines[i], interval.worst_fraction,
                         options.min_spacing))
          ++added;
      }
    }
    if (added == 0) {
      best.reason = StopReason::no_progress;
      best.message =
          "no progress: no point can be added (the worst samples are constraint "
          "points or closer than min_spacing to one; largest "
          "relative deviation " +
          sci(largest(best.deviations) / result.diagonal) + ")";
      break;
    }
    fdm::SolveResult next;
    try {
      next = fdm::solve(equilibrium, original, build_constraints(plan), options.solve, &responses,
                        &workspace.fdm);
    } catch (const Error& error) {
      best.reason = StopReason::no_progress;
      // The solver's sentence lists every dependent constraint; the start
      // of it says enough here.
      std::string why = error.what();
      if (why.size() > 240) why = why.substr(0, 240) + "...";
      best.message = "no progress: the solver refused the added constraints (" + why + ")";
      break;
    }
    if (!next.converged) {
      best.reason = StopReason::no_progress;
      best.message = "no progress: the solve with the added constraints did not converge";
      break;
    }
    ++steps;
    added_total += added;
    result.total_iterations += next.iterations;
    best.total_iterations = result.total_iterations;
    demand = largest_demand(original, plan);
    const double next_amplification = amplification(next, demand);
    if (too_wild(next_amplification, options)) {
      best.reason = StopReason::no_progress;
      best.message = "no progress: with the added constraints " +
                     wild_message(next_amplification, options) + "; largest relative deviation " +
                     sci(largest(best.deviations) / result.diagonal);
      break;
    }
    result.amplification = next_amplification;
    result.deviations = measure_all(original.with_control_points(next.control_points), plan,
                                    options.samples_per_interval, workspace, result.deviations);
    result.solve = std::move(next);
    result.steps = steps;
    result.constraints_added = added_total;
    if (largest(result.deviations) < largest(best.deviations)) {
      best = result;
      best_plan = plan;
      stalled = 0;
    } else if (++stalled > options.patience) {
      best.reason = StopReason::no_progress;
      best.message = "no progress: " + std::to_string(stalled) +
                     " insertion step(s) in a row did not lower the largest relative deviation "
                     "below " +
                     sci(largest(best.deviations) / result.diagonal);
      break;
    }
  }
  best.total_iterations = result.total_iterations;
  best.steps_tried = steps;
  plan = std::move(best_plan);
  result = std::move(best);
  return result;
}

}  // namespace linea::charline
