// Polyline lengths, arc-length lookups, closest points, distinct points and plane fitting.
#include "core/curves/polyline.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace linea::curves {
namespace {

void require_points(const Polyline& polyline, const char* what) {
  if (polyline.points.empty())
    throw Error(Status::invalid_argument, std::string(what) + ": the polyline has no points");
}

const Vec3& segment_end(const Polyline& polyline, std::size_t segment) {
  return polyline.points[(segment + 1) % polyline.points.size()];
}

}  // namespace

std::size_t Polyline::segment_count() const {
  if (points.size() < 2) return 0;
  return closed ? points.size() : points.size() - 1;
}

double length(const Polyline& polyline) {
  double total = 0.0;
  for (std::size_t i = 0; i < polyline.segment_count(); ++i)
    total += distance(polyline.points[i], segment_end(polyline, i));
  return total;
}

std::vector<double> cumulative_lengths(const Polyline& polyline) {
  std::vector<double> lengths;
  if (polyline.points.empty()) return lengths;
  lengths.reserve(polyline.points.size() + 1);
  lengths.push_back(0.0);
  for (std::size_t i = 0; i < polyline.segment_count(); ++i)
    lengths.push_back(lengths.back() + distance(polyline.points[i], segment_end(polyline, i)));
  return lengths;
}

Vec3 point_at_length(const Polyline& polyline, double s) {
  require_points(polyline, "point_at_length");
  const std::vector<double> lengths = cumulative_lengths(polyline);
  const double total = lengths.back();
  if (polyline.segment_count() == 0 || total == 0.0) return polyline.points.front();
  if (polyline.closed) {
    s = std::fmod(s, total);
    if (s < 0.0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  // The segment whose cumulative range contains s (the last one for s == total).
  const auto it = std::upper_bound(lengths.begin() + 1, lengths.end(), s);
  const std::size_t segment = std::min<std::size_t>(
      static_cast<std::size_t>(it - lengths.begin()) - 1, polyline.segment_count() - 1);
  const double span = lengths[segment + 1] - lengths[segment];
  const double t = span > 0.0 ? (s - lengths[segment]) / span : 0.0;
  return lerp(polyline.points[segment], segment_end(polyline, segment), t);
}

ClosestPoint closest_point(const Polyline& polyline, const Vec3& query) {
  require_points(polyline, "closest_point");
  ClosestPoint best;
  best.point = polyline.points.front();
  best.distance = distance(query, best.point);
  double start_length = 0.0;
  for (std::size_t i = 0; i < polyline.segment_count(); ++i) {
    const Vec3& a = polyline.points[i];
    const Vec3 edge = sub(segment_end(polyline, i), a);
    const double edge_squared = dot(edge, edge);
    const double t =
        edge_squared > 0.0 ? std::clamp(dot(sub(query, a), edge) / edge_squared, 0.0, 1.0) : 0.0;
    const Vec3 candidate = add_scaled(a, edge, t);
    const double d = distance(query, candidate);
    const double edge_length = std::sqrt(edge_squared);
    if (d < best.distance) {
      best = {candidate, i, t, start_length + t * edge_length, d};
    }
    start_length += edge_length;
  }
  return best;
}

std::size_t distinct_point_count(const std::vector<Vec3>& points, double tolerance) {
  std::vector<const Vec3*> distinct;
  for (const Vec3& p : points) {
    const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                  [&](const Vec3* q) { return distance(p, *q) <= tolerance; });
    if (!seen) distinct.push_back(&p);
  }
  return distinct.size();
}

double bounding_box_diagonal(const std::vector<Vec3>& points) {
  if (points.empty()) return 0.0;
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points) {
    for (int c = 0; c < 3; ++c) {
      low[c] = std::min(low[c], p[c]);
      high[c] = std::max(high[c], p[c]);
    }
  }
  return distance(low, high);
}

PlaneFit fit_plane(const std::vector<Vec3>& points) {
  PlaneFit fit;
  fit.axes = {Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{1, 0, 0}};
  if (points.empty()) return fit;
  Vec3 sum{0.0, 0.0, 0.0};
  for (const Vec3& p : points) sum = add(sum, p);
  fit.centroid = scale(sum, 1.0 / static_cast<double>(points.size()));

  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p[0] - fit.centroid[0], p[1] - fit.centroid[1], p[2] - fit.centroid[2]);
    covariance += d * d.transpose();
  }
  // A zero covariance (all points equal) keeps the default axes.
  if (covariance.isZero(0.0)) return fit;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  for (int k = 0; k < 3; ++k) {
    fit.eigenvalues[k] = std::max(0.0, solver.eigenvalues()(k));
    const Eigen::Vector3d v = solver.eigenvectors().col(k);
    fit.axes[k] = normalized(Vec3{v(0), v(1), v(2)});
  }
  fit.normal = fit.axes[0];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = std::abs(dot(sub(points[i], fit.centroid), fit.normal));
    if (d > fit.max_distance) {
      fit.max_distance = d;
      fit.farthest_point = i;
    }
  }
  return fit;
}

bool is_planar(const std::vector<Vec3>& points, double tolerance) {
  return fit_plane(points).max_distance <= tolerance;
}

}  // namespace linea::curves
