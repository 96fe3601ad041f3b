// The character-line feature: target and limiting lines as FDM constraints and fixed nodes.
// nodes.
#include "core/charline/character_line.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "core/charline/projection.h"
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
std::vector<LinePoint> distribute_named(const curves::Polyline& polyline, DistributionLaw law,
                                        int count, const std::string& line_name,
                                        const std::string& count_name) {
  try {
    return distribute(polyline, law, count);
  } catch (const Error& error) {
    std::string what = error.what();
    if (what.rfind("count: ", 0) == 0) fail(count_name + ": " + what.substr(7));
    if (what.rfind("polyline: ", 0) == 0) fail(line_name + ": " + what.substr(10));
    throw;
  }
}

std::string uv_text(double u, double v) {
  std::ostringstream out;
  out << "(" << u << ", " << v << ")";
  return out.str();
}

}  // namespace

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
                        double fraction, bool tangency) {
  const LinePoint lp = point_at_fraction(line.geometry, fraction);
  PlannedPoint result;
  result.fraction = lp.fraction;
  result.tangent = lp.tangent;
  SurfaceProjection projection;
  if (line.initial) {
    projection = project_point(surface, point_at_fraction(*line.initial, fraction).point);
  } else {
    projection = project_point(surface, lp.point);
  }
  result.u = projection.u;
  result.v = projection.v;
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
      result.normal = curves::normalized(n);
    }
  }
  return result;
}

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
    const TargetLine& t = feature.targets[k];
    const std::string prefix = "targets[" + std::to_string(k) + "].";
    if (!(t.relaxation >= 0.0 && t.relaxation < 0.5))
      fail(prefix + "relaxation: must be in [0, 0.5)");
    if (t.target.closed) fail(prefix + "target: must be an open polyline");
  }

  // The limiting line: closed, deduplicated closing point.
  curves::Polyline limit = feature.limiting.line;
  for (std::size_t k = 0; k < limit.points.size(); ++k) {
    if (!curves::is_finite(limit.points[k])) {
      fail("limiting.line: point " + std::to_string(k) + " is not finite");
    }
  }
  if (!limit.closed) {
    if (limit.points.size() >= 4 && limit.points.front() == limit.points.back()) {
      limit.points.pop_back();
      limit.closed = true;
    } else {
      fail("limiting.line: is not closed (set closed, or repeat the first point at the end)");
    }
  }
  if (limit.points.size() < 3) fail("limiting.line: needs at least 3 points");

  FeaturePlan plan;
  PlannedLine limiting;
  limiting.name = "limiting";
  limiting.limiting = true;
  limiting.geometry = limit;
  limiting.condition =
      feature.limiting.tangency ? Condition::position_tangency : Condition::position;
  const std::vector<LinePoint> limit_points = distribute_named(
      limit, feature.limiting.law, feature.limiting.count, "limiting.line", "limiting.count");
  for (const Vec3& p : limit.points) {
    const SurfaceProjection projection = project_point(surface, p);
    plan.area.push_back({projection.u, projection.v});
  }
  for (const LinePoint& lp : limit_points) {
    limiting.points.push_back(
        plan_point(surface, limiting, lp.fraction, feature.limiting.tangency));
  }

  for (std::size_t k = 0; k < feature.targets.size(); ++k) {
    const TargetLine& t = feature.targets[k];
    const std::string prefix = "targets[" + std::to_string(k) + "].";
    PlannedLine line;
    line.name = "target " + std::to_string(k);
    line.geometry = t.target;
    line.condition = t.condition;
    const std::vector<LinePoint> points =
        distribute_named(t.target, t.law, t.count, prefix + "target", prefix + "count");
    if (t.initial) {
      if (t.initial->closed) fail(prefix + "initial: must be an open polyline");
      // Validates the initial line the same way (its count is the target's).
      distribute_named(*t.initial, t.law, t.count, prefix + "initial", prefix + "count");
      line.initial = t.initial;
    }
    const int relaxed = static_cast<int>(std::floor(t.relaxation * t.count + 0.5));
    for (int j = 0; j < t.count; ++j) {
      const bool tangency =
          t.condition == Condition::position_tangency && j >= relaxed && j < t.count - relaxed;
      PlannedPoint p =
          plan_point(surface, line, points[static_cast<std::size_t>(j)].fraction, tangency);
      if (!inside_polygon(plan.area, p.u, p.v)) {
        fail(prefix + "target: constraint point " + std::to_string(j) +
             " at (u, v) = " + uv_text(p.u, p.v) + " lies outside the limiting line's area");
      }
      line.points.push_back(p);
    }
    plan.lines.push_back(std::move(line));
  }
  plan.lines.push_back(std::move(limiting));

  plan.fixed = fdm::fixed_outside_polygon(surface, plan.area, feature.influence_threshold);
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
      constraints.add_position(p.u, p.v, p.target, name);
      if (p.tangency) constraints.add_tangency(p.u, p.v, fdm::Plane{p.target, p.normal}, name);
    }
  }
  return constraints;
}

}  // namespace linea::charline
