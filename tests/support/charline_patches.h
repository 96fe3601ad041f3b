// Flat B-spline patches and circles made in code for the character-line unit tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/bspline/knot_vector.h"
#include "core/curves/polyline.h"

namespace linea::test {

inline constexpr double kPi = 3.14159265358979323846;

// A patch over [0, 1]² whose count x count control points sit at the
// Greville abscissae, so that S(u, v) = (u, v, z) exactly: parameters and
// positions coincide, which makes expected (u, v) easy to state. z is 0, or
// bump sin(3x) cos(2y) at the control points for a curved plate.
inline bspline::BSplineSurface flat_patch(int count, int degree, double bump = 0.0) {
  const bspline::KnotVector knots = bspline::KnotVector::clamped_uniform(degree, count);
  std::vector<double> greville(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int k = 1; k <= degree; ++k) sum += knots[static_cast<std::size_t>(i + k)];
    greville[static_cast<std::size_t>(i)] = sum / degree;
  }
  std::vector<curves::Vec3> points;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      const double x = greville[static_cast<std::size_t>(i)];
      const double y = greville[static_cast<std::size_t>(j)];
      points.push_back({x, y, bump == 0.0 ? 0.0 : bump * std::sin(3.0 * x) * std::cos(2.0 * y)});
    }
  }
  return bspline::BSplineSurface(knots, knots, points);
}

// A closed polygon of `count` vertices on the circle about (cx, cy) on z = 0.
inline curves::Polyline circle(double cx, double cy, double radius, int count) {
  curves::Polyline line;
  line.closed = true;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    line.points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), 0.0});
  }
  return line;
}

}  // namespace linea::test
