// Constraint points along a polyline: uniform in vertex parameter, in arc length, or by curvature.
#include "core/charline/distribution.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::charline {

namespace {

using curves::dot;
using curves::norm;
using curves::sub;

void check_polyline(const curves::Polyline& polyline) {
  if (polyline.points.size() < 2) {
    throw Error(Status::invalid_argument, "polyline: needs at least 2 points");
  }
  for (std::size_t k = 0; k < polyline.points.size(); ++k) {
    if (!curves::is_finite(polyline.points[k])) {
      throw Error(Status::invalid_argument,
                  "polyline: point " + std::to_string(k) + " is not finite");
    }
  }
  if (!(curves::length(polyline) > 0.0)) {
    throw Error(Status::invalid_argument, "polyline: has zero length (all points are equal)");
  }
}

// Arc length at the end of each "measure" interval, found by inverting a
// piecewise-linear cumulative measure over the segments.
double invert(const std::vector<double>& cum_length, const std::vector<double>& weight,
              double measure) {
  double acc = 0.0;
  for (std::size_t j = 0; j < weight.size(); ++j) {
    if (weight[j] > 0.0 && measure <= acc + weight[j]) {
      const double t = std::clamp((measure - acc) / weight[j], 0.0, 1.0);
      return cum_length[j] + t * (cum_length[j + 1] - cum_length[j]);
    }
    acc += weight[j];
  }
  return cum_length.back();
}

}  // namespace

LinePoint point_at_fraction(const curves::Polyline& polyline, double fraction) {
  check_polyline(polyline);
  const double total = curves::length(polyline);
  double f = polyline.closed ? fraction - std::floor(fraction) : std::clamp(fraction, 0.0, 1.0);
  const double h = 1e-7;
  LinePoint result;
  result.fraction = f;
  result.point = curves::point_at_length(polyline, f * total);
  double a = f - h, b = f + h;
  if (!polyline.closed) {
    a = std::max(a, 0.0);
    b = std::min(b, 1.0);
  }
  const Vec3 chord = sub(curves::point_at_length(polyline, b * total),
                         curves::point_at_length(polyline, a * total));
  result.tangent = curves::normalized(chord);
  return result;
}

namespace {

// Per-segment weights of the law's measure (see distribute).
std::vector<double> law_weights(const curves::Polyline& polyline, DistributionLaw law,
                                const std::vector<double>& cum) {
  const std::size_t n = polyline.points.size();
  const std::size_t segments = polyline.segment_count();
  const double total = cum[segments];
  std::vector<double> weight(segments, 0.0);
  for (std::size_t j = 0; j < segments; ++j) weight[j] = cum[j + 1] - cum[j];
  if (law == DistributionLaw::parameter) {
    for (std::size_t j = 0; j < segments; ++j) weight[j] = weight[j] > 0.0 ? 1.0 : 0.0;
  } else if (law == DistributionLaw::curvature) {
    std::vector<double> turning(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      if (!polyline.closed && (k == 0 || k + 1 == n)) continue;
      const Vec3& prev = polyline.points[(k + n - 1) % n];
      const Vec3& next = polyline.points[(k + 1) % n];
      const Vec3 a = sub(polyline.points[k], prev), b = sub(next, polyline.points[k]);
      const double la = norm(a), lb = norm(b);
      if (la == 0.0 || lb == 0.0) continue;
      turning[k] = std::acos(std::clamp(dot(a, b) / (la * lb), -1.0, 1.0));
    }
    const double pi = std::acos(-1.0);
    for (std::size_t j = 0; j < segments; ++j) {
      if (weight[j] == 0.0) continue;  // zero-length segments carry no points
      weight[j] += total / pi * 0.5 * (turning[j] + turning[(j + 1) % n]);
    }
  }
  return weight;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = sub(b, a);
  const double length2 = dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(dot(sub(p, a), ab) / length2, 0.0, 1.0) : 0.0;
  return norm(sub(p, curves::add_scaled(a, ab, t)));
}

}  // namespace

