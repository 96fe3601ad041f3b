// The character-line feature: target and limiting lines as FDM constraints and fixed nodes.
#include "core/charline/character_line.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/charline/projection.h"
#include "core/charline/solve_footprint.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::charline {

namespace {

using curves::dot;
using curves::sub;

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::invalid_argument, message);
}

// The distribution's own errors ("polyline: ...", "count: ...") renamed to
// the feature's parameter.
template <typename Distribute>
std::vector<LinePoint> renamed(Distribute&& run, const std::string& line_name,
                               const std::string& count_name) {
  try {
    return run();
  } catch (const Error& error) {
    std::string what = error.what();
    if (what.rfind("count: ", 0) == 0) fail(count_name + ": " + what.substr(7));
    if (what.rfind("tolerance: ", 0) == 0) fail(count_name + ": " + what.substr(11));
    if (what.rfind("polyline: ", 0) == 0) fail(line_name + ": " + what.substr(10));
    throw;
  }
}

std::vector<LinePoint> distribute_named(const curves::Polyline& polyline, DistributionLaw law,
                                        int count, const std::string& line_name,
                                        const std::string& count_name) {
  return renamed([&] { return distribute(polyline, law, count); }, line_name, count_name);
}

// The (u, v) a sliding line's previous solve gave at `fraction`: linear
// between the neighbouring settled points, the nearest one beyond the ends.
fdm::ParamPoint slid_at(const std::vector<SlidPoint>& slid, double fraction) {
  auto after = std::lower_bound(slid.begin(), slid.end(), fraction,
                                [](const SlidPoint& p, double f) { return p.fraction < f; });
  if (after == slid.begin()) return {after->u, after->v};
  if (after == slid.end()) return {slid.back().u, slid.back().v};
  const SlidPoint& before = *(after - 1);
  const double width = after->fraction - before.fraction;
  const double t = width > 0.0 ? (fraction - before.fraction) / width : 0.0;
  return {before.u + t * (after->u - before.u), before.v + t * (after->v - before.v)};
}

void check_target_settings(const TargetLine& t, const std::string& prefix) {
  if (!(t.relaxation >= 0.0 && t.relaxation < 0.5))
    fail(prefix + "relaxation: must be in [0, 0.5)");
  if (t.target.closed) fail(prefix + "target: must be an open polyline");
  if (!(std::isfinite(t.accuracy) && t.accuracy >= 0.0))
    fail(prefix + "accuracy: must be finite and >= 0 (0: use count)");
  const double right = 0.5 * std::acos(-1.0);
  for (const auto& [angle, name] : {std::pair<double, const char*>{t.twist_start, "twist_start"},
                                    std::pair<double, const char*>{t.twist_end, "twist_end"}}) {
    if (!(std::isfinite(angle) && std::abs(angle) < right))
      fail(prefix + name + ": must be a finite angle in (-pi/2, pi/2) radians");
    if (angle != 0.0 && t.condition != Condition::position_tangency)
      fail(prefix + name +
           ": a tangent-plane evolution law needs tangency on the target (position_tangency)");
  }
  for (std::size_t k = 0; k < t.slid.size(); ++k) {
    const SlidPoint& p = t.slid[k];
    if (!(std::isfinite(p.fraction) && std::isfinite(p.u) && std::isfinite(p.v)))
      fail(prefix + "slid: point " + std::to_string(k) + " is not finite");
    if (k > 0 && !(p.fraction >= t.slid[k - 1].fraction))
      fail(prefix + "slid: the points are not sorted by fraction");
  }
}

std::string uv_text(double u, double v) {
  std::ostringstream out;
  out << "(" << u << ", " << v << ")";
  return out.str();
}

}  // namespace

double twist_at(const PlannedLine& line, double fraction) {
  return line.twist_start + std::clamp(fraction, 0.0, 1.0) * (line.twist_end - line.twist_start);
}

bool inside_polygon(const std::vector<fdm::ParamPoint>& polygon, double u, double v) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
    const double ua = polygon[a][0], va = polygon[a][1];
    const double ub = polygon[b][0], vb = polygon[b][1];
    if ((va > v) != (vb > v) && u < (ub - ua) * (v - va) / (vb - va) + ua) inside = !inside;
  }
  return inside;
}

