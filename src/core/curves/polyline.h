// A 3D polyline and point-set geometry: lengths, arc-length queries, closest point, planarity.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/curves/vec3_ops.h"

namespace linea::curves {

// Points joined in order; a closed polyline also joins the last point to the first
// (the first point is not repeated at the end).
struct Polyline {
  std::vector<Vec3> points;
  bool closed = false;

  std::size_t size() const { return points.size(); }
  // Number of segments: n - 1 when open, n when closed (0 for fewer than 2 points).
  std::size_t segment_count() const;
};

// Total length, the closing segment included when closed.
double length(const Polyline& polyline);

// Arc length from the first point to each point: lengths[0] = 0, then one entry
// per point; a closed polyline gets one more entry, the total length (back at
// the first point). Empty for an empty polyline.
std::vector<double> cumulative_lengths(const Polyline& polyline);

// The point at arc length `s` from the first point. An open polyline clamps s
// to [0, length]; a closed one wraps it. Throws Error(invalid_argument) when empty.
Vec3 point_at_length(const Polyline& polyline, double s);

struct ClosestPoint {
  Vec3 point{};
  std::size_t segment = 0;         // segment i joins points i and i + 1 (mod n when closed)
  double segment_parameter = 0.0;  // in [0, 1] along that segment
  double arc_length = 0.0;         // from the first point
  double distance = 0.0;
};

// The point of the polyline closest to `query` (the first one on ties).
// A single point is its own closest point. Throws Error(invalid_argument) when empty.
ClosestPoint closest_point(const Polyline& polyline, const Vec3& query);

// Number of points that differ by more than `tolerance` from every earlier
// distinct point (O(n^2): meant for sections and short paths).
std::size_t distinct_point_count(const std::vector<Vec3>& points, double tolerance = 0.0);

// Diagonal of the axis-aligned bounding box: the "size" relative tolerances use.
double bounding_box_diagonal(const std::vector<Vec3>& points);

// Least-squares plane through a point set (eigen-decomposition of the covariance).
struct PlaneFit {
  Vec3 centroid{};
  Vec3 normal{0.0, 0.0, 1.0};      // unit; eigenvector of the smallest eigenvalue, sign arbitrary
  double max_distance = 0.0;       // largest distance of a point to the plane
  std::size_t farthest_point = 0;  // index of the point at max_distance
  // Covariance eigenvalues in ascending order and their unit eigenvectors: the
  // spread of the points along axes[2] is the largest, along axes[0] (the normal) the smallest.
  std::array<double, 3> eigenvalues{};
  std::array<Vec3, 3> axes{};
};

// Fits a plane; an empty set gives the default plane z = 0 through the origin.
PlaneFit fit_plane(const std::vector<Vec3>& points);

// True when every point lies within `tolerance` (absolute) of the best-fit plane.
bool is_planar(const std::vector<Vec3>& points, double tolerance);

}  // namespace linea::curves
