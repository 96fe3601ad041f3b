// Planning a character line on a control mesh: validation, projections, area and support test.
#include "core/subdiv_charline/subdiv_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/charline/distribution.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::subdiv_charline {

namespace {

using curves::add_scaled;
using curves::dot;
using curves::norm;
using curves::sub;

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::invalid_argument, message);
}

std::vector<charline::LinePoint> distribute_named(const curves::Polyline& polyline,
                                                  charline::DistributionLaw law, int count,
                                                  const std::string& line_name,
                                                  const std::string& count_name) {
  try {
    return charline::distribute(polyline, law, count);
  } catch (const Error& error) {
    const std::string what = error.what();
    if (what.rfind("count: ", 0) == 0) fail(count_name + ": " + what.substr(7));
    if (what.rfind("polyline: ", 0) == 0) fail(line_name + ": " + what.substr(10));
    throw;
  }
}

std::string xyz(const Vec3& p) {
  std::ostringstream out;
  out << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return out.str();
}


AreaPolygon make_area(const std::vector<Vec3>& polygon, const std::string& line_name) {
  AreaPolygon area;
  Vec3 n{0.0, 0.0, 0.0};
  for (std::size_t a = 0; a < polygon.size(); ++a) {
    const Vec3& p = polygon[a];
    const Vec3& q = polygon[(a + 1) % polygon.size()];
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    for (std::size_t c = 0; c < 3; ++c) area.centre[c] += p[c] / static_cast<double>(polygon.size());
  }
  if (!(norm(n) > 0.0)) fail(line_name + ": encloses no area on the surface");
  area.normal = curves::normalized(n);
  const Vec3 seed = std::abs(area.normal[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  area.axis_u = curves::normalized(subdiv::cross(area.normal, seed));
  area.axis_v = subdiv::cross(area.normal, area.axis_u);
  for (const Vec3& p : polygon) {
    const Vec3 d = sub(p, area.centre);
    area.polygon.push_back({dot(d, area.axis_u), dot(d, area.axis_v)});
    area.radius = std::max(area.radius, norm(d));
  }
  return area;
}

}  // namespace

double bounding_diagonal(const std::vector<double>& positions) {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-lo[0], -lo[1], -lo[2]};
  for (std::size_t k = 0; k + 2 < positions.size(); k += 3) {
    for (std::size_t c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], positions[k + c]);
      hi[c] = std::max(hi[c], positions[k + c]);
    }
  }
  return norm(sub(hi, lo));
}

bool AreaTest::contains(const Vec3& point) const {
  bool inside = false;
  for (const AreaPolygon& part : parts) inside = inside != part.contains(point);
  return inside;
}

bool AreaPolygon::contains(const Vec3& point) const {
  const Vec3 d = sub(point, centre);
  if (std::abs(dot(d, normal)) > radius) return false;
  const double u = dot(d, axis_u), v = dot(d, axis_v);
  bool inside = false;
  for (std::size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++) {
    const double ua = polygon[a][0], va = polygon[a][1];
    const double ub = polygon[b][0], vb = polygon[b][1];
    if ((va > v) != (vb > v) && u < (ub - ua) * (v - va) / (vb - va) + ua) inside = !inside;
  }
  return inside;
}

LimitModel::LimitModel(const mesh::MeshData& mesh_data, const subdiv::SurfaceOptions& options)
    : data(mesh_data), stencils(data, options), original(stencils, data.positions) {}

Vec3 line_reference(const LimitModel& model, const SubdivLine& line, double fraction) {
  const Vec3 p = charline::point_at_fraction(line.geometry, fraction).point;
  return line.limiting ? model.original.project(p).point : p;
}