PlannedPoint plan_point(const bspline::BSplineSurface& surface, const PlannedLine& line,
                        double fraction, bool tangency, const ProjectionSeeds* seeds) {
  const auto project = [&](const Vec3& query) {
    return seeds ? seeds->project(query) : project_point(surface, query);
  };
  const LinePoint lp = point_at_fraction(line.geometry, fraction);
  PlannedPoint result;
  result.fraction = lp.fraction;
  result.tangent = lp.tangent;
  SurfaceProjection projection;
  if (!line.slid.empty()) {
    const fdm::ParamPoint uv = slid_at(line.slid, lp.fraction);
    projection.u = std::clamp(uv[0], surface.u_start(), surface.u_end());
    projection.v = std::clamp(uv[1], surface.v_start(), surface.v_end());
    projection.point = surface.point(projection.u, projection.v);
  } else if (line.initial) {
    projection = project(point_at_fraction(*line.initial, fraction).point);
  } else {
    projection = project(lp.point);
  }
  result.u = projection.u;
  result.v = projection.v;
  if (SolveFootprint* f = observed_footprint()) f->note_point(surface, result.u, result.v);
  if (line.sliding) {
    const std::optional<Vec3> n = surface.try_normal(result.u, result.v);
    if (!n) {
      fail(line.name + ": the surface has no tangent plane at (u, v) = " +
           uv_text(result.u, result.v) + " where a sliding point starts");
    }
    result.slide_normal = *n;
  }
  // A limiting line's points must stay exactly where the original surface
  // is, so their target is the surface point itself, not the (nearby) input.
  result.target = line.limiting ? projection.point : lp.point;
  result.tangency = tangency;
  if (tangency) {
    const Vec3 n0 = surface.normal(result.u, result.v);
    if (line.limiting) {
      result.normal = n0;
    } else {
      // The plane must contain the target's tangent: remove the normal's
      // component along it (the original normal, tilted as little as possible).
      const Vec3 n = curves::add_scaled(n0, lp.tangent, -dot(n0, lp.tangent));
      if (!(curves::norm(n) > 1e-9)) {
        fail(line.name + ": the target's tangent at fraction " + std::to_string(fraction) +
             " is along the surface normal; no tangent plane can contain it");
      }
      // The evolution law: the plane turns about the tangent (n is unit and
      // orthogonal to it, so Rodrigues' rotation keeps only two terms).
      const double angle = twist_at(line, result.fraction);
      const Vec3 unit = curves::normalized(n);
      result.normal = curves::normalized(curves::add_scaled(
          curves::scale(unit, std::cos(angle)), curves::cross(lp.tangent, unit), std::sin(angle)));
    }
  }
  return result;
}

namespace {

// One limiting line, checked (closed, deduplicated closing point) and
// planned; its (u, v) polygon is appended to `area`. Errors are named
// `prefix` + "line" / "count".
PlannedLine plan_limiting(const bspline::BSplineSurface& surface, const ProjectionSeeds& seeds,
                          const LimitingLine& input, const std::string& name,
                          const std::string& prefix, fdm::ParamArea& area) {
  curves::Polyline limit = input.line;
  for (std::size_t k = 0; k < limit.points.size(); ++k) {
    if (!curves::is_finite(limit.points[k])) {
      fail(prefix + "line: point " + std::to_string(k) + " is not finite");
    }
  }
  if (!limit.closed) {
    if (limit.points.size() >= 4 && limit.points.front() == limit.points.back()) {
      limit.points.pop_back();
      limit.closed = true;
    } else {
      fail(prefix + "line: is not closed (set closed, or repeat the first point at the end)");
    }
  }
  if (limit.points.size() < 3) fail(prefix + "line: needs at least 3 points");

  PlannedLine limiting;
  limiting.name = name;
  limiting.limiting = true;
  limiting.geometry = limit;
  limiting.condition = input.tangency ? Condition::position_tangency : Condition::position;
  const std::vector<LinePoint> limit_points =
      distribute_named(limit, input.law, input.count, prefix + "line", prefix + "count");
  std::vector<fdm::ParamPoint> polygon;
  for (const Vec3& p : limit.points) {
    const SurfaceProjection projection = seeds.project(p);
    polygon.push_back({projection.u, projection.v});
  }
  area.push_back(std::move(polygon));
  for (const LinePoint& lp : limit_points) {
    limiting.points.push_back(plan_point(surface, limiting, lp.fraction, input.tangency, &seeds));
  }
  return limiting;
}

}  // namespace

