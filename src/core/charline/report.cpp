// The quality report of a character-line deformation (SPEC §3.8): deviations, counts, curvature.
#include "core/charline/report.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/charline/solve_footprint.h"
#include "core/error.h"
#include "core/fdm/influence.h"

namespace linea::charline {

namespace {

// A parameter's bits mixed by one multiplication: the sample parameters
// are distinct doubles, not adversarial keys, and std::hash<double> hashes
// the bytes (most of a basis lookup). Both zeros hash alike, as they
// compare equal.
struct ParameterHash {
  std::size_t operator()(double x) const {
    if (x == 0.0) return 0;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<std::size_t>((bits * 0x9E3779B97F4A7C15ull) >> 17);
  }
};

}  // namespace

FeatureReport make_report(const bspline::BSplineSurface& deformed, const FeaturePlan& plan,
                          const fdm::Equilibrium& equilibrium, const AdaptiveResult& adaptive,
                          double seconds, int samples_per_span) {
  FeatureReport report;
  report.diagonal = adaptive.diagonal;
  report.solve_iterations = adaptive.total_iterations;
  report.adaptive_steps = adaptive.steps;
  report.constraints_added = adaptive.constraints_added;
  report.stop = adaptive.reason;
  report.stop_message = adaptive.message;
  report.free_nodes = equilibrium.free_count();
  report.fixed_nodes = equilibrium.fixed_count();
  report.seconds = seconds;
  report.amplification = adaptive.amplification;
  for (std::size_t i = 0; i < plan.lines.size(); ++i) {
    const PlannedLine& line = plan.lines[i];
    LineReport r;
    r.name = line.name;
    r.limiting = line.limiting;
    r.position_constraints = static_cast<int>(line.points.size());
    for (const PlannedPoint& p : line.points) r.tangency_constraints += p.tangency ? 1 : 0;
    if (i < adaptive.deviations.size()) r.max_deviation = adaptive.deviations[i].max_distance;
    r.relative_deviation = report.diagonal > 0.0 ? r.max_deviation / report.diagonal : 0.0;
    report.lines.push_back(r);
  }
  double k_min = std::numeric_limits<double>::infinity();
  double k_max = -std::numeric_limits<double>::infinity();
  // The interior samples lie on a grid: each u (each v) recurs along a
  // whole row (column), so its basis functions are computed once.
  using Bases = std::unordered_map<double, bspline::BSplineSurface::Basis, ParameterHash>;
  Bases basis_u, basis_v;
  // Consecutive samples of a cell's row share u: its basis is looked up once.
  Bases::const_iterator bu = basis_u.end();
  // Within a knot-span cell consecutive samples share u and the v span, so
  // on a polynomial surface they share the sums over u as well.
  const bool polynomial = !deformed.is_rational();
  bspline::BSplineSurface::RowSums sums;
  double sums_u = std::numeric_limits<double>::quiet_NaN();
  for (const fdm::ParamPoint& uv : fdm::sample_area(deformed, plan.area, samples_per_span)) {
    if (bu == basis_u.end() || !(bu->first == uv[0])) {
      bu = basis_u.find(uv[0]);
      if (bu == basis_u.end()) bu = basis_u.emplace(uv[0], deformed.basis_u(uv[0])).first;
    }
    auto bv = basis_v.find(uv[1]);
    if (bv == basis_v.end()) bv = basis_v.emplace(uv[1], deformed.basis_v(uv[1])).first;
    if (SolveFootprint* f = observed_footprint()) f->note_spans(deformed, bu->second.span, bv->second.span);
    std::optional<double> k;
    if (polynomial) {
      if (!(sums_u == uv[0]) || sums.span_v != bv->second.span) {
        sums = deformed.row_sums(bu->second, bv->second.span);
        sums_u = uv[0];
      }
      k = deformed.try_gaussian(sums, bv->second);
    } else {
      k = deformed.try_gaussian(bu->second, bv->second);
    }
    if (!k) continue;  // a degenerate tangent plane
    k_min = std::min(k_min, *k);
    k_max = std::max(k_max, *k);
  }
  if (k_min <= k_max) {
    report.gaussian_min = k_min;
    report.gaussian_max = k_max;
  }
  return report;
}

std::string format_report(const FeatureReport& report) {
  std::ostringstream out;
  out.precision(3);
  for (const LineReport& line : report.lines) {
    out << line.name << ": " << line.position_constraints << " position + "
        << line.tangency_constraints << " tangency constraints, relative max deviation "
        << std::scientific << line.relative_deviation << std::defaultfloat << "\n";
  }
  out << "free nodes " << report.free_nodes << ", fixed " << report.fixed_nodes
      << "; solver iterations " << report.solve_iterations << ", adaptive steps "
      << report.adaptive_steps << " (+" << report.constraints_added << " points), knots added "
      << report.knots_added << ", amplification " << report.amplification << "\n";
  out << "Gaussian curvature in the area: [" << std::scientific << report.gaussian_min << ", "
      << report.gaussian_max << "]" << std::defaultfloat << "; time " << report.seconds << " s\n";
  out << "stop: " << stop_reason_name(report.stop) << " - " << report.stop_message << "\n";
  return out.str();
}

}  // namespace linea::charline