std::vector<LinePoint> distribute(const curves::Polyline& polyline, DistributionLaw law,
                                  int count) {
  if (count < (polyline.closed ? 3 : 2)) {
    throw Error(Status::invalid_argument, std::string("count: needs at least ") +
                                              (polyline.closed ? "3" : "2") + " points, got " +
                                              std::to_string(count));
  }
  check_polyline(polyline);
  const std::size_t segments = polyline.segment_count();
  std::vector<double> cum = curves::cumulative_lengths(polyline);  // segments + 1 entries
  const double total = cum[segments];
  const std::vector<double> weight = law_weights(polyline, law, cum);
  double measure = 0.0;
  for (double w : weight) measure += w;

  std::vector<LinePoint> result;
  result.reserve(static_cast<std::size_t>(count));
  const int intervals = polyline.closed ? count : count - 1;
  for (int k = 0; k < count; ++k) {
    double s;
    if (!polyline.closed && k == count - 1) {
      s = total;  // exactly the end, not a rounded approximation of it
    } else {
      s = invert(cum, weight, measure * k / intervals);
    }
    result.push_back(point_at_fraction(polyline, s / total));
    if (!polyline.closed && k == count - 1) result.back().fraction = 1.0;
  }
  return result;
}

double chord_deviation(const curves::Polyline& polyline, double a, double b) {
  check_polyline(polyline);
  const std::vector<double> cum = curves::cumulative_lengths(polyline);
  const double total = cum.back();
  const Vec3 pa = point_at_fraction(polyline, a).point;
  const Vec3 pb = point_at_fraction(polyline, b).point;
  double largest = 0.0;
  for (std::size_t k = 0; k < polyline.points.size() && k < cum.size(); ++k) {
    const double f = cum[k] / total;
    if (f > a && f < b) largest = std::max(largest, distance_to_segment(polyline.points[k], pa, pb));
  }
  return largest;
}

std::vector<LinePoint> distribute_to_accuracy(const curves::Polyline& polyline,
                                              DistributionLaw law, double tolerance,
                                              int max_count) {
  if (!(std::isfinite(tolerance) && tolerance > 0.0)) {
    throw Error(Status::invalid_argument, "tolerance: must be finite and > 0");
  }
  if (polyline.closed) {
    throw Error(Status::invalid_argument, "polyline: must be open");
  }
  check_polyline(polyline);
  const std::vector<double> cum = curves::cumulative_lengths(polyline);
  const double total = cum.back();
  const std::vector<double> weight = law_weights(polyline, law, cum);
  double measure = 0.0;
  for (double w : weight) measure += w;
  auto fraction_at = [&](double m) { return invert(cum, weight, m * measure) / total; };

  // Depth-first over the intervals of the measure [0, 1], left to right, so
  // the points come out in order.
  std::vector<double> fractions{0.0};
  std::vector<std::pair<double, double>> pending{{0.0, 1.0}};  // a stack: the top is leftmost
  while (!pending.empty()) {
    const auto [m0, m1] = pending.back();
    pending.pop_back();
    const double f0 = m0 == 0.0 ? 0.0 : fraction_at(m0);
    const double f1 = m1 == 1.0 ? 1.0 : fraction_at(m1);
    const double mid = 0.5 * (m0 + m1);
    // An interval the measure can no longer split has reached round-off.
    if (chord_deviation(polyline, f0, f1) > tolerance && mid > m0 && mid < m1) {
      if (static_cast<int>(fractions.size() + pending.size()) + 2 > max_count) {
        throw Error(Status::invalid_argument,
                    "count: more than " + std::to_string(max_count) +
                        " points would be needed for this accuracy");
      }
      pending.push_back({mid, m1});
      pending.push_back({m0, mid});
    } else {
      fractions.push_back(f1);
    }
  }
  std::vector<LinePoint> result;
  result.reserve(fractions.size());
  for (double f : fractions) result.push_back(point_at_fraction(polyline, f));
  result.back().fraction = 1.0;
  return result;
}

}  // namespace linea::charline
