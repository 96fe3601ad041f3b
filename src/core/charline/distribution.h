// Constraint points along a polyline: uniform in vertex parameter, in arc length, or by curvature.
#pragma once

#include <vector>

#include "core/curves/polyline.h"

namespace linea::charline {

using Vec3 = subdiv::Vec3;

enum class DistributionLaw {
  parameter,   // uniform in the vertex parameter (vertex k at k): follows the input's own spacing
  arc_length,  // uniform in arc length
  curvature,   // denser where the polyline turns more (seed §4.2.1)
};

// A point of a polyline, located by its arc-length fraction (so that a
// target line and an initial line of different lengths can be paired).
struct LinePoint {
  double fraction = 0.0;  // arc length / total length: [0, 1] open, [0, 1) closed
  Vec3 point{};
  Vec3 tangent{};  // unit
};

// The point and unit tangent at arc-length fraction `fraction` (clamped for
// an open polyline, wrapped for a closed one). The tangent is a central
// difference over 1e-7 of the length, so at a vertex it is the mean of the
// two segment directions. The polyline must have non-zero length.
LinePoint point_at_fraction(const curves::Polyline& polyline, double fraction);

// `count` points by `law`; an open polyline gets both ends, a closed one
// starts at its first point and does not repeat it. The curvature law gives
// each segment the weight  length + (L / pi) (theta_a + theta_b) / 2  (theta:
// the turning angles at its end vertices, L: the total length) and spaces
// the points uniformly in that measure, so a 90° corner attracts as many
// points as L / 4 of straight line. Errors: Error(invalid_argument)
// "count: ..." (< 2, or < 3 closed), "polyline: ..." (fewer than 2 points,
// non-finite points, zero length).
std::vector<LinePoint> distribute(const curves::Polyline& polyline, DistributionLaw law, int count);

// The largest distance from the part of an open polyline between arc-length
// fractions a < b to the chord joining its points at a and b (exact: the
// distance to a segment is convex along each polyline segment, so the
// largest is at a vertex or an end).
double chord_deviation(const curves::Polyline& polyline, double a, double b);

// The count given as an accuracy (SPEC §3.5): starting from the two ends of
// an open polyline, every interval whose chord_deviation exceeds
// `tolerance` (absolute) is bisected in the law's measure (the measure
// distribute spaces uniformly: vertex parameter, arc length or the
// curvature-weighted length), until every chord is within it. A straight
// polyline keeps its two ends. Errors: Error(invalid_argument)
// "tolerance: ..." (not finite or <= 0), "count: ..." (more than max_count
// points would be needed), "polyline: ..." as distribute.
std::vector<LinePoint> distribute_to_accuracy(const curves::Polyline& polyline,
                                              DistributionLaw law, double tolerance,
                                              int max_count);

}  // namespace linea::charline