SubdivPoint plan_subdiv_point(const LimitModel& model, const SubdivLine& line, double fraction,
                              bool tangency) {
  const charline::LinePoint lp = charline::point_at_fraction(line.geometry, fraction);
  const Vec3 source =
      line.initial ? charline::point_at_fraction(*line.initial, fraction).point : lp.point;
  const LimitProjection projection = model.original.project(source);
  SubdivPoint result;
  result.fraction = lp.fraction;
  result.where = projection.where;
  // A limiting line's points stay exactly on the original limit surface.
  result.target = line.limiting ? projection.point : lp.point;
  result.tangency = tangency;
  if (tangency) {
    const LimitStencil s = model.stencils.stencil(projection.where);
    const Vec3 du = apply(s.du, s.nodes, model.data.positions);
    const Vec3 dv = apply(s.dv, s.nodes, model.data.positions);
    const Vec3 n0 = curves::normalized(subdiv::cross(du, dv));
    if (line.limiting) {
      result.normal = n0;
    } else {
      // The plane must contain the target's tangent: the original normal,
      // tilted as little as possible.
      const Vec3 n = add_scaled(n0, lp.tangent, -dot(n0, lp.tangent));
      if (!(norm(n) > 1e-9)) {
        fail(line.name + ": the target's tangent at fraction " + std::to_string(fraction) +
             " is along the surface normal; no tangent plane can contain it");
      }
      result.normal = curves::normalized(n);
    }
  }
  return result;
}

namespace {

// One limiting line, checked (closed, deduplicated closing point, near the
// limit surface) and planned; its region is appended to plan.area. Errors
// are named `prefix` + "line" / "count".
SubdivLine plan_limiting(const LimitModel& model, const charline::LimitingLine& input,
                         const std::string& name, const std::string& prefix, SubdivPlan& plan) {
  const std::string line_name = prefix + "line";
  curves::Polyline limit = input.line;
  for (std::size_t k = 0; k < limit.points.size(); ++k)
    if (!curves::is_finite(limit.points[k]))
      fail(line_name + ": point " + std::to_string(k) + " is not finite");
  if (!limit.closed) {
    if (limit.points.size() >= 4 && limit.points.front() == limit.points.back()) {
      limit.points.pop_back();
      limit.closed = true;
    } else {
      fail(line_name + ": is not closed (set closed, or repeat the first point at the end)");
    }
  }
  if (limit.points.size() < 3) fail(line_name + ": needs at least 3 points");

  SubdivLine limiting;
  limiting.name = name;
  limiting.limiting = true;
  limiting.geometry = limit;
  const std::vector<charline::LinePoint> limit_points =
      distribute_named(limit, input.law, input.count, line_name, prefix + "count");
  std::vector<Vec3> projected;
  for (std::size_t k = 0; k < limit.points.size(); ++k) {
    const LimitProjection p = model.original.project(limit.points[k]);
    if (p.distance > 0.05 * plan.diagonal) {
      fail(line_name + ": point " + std::to_string(k) + " " + xyz(limit.points[k]) + " is " +
           std::to_string(p.distance) +
           " from the limit surface, more than 5% of the control mesh's diagonal; draw it on "
           "the surface");
    }
    projected.push_back(p.point);
  }
  plan.area.parts.push_back(make_area(projected, line_name));
  for (const charline::LinePoint& lp : limit_points)
    limiting.points.push_back(plan_subdiv_point(model, limiting, lp.fraction, input.tangency));
  return limiting;
}

}  // namespace

