// The adaptive character-line loop and its report on the limit surface of a control mesh.
#include "core/subdiv_charline/subdiv_character_line.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/charline/distribution.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"
#include "core/subdiv_charline/mesh_equilibrium.h"
#include "core/subdiv_charline/subdiv_solve.h"

namespace linea::subdiv_charline {

namespace {

using charline::StopReason;

double worst(const std::vector<charline::LineDeviation>& deviations) {
  double d = 0.0;
  for (const auto& line : deviations) d = std::max(d, line.max_distance);
  return d;
}

std::vector<charline::LineDeviation> measure_all(const LimitModel& model, const SubdivPlan& plan,
                                                 const std::vector<double>& positions,
                                                 int samples_per_interval, SolveFootprint* footprint) {
  LimitProjector deformed(model.stencils, positions);
  deformed.observe(footprint);
  std::vector<charline::LineDeviation> out;
  for (const SubdivLine& line : plan.lines)
    out.push_back(measure_subdiv_deviation(model, deformed, line, samples_per_interval));
  return out;
}

double mean_free_edge(const MeshEquilibrium& eq, const std::vector<double>& positions) {
  double sum = 0.0;
  int count = 0;
  for (const fdm::Bar& bar : eq.bars()) {
    if (eq.free_slot(bar.first) < 0 && eq.free_slot(bar.second) < 0) continue;
    double d2 = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      const double e = positions[3 * static_cast<std::size_t>(bar.first) + c] -
                       positions[3 * static_cast<std::size_t>(bar.second) + c];
      d2 += e * e;
    }
    sum += std::sqrt(d2);
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

// Inserts a point at `fraction` unless it would come closer than `spacing`
// (on the original surface) to a neighbouring constraint point.
bool insert_point(const LimitModel& model, SubdivLine& line, double fraction, double spacing) {
  auto& points = line.points;
  auto at = std::lower_bound(points.begin(), points.end(), fraction,
                             [](const SubdivPoint& p, double f) { return p.fraction < f; });
  const SubdivPoint* before = at != points.begin() ? &*(at - 1) : (line.geometry.closed ? &points.back() : nullptr);
  const SubdivPoint* after = at != points.end() ? &*at : (line.geometry.closed ? &points.front() : nullptr);
  const bool tangency = before && after && before->tangency && after->tangency;
  SubdivPoint p = plan_subdiv_point(model, line, fraction, tangency);
  const Vec3 here = model.original.point(p.where);
  for (const SubdivPoint* q : {before, after}) {
    if (q == nullptr) continue;
    if (std::abs(q->fraction - p.fraction) < 1e-9) return false;
    if (curves::distance(here, model.original.point(q->where)) < spacing) return false;
  }
  points.insert(at, p);
  return true;
}

void gaussian_range(const LimitModel& model, const SubdivPlan& plan,
                    const std::vector<double>& positions, charline::FeatureReport& report) {
  constexpr int samples = 4;
  bool any = false;
  for (int f = 0; f < model.stencils.face_count(); ++f) {
    if (!model.stencils.has_limit(f)) continue;
    for (int a = 0; a <= samples; ++a) {
      for (int b = 0; b <= samples; ++b) {
        const LimitStencil s = model.stencils.stencil_second(
            {f, static_cast<double>(a) / samples, static_cast<double>(b) / samples});
        if (!plan.area.contains(apply(s.p, s.nodes, model.data.positions))) continue;
        const Vec3 du = apply(s.du, s.nodes, positions), dv = apply(s.dv, s.nodes, positions);
        const Vec3 n = subdiv::cross(du, dv);
        const double nn = subdiv::dot(n, n);
        if (!(nn > 1e-24)) continue;
        const Vec3 unit = subdiv::normalized(n);
        const double e = subdiv::dot(du, du), f1 = subdiv::dot(du, dv), g = subdiv::dot(dv, dv);
        const double l = subdiv::dot(apply(s.duu, s.nodes, positions), unit);
        const double m = subdiv::dot(apply(s.duv, s.nodes, positions), unit);
        const double nv = subdiv::dot(apply(s.dvv, s.nodes, positions), unit);
        const double k = (l * nv - m * m) / (e * g - f1 * f1);
        report.gaussian_min = any ? std::min(report.gaussian_min, k) : k;
        report.gaussian_max = any ? std::max(report.gaussian_max, k) : k;
        any = true;
      }
    }
  }
}

}  // namespace

charline::LineDeviation measure_subdiv_deviation(const LimitModel& model,
                                                 const LimitProjector& deformed,
                                                 const SubdivLine& line, int samples_per_interval) {
  charline::LineDeviation result;
  const std::size_t n = line.points.size();
  if (n == 0) return result;
  const std::size_t intervals = line.geometry.closed ? n : n - 1;
  for (std::size_t a = 0; a < intervals; ++a) {
    double fa = line.points[a].fraction, fb = line.points[(a + 1) % n].fraction;
    if (fb <= fa) fb += 1.0;  // the closing interval of a closed line
    charline::IntervalDeviation interval;
    for (int s = 0; s <= samples_per_interval; ++s) {
      double fraction = fa + (fb - fa) * s / samples_per_interval;
      if (line.geometry.closed && fraction >= 1.0) fraction -= 1.0;
      const Vec3 reference = line_reference(model, line, fraction);
      const double d = deformed.project(reference).distance;
      if (d > interval.max_distance) {
        interval.max_distance = d;
        interval.worst_fraction = fraction;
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

SubdivCharacterLineResult apply_subdiv_character_line(const mesh::MeshData& data,
                                                      const subdiv::SurfaceOptions& surface_options,
                                                      const charline::CharacterLineFeature& feature,
                                                      const charline::AdaptiveOptions& options,
                                                      SolveFootprint* footprint) {
  const auto start = std::chrono::steady_clock::now();
  if (!(std::isfinite(options.epsilon_max) && options.epsilon_max > 0.0))
    throw Error(Status::invalid_argument, "options: epsilon_max must be finite and > 0");
  if (options.max_steps < 0) throw Error(Status::invalid_argument, "options: max_steps must be >= 0");
  if (options.samples_per_interval < 1)
    throw Error(Status::invalid_argument, "options: samples_per_interval must be >= 1");
  if (options.patience < 0) throw Error(Status::invalid_argument, "options: patience must be >= 0");
  if (!(options.min_spacing >= 0.0 && std::isfinite(options.min_spacing)))
    throw Error(Status::invalid_argument, "options: min_spacing must be finite and >= 0");

  LimitModel model(data, surface_options);
  model.original.observe(footprint);
  SubdivPlan plan = plan_subdiv_feature(model, feature, footprint);
  const MeshEquilibrium equilibrium(static_cast<int>(data.vertex_count()), mesh_bars(data),
                                    feature.force_density, plan.fixed);
  if (equilibrium.free_count() == 0)
    throw Error(Status::invalid_argument,
                "limiting.line: its area frees no control vertex (no limit stencil reaches it)");

  SubdivConstraints constraints = build_subdiv_constraints(model, plan);
  if (constraints.set.row_count() > 3 * equilibrium.free_count()) {
    throw Error(Status::invalid_argument,
                "limiting.line: its area frees " + std::to_string(equilibrium.free_count()) +
                    " control vertices (" + std::to_string(3 * equilibrium.free_count()) +
                    " unknowns) for " + std::to_string(constraints.set.row_count()) +
                    " constraint equations; enclose more of the mesh or use fewer points");
  }
  const double epsilon = options.epsilon_max * plan.diagonal;
  // The B-spline guard's unit is a knot span; a Catmull-Clark face is one
  // bicubic span, but the guard at half an edge already blocks the points a
  // 1e-4 line needs on a unit grid (points at a tenth of an edge still
  // deform smoothly there): the unit is a quarter edge.
  constexpr double spacing_unit = 0.25;
  const double spacing =
      options.min_spacing * spacing_unit * mean_free_edge(equilibrium, data.positions);

  SubdivSolveResult best_solve =
      solve_subdiv(equilibrium, data.positions, constraints, options.solve, plan.diagonal);
  SubdivPlan best_plan = plan;
  std::vector<charline::LineDeviation> best_dev =
      measure_all(model, plan, best_solve.positions, options.samples_per_interval, footprint);
  int total_iterations = best_solve.iterations, steps = 0, best_steps = 0, added = 0,
      best_added = 0, stalled = 0;
  StopReason reason = StopReason::success;
  std::string message;
  std::vector<charline::LineDeviation> dev = best_dev;
  while (true) {
    if (worst(best_dev) <= epsilon) {
      reason = StopReason::success;
      message = "every line is within epsilon_max";
      break;
    }
    if (steps >= options.max_steps) {
      reason = StopReason::max_steps;
      message = "the step budget (" + std::to_string(options.max_steps) + ") ran out";
      break;
    }
    int inserted = 0;
    for (std::size_t i = 0; i < plan.lines.size(); ++i) {
      std::vector<double> fractions;
      for (const auto& interval : dev[i].intervals)
        if (interval.max_distance > epsilon) fractions.push_back(interval.worst_fraction);
      for (double f : fractions)
        if (insert_point(model, plan.lines[i], f, spacing)) ++inserted;
    }
    if (inserted == 0) {
      reason = StopReason::no_progress;
      message = "no point can be added: the worst samples are at or too close to constraint points";
      break;
    }
    ++steps;
    added += inserted;
    try {
      constraints = build_subdiv_constraints(model, plan);
      const SubdivSolveResult trial =
          solve_subdiv(equilibrium, data.positions, constraints, options.solve, plan.diagonal);
      total_iterations += trial.iterations;
      if (!trial.converged) {
        reason = StopReason::no_progress;
        message = "the solve with the added points did not converge";
        break;
      }
      dev = measure_all(model, plan, trial.positions, options.samples_per_interval, footprint);
      if (worst(dev) < worst(best_dev)) {
        best_solve = trial;
        best_plan = plan;
        best_dev = dev;
        best_steps = steps;
        best_added = added;
        stalled = 0;
      } else if (++stalled > options.patience) {
        reason = StopReason::no_progress;
        message = "no new best deviation in " + std::to_string(stalled) + " steps";
        break;
      }
    } catch (const Error& error) {
      reason = StopReason::no_progress;
      message = std::string("the solver refused the added points: ") + error.what();
      break;
    }
  }

  SubdivCharacterLineResult result;
  result.positions = std::move(best_solve.positions);
  result.plan = std::move(best_plan);
  result.deviations = std::move(best_dev);
  charline::FeatureReport& r = result.report;
  r.diagonal = result.plan.diagonal;
  for (std::size_t i = 0; i < result.plan.lines.size(); ++i) {
    const SubdivLine& line = result.plan.lines[i];
    charline::LineReport lr;
    lr.name = line.name;
    lr.limiting = line.limiting;
    for (const SubdivPoint& p : line.points) {
      ++lr.position_constraints;
      if (p.tangency) ++lr.tangency_constraints;
    }
    lr.max_deviation = result.deviations[i].max_distance;
    lr.relative_deviation = r.diagonal > 0.0 ? lr.max_deviation / r.diagonal : 0.0;
    r.lines.push_back(lr);
  }
  r.solve_iterations = total_iterations;
  r.adaptive_steps = best_steps;
  r.constraints_added = best_added;
  r.stop = reason;
  r.stop_message = message;
  if (footprint != nullptr) footprint->free_nodes = equilibrium.free_nodes();
  r.free_nodes = equilibrium.free_count();
  r.fixed_nodes = static_cast<int>(equilibrium.fixed_nodes().size());
  gaussian_range(model, result.plan, result.positions, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace linea::subdiv_charline