FeaturePlan plan_feature(const bspline::BSplineSurface& surface,
                         const CharacterLineFeature& feature) {
  if (feature.targets.empty()) fail("targets: at least one target line is needed");
  if (!(std::isfinite(feature.force_density) && feature.force_density > 0.0)) {
    fail("force_density: must be finite and > 0");
  }
  if (!(feature.influence_threshold >= 0.0 && feature.influence_threshold < 1.0)) {
    fail("influence_threshold: must be in [0, 1)");
  }
  if (feature.border_rows < 0) fail("border_rows: must be >= 0");
  for (std::size_t k = 0; k < feature.targets.size(); ++k) {
    check_target_settings(feature.targets[k], "targets[" + std::to_string(k) + "].");
  }

  FeaturePlan plan;
  // Every point of the plan is projected onto the same surface.
  const ProjectionSeeds seeds(surface);
  std::vector<PlannedLine> limiting;
  limiting.push_back(
      plan_limiting(surface, seeds, feature.limiting, "limiting", "limiting.", plan.area));
  for (std::size_t k = 0; k < feature.extra_limiting.size(); ++k) {
    limiting.push_back(plan_limiting(surface, seeds, feature.extra_limiting[k],
                                     "limiting " + std::to_string(k + 1),
                                     "extra_limiting[" + std::to_string(k) + "].", plan.area));
  }
  const char* area_name = limiting.size() == 1
                              ? "the limiting line's area"
                              : "the limiting lines' area (inside an odd number of them)";

  for (std::size_t k = 0; k < feature.targets.size(); ++k) {
    const TargetLine& t = feature.targets[k];
    const std::string prefix = "targets[" + std::to_string(k) + "].";
    PlannedLine line;
    line.name = "target " + std::to_string(k);
    line.geometry = t.target;
    line.condition = t.condition;
    line.sliding = t.sliding;
    line.slid = t.slid;
    line.twist_start = t.twist_start;
    line.twist_end = t.twist_end;
    const std::vector<LinePoint> points =
        t.accuracy > 0.0
            ? renamed(
                  [&] {
                    return distribute_to_accuracy(
                        t.target, t.law,
                        t.accuracy * curves::bounding_box_diagonal(surface.control_points()),
                        max_accuracy_points);
                  },
                  prefix + "target", prefix + "accuracy")
            : distribute_named(t.target, t.law, t.count, prefix + "target", prefix + "count");
    const int count = static_cast<int>(points.size());
    if (t.initial) {
      if (t.initial->closed) fail(prefix + "initial: must be an open polyline");
      // Validates the initial line the same way (its count is the target's).
      distribute_named(*t.initial, t.law, 2, prefix + "initial", prefix + "count");
      line.initial = t.initial;
    }
    const int relaxed = static_cast<int>(std::floor(t.relaxation * count + 0.5));
    for (int j = 0; j < count; ++j) {
      const bool tangency =
          t.condition == Condition::position_tangency && j >= relaxed && j < count - relaxed;
      PlannedPoint p =
          plan_point(surface, line, points[static_cast<std::size_t>(j)].fraction, tangency, &seeds);
      if (!fdm::inside_area(plan.area, {p.u, p.v})) {
        fail(prefix + "target: constraint point " + std::to_string(j) + " at (u, v) = " +
             uv_text(p.u, p.v) + " lies outside " + area_name);
      }
      line.points.push_back(p);
    }
    plan.lines.push_back(std::move(line));
  }
  for (PlannedLine& line : limiting) plan.lines.push_back(std::move(line));

  plan.fixed = fdm::fixed_outside_area(surface, plan.area, feature.influence_threshold);
  const int rows = feature.border_rows;
  for (int i = 0; i < surface.count_u(); ++i) {
    for (int j = 0; j < surface.count_v(); ++j) {
      if (i < rows || j < rows || i >= surface.count_u() - rows || j >= surface.count_v() - rows) {
        plan.fixed[static_cast<std::size_t>(surface.index(i, j))] = true;
      }
    }
  }
  return plan;
}

fdm::BarNetwork build_network(const bspline::BSplineSurface& surface,
                              const CharacterLineFeature& feature, const FeaturePlan& plan) {
  fdm::BarNetwork network(surface.count_u(), surface.count_v(), feature.topology,
                          feature.force_density);
  network.set_fixed(plan.fixed);
  return network;
}

fdm::ConstraintSet build_constraints(const FeaturePlan& plan) {
  fdm::ConstraintSet constraints;
  for (const PlannedLine& line : plan.lines) {
    for (std::size_t j = 0; j < line.points.size(); ++j) {
      const PlannedPoint& p = line.points[j];
      const std::string name = line.name + ", point " + std::to_string(j);
      if (line.sliding) {
        constraints.add_on_plane(p.u, p.v, fdm::Plane{p.target, p.slide_normal}, name);
      } else {
        constraints.add_position(p.u, p.v, p.target, name);
      }
      if (p.tangency) constraints.add_tangency(p.u, p.v, fdm::Plane{p.target, p.normal}, name);
    }
  }
  return constraints;
}

}  // namespace linea::charline
