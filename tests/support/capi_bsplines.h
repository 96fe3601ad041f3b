// B-spline surfaces with known geometry made through the C API (sphere octant, cylinder,
// saddle, plane), and a guard that releases them.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace linea::test {

// Owns a B-spline surface for the length of a test.
struct BSplineGuard {
  linea_bspline s = nullptr;
  ~BSplineGuard() { linea_bspline_release(s); }
};

inline linea_bspline make_bspline(int32_t degree_u, int32_t degree_v, int32_t count_u,
                                  int32_t count_v, const std::vector<double>& points,
                                  const std::vector<double>& weights = {}) {
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(degree_u, degree_v, count_u, count_v, nullptr, 0, nullptr, 0,
                                 points.data(), weights.empty() ? nullptr : weights.data(), &s),
            LINEA_OK)
      << linea_last_error_message();
  return s;
}

// The octant x, y, z >= 0 of the sphere of radius r about the origin, exact
// (rational biquadratic): u runs from the equator (u = 0) to the pole at
// (0, 0, r) (u = 1, degenerate), v from the x axis to the y axis. The normal
// du x dv points inwards, so both principal curvatures are +1/r.
inline linea_bspline sphere_octant(double r) {
  const double s = std::sqrt(0.5);
  const double profile[3][2] = {{r, 0.0}, {r, r}, {0.0, r}};  // (distance from z, z)
  const double circle[3][2] = {{1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const double w[3] = {1.0, s, 1.0};
  std::vector<double> points, weights;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      points.push_back(profile[i][0] * circle[j][0]);
      points.push_back(profile[i][0] * circle[j][1]);
      points.push_back(profile[i][1]);
      weights.push_back(w[i] * w[j]);
    }
  return make_bspline(2, 2, 3, 3, points, weights);
}

// A quarter of the cylinder x^2 + y^2 = r^2, 0 <= z <= height, exact: u
// along the circle from the x axis to the y axis, v along z. The normal
// du x dv points outwards: k2 = -1/r along the circle, k1 = 0 along z.
inline linea_bspline quarter_cylinder(double r, double height) {
  const double s = std::sqrt(0.5);
  const double circle[3][2] = {{r, 0.0}, {r, r}, {0.0, r}};
  std::vector<double> points, weights;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      points.insert(points.end(), {circle[i][0], circle[i][1], j * height});
      weights.push_back(i == 1 ? s : 1.0);
    }
  return make_bspline(2, 1, 3, 2, points, weights);
}

// The saddle z = x^2 - y^2 over [-1, 1]^2, exact (biquadratic Bezier):
// x = 2u - 1, y = 2v - 1, normal du x dv upwards.
inline linea_bspline saddle() {
  const double a[3] = {1.0, -1.0, 1.0};  // Bernstein coefficients of x^2 on [-1, 1]
  std::vector<double> points;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) points.insert(points.end(), {i - 1.0, j - 1.0, a[i] - a[j]});
  return make_bspline(2, 2, 3, 3, points);
}

// The plane patch (x, y, 0) = (sx u, sy v, 0), bilinear.
inline linea_bspline plane_patch(double sx, double sy) {
  return make_bspline(1, 1, 2, 2, {0, 0, 0, 0, sy, 0, sx, 0, 0, sx, sy, 0});
}

}  // namespace linea::test