SubdivPlan plan_subdiv_feature(const LimitModel& model,
                               const charline::CharacterLineFeature& feature,
                               SolveFootprint* footprint) {
  if (feature.targets.empty()) fail("targets: at least one target line is needed");
  if (!(std::isfinite(feature.force_density) && feature.force_density > 0.0))
    fail("force_density: must be finite and > 0");
  if (!(feature.influence_threshold >= 0.0 && feature.influence_threshold < 1.0))
    fail("influence_threshold: must be in [0, 1)");
  if (feature.border_rows != 0) fail("border_rows: a control mesh has no rows; leave it at 0");
  if (feature.topology != fdm::Topology::grid)
    fail("topology: the bars of a control mesh are its edges; leave it at grid");
  for (std::size_t k = 0; k < feature.targets.size(); ++k) {
    const charline::TargetLine& t = feature.targets[k];
    const std::string prefix = "targets[" + std::to_string(k) + "].";
    if (!(t.relaxation >= 0.0 && t.relaxation < 0.5))
      fail(prefix + "relaxation: must be in [0, 0.5)");
    if (t.target.closed) fail(prefix + "target: must be an open polyline");
  }

  SubdivPlan plan;
  plan.diagonal = bounding_diagonal(model.data.positions);

  std::vector<SubdivLine> limiting;
  limiting.push_back(plan_limiting(model, feature.limiting, "limiting", "limiting.", plan));
  for (std::size_t k = 0; k < feature.extra_limiting.size(); ++k) {
    limiting.push_back(plan_limiting(model, feature.extra_limiting[k],
                                     "limiting " + std::to_string(k + 1),
                                     "extra_limiting[" + std::to_string(k) + "].", plan));
  }
  const char* area_name = limiting.size() == 1
                              ? "the limiting line's area"
                              : "the limiting lines' area (inside an odd number of them)";

  for (std::size_t k = 0; k < feature.targets.size(); ++k) {
    const charline::TargetLine& t = feature.targets[k];
    const std::string prefix = "targets[" + std::to_string(k) + "].";
    SubdivLine line;
    line.name = "target " + std::to_string(k);
    line.geometry = t.target;
    const std::vector<charline::LinePoint> points =
        distribute_named(t.target, t.law, t.count, prefix + "target", prefix + "count");
    if (t.initial) {
      if (t.initial->closed) fail(prefix + "initial: must be an open polyline");
      distribute_named(*t.initial, t.law, t.count, prefix + "initial", prefix + "count");
      line.initial = t.initial;
    }
    const int relaxed = static_cast<int>(std::floor(t.relaxation * t.count + 0.5));
    for (int j = 0; j < t.count; ++j) {
      const bool tangency = t.condition == charline::Condition::position_tangency && j >= relaxed &&
                            j < t.count - relaxed;
      SubdivPoint p =
          plan_subdiv_point(model, line, points[static_cast<std::size_t>(j)].fraction, tangency);
      const Vec3 on_surface = model.original.point(p.where);
      if (!plan.area.contains(on_surface)) {
        fail(prefix + "target: constraint point " + std::to_string(j) + " at " + xyz(on_surface) +
             " on the surface lies outside " + area_name);
      }
      line.points.push_back(p);
    }
    plan.lines.push_back(std::move(line));
  }
  for (SubdivLine& line : limiting) plan.lines.push_back(std::move(line));

  if (footprint != nullptr) {
    footprint->diagonal = plan.diagonal;
    footprint->near_face.resize(static_cast<std::size_t>(model.stencils.face_count()), 0);
    // Inside a part, a point is within its radius of the mean plane and
    // inside the polygon, whose corners lie within the radius of the
    // centre: within sqrt(2) x radius of it (rounded up).
    for (const AreaPolygon& part : plan.area.parts) footprint->area.push_back({part.centre, part.radius * 1.4143});
  }

  // The support test: a control vertex is free when its stencil weight
  // exceeds the threshold at some limit-surface sample inside the area.
  constexpr int samples = kSupportSamples;
  plan.fixed.assign(static_cast<std::size_t>(model.stencils.vertex_count()), true);
  for (int f = 0; f < model.stencils.face_count(); ++f) {
    if (!model.stencils.has_limit(f)) continue;
    for (int a = 0; a <= samples; ++a) {
      for (int b = 0; b <= samples; ++b) {
        const LimitStencil s =
            model.stencils.stencil({f, static_cast<double>(a) / samples, static_cast<double>(b) / samples});
        if (!plan.area.contains(apply(s.p, s.nodes, model.data.positions))) continue;
        if (footprint != nullptr) footprint->near_face[static_cast<std::size_t>(f)] = 1;
        for (std::size_t k = 0; k < s.nodes.size(); ++k)
          if (std::abs(s.p[k]) > feature.influence_threshold && s.p[k] != 0.0)
            plan.fixed[static_cast<std::size_t>(s.nodes[k])] = false;
      }
    }
  }
  return plan;
}

}  // namespace linea::subdiv_charline
