// Unit tests of linea::bspline: basis, evaluation, exact geometry, knot insertion, tessellation and
// files.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/bspline/bspline_io.h"
#include "core/bspline/bspline_surface.h"
#include "core/bspline/iges_export.h"
#include "core/bspline/knot_insertion.h"
#include "core/bspline/knot_vector.h"
#include "core/bspline/tessellation.h"
#include "core/error.h"
#include "core/io/mesh_io.h"

namespace {

using linea::Error;
using linea::Status;
using namespace linea::bspline;

const double kHalfSqrt2 = std::sqrt(2.0) / 2.0;

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 scale(const Vec3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
double norm(const Vec3& a) {
  return std::sqrt(linea::subdiv::dot(a, a));
}
double distance(const Vec3& a, const Vec3& b) {
  return norm(sub(a, b));
}

#define EXPECT_VEC_NEAR(a, b, tol)                                                         \
  do {                                                                                     \
    const Vec3 va_ = (a);                                                                  \
    const Vec3 vb_ = (b);                                                                  \
    EXPECT_LE(distance(va_, vb_), (tol))                                                   \
        << "(" << va_[0] << ", " << va_[1] << ", " << va_[2] << ") vs (" << vb_[0] << ", " \
        << vb_[1] << ", " << vb_[2] << ")";                                                \
  } while (0)

// Runs `f`, expects a linea::Error with `status` whose message contains `part`.
void expect_error(const std::function<void()>& f, Status status, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error thrown; expected one containing \"" << part << "\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "message \"" << e.what() << "\" lacks \"" << part << "\"";
  }
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// A clamped knot vector of `count` control points with uneven interior knots
// and, when the degree allows, one double interior knot.
std::vector<double> uneven_knots(int degree, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(0.25, 1.0);
  const int interior = count - degree - 1;
  std::vector<double> steps;
  for (int i = 0; i <= interior; ++i) steps.push_back(jitter(rng));
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
  double total = 0.0;
  for (double s : steps) total += s;
  double at = 0.0;
  for (int i = 0; i < interior; ++i) {
    at += steps[static_cast<std::size_t>(i)];
    knots.push_back(at / total);
  }
  if (degree >= 2 && interior >= 2)
    knots[static_cast<std::size_t>(degree + 2)] = knots[static_cast<std::size_t>(degree + 1)];
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), 1.0);
  return knots;
}

BSplineSurface random_surface(int p, int q, int nu, int nv, bool rational, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<double> ku = uneven_knots(p, nu, rng);
  std::vector<double> kv = uneven_knots(q, nv, rng);
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      points.push_back({i + 0.3 * coord(rng), j + 0.3 * coord(rng), coord(rng)});
      if (rational) weights.push_back(weight(rng));
    }
  }
  return BSplineSurface(p, q, ku, kv, points, weights);
}

// A parameter in (0, 1) at least `gap` away from every knot of `k`.
double away_from_knots(const KnotVector& k, std::mt19937& rng, double gap) {
  std::uniform_real_distribution<double> t(0.0, 1.0);
  for (;;) {
    const double x = t(rng);
    bool ok = true;
    for (double knot : k.knots()) ok = ok && std::abs(knot - x) > gap;
    if (ok) return x;
  }
}

// ---------------------------------------------------------------- knot vectors

TEST(KnotVector, ClampedUniformKnots) {
  const KnotVector k = KnotVector::clamped_uniform(3, 6);
  const std::vector<double> expected = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  EXPECT_EQ(k.knots(), expected);
  EXPECT_EQ(k.degree(), 3);
  EXPECT_EQ(k.control_count(), 6);
  EXPECT_EQ(k.multiplicity(0.0), 4);
  EXPECT_EQ(k.multiplicity(1.0 / 3), 1);
  EXPECT_EQ(k.multiplicity(0.5), 0);
  const KnotVector shifted = KnotVector::clamped_uniform(2, 4, -2.0, 2.0);
  EXPECT_EQ(shifted.knots(), (std::vector<double>{-2, -2, -2, 0, 2, 2, 2}));
}

TEST(KnotVector, FindSpan) {
  const KnotVector k(2, {0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1});
  EXPECT_EQ(k.control_count(), 6);
  EXPECT_EQ(k.find_span(0.0), 2);
  EXPECT_EQ(k.find_span(0.1), 2);
  EXPECT_EQ(k.find_span(0.25), 3);
  EXPECT_EQ(k.find_span(0.3), 3);
  EXPECT_EQ(k.find_span(0.5), 5);  // the last of the equal knots
  EXPECT_EQ(k.find_span(0.7), 5);
  EXPECT_EQ(k.find_span(1.0), 5);  // the end belongs to the last non-empty span
  expect_error([&] { k.find_span(1.5, "u"); }, Status::out_of_range,
               "u: 1.5 is outside the parameter range [0, 1]");
  expect_error([&] { k.find_span(-1e-300, "v"); }, Status::out_of_range, "v: ");
  expect_error([&] { k.find_span(std::nan(""), "u"); }, Status::invalid_argument,
               "u: nan is not a finite number");
}

TEST(KnotVector, PartitionOfUnityAndDerivativeSums) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  for (int p = 1; p <= 7; ++p) {
    const KnotVector k(p, uneven_knots(p, p + 5, rng));
    for (int trial = 0; trial < 50; ++trial) {
      const double x = trial == 0 ? 0.0 : trial == 1 ? 1.0 : t(rng);
      const int span = k.find_span(x);
      const std::vector<double> n = k.basis_functions(span, x);
      const Eigen::MatrixXd d = k.basis_function_derivatives(span, x, p + 1);
      ASSERT_EQ(static_cast<int>(n.size()), p + 1);
      double sum = 0.0;
      for (int j = 0; j <= p; ++j) {
        EXPECT_GE(n[j], 0.0);
        EXPECT_NEAR(d(0, j), n[j], 1e-15);
        sum += n[j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "degree " << p << " at " << x;
      for (int order = 1; order <= p + 1; ++order) {
        const double scale = d.row(order).cwiseAbs().maxCoeff() + 1.0;
        EXPECT_NEAR(d.row(order).sum(), 0.0, 1e-12 * scale) << "order " << order;
      }
      // Beyond the degree every derivative vanishes.
      EXPECT_EQ(d.row(p + 1).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(KnotVector, BasisDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int p = 1; p <= 5; ++p) {
    const KnotVector k(p, uneven_knots(p, p + 4, rng));
    for (int trial = 0; trial < 10; ++trial) {
      const double x = away_from_knots(k, rng, 10 * h);
      const int span = k.find_span(x);
      const Eigen::MatrixXd d = k.basis_function_derivatives(span, x, p);
      // The neighbours lie in the same span, so the same p + 1 functions apply.
      const Eigen::MatrixXd plus = k.basis_function_derivatives(span, x + h, p);
      const Eigen::MatrixXd minus = k.basis_function_derivatives(span, x - h, p);
      for (int order = 1; order <= p; ++order) {
        for (int j = 0; j <= p; ++j) {
          const double fd = (plus(order - 1, j) - minus(order - 1, j)) / (2 * h);
          EXPECT_NEAR(d(order, j), fd, 1e-5 * (1.0 + std::abs(fd)))
              << "degree " << p << " order " << order << " function " << j;
        }
      }
    }
  }
}

TEST(KnotVector, RejectsBadKnots) {
  const auto make = [](int p, std::vector<double> k) {
    return [p, k] { KnotVector(p, k, "knots_u"); };
  };
  expect_error(make(0, {0, 1}), Status::invalid_argument, "knots_u: degree 0 is not in 1..9");
  expect_error(make(10, std::vector<double>(22, 0.0)), Status::invalid_argument,
               "knots_u: degree 10");
  expect_error(make(3, {0, 0, 0, 0, 1, 1, 1}), Status::invalid_argument,
               "knots_u: 7 knots cannot make a clamped knot vector of degree 3");
  expect_error(make(2, {0, 0, 0, 0.7, 0.5, 1, 1, 1}), Status::invalid_argument,
               "knots_u: knot 4 (0.5) is smaller than knot 3 (0.7)");
  expect_error(make(2, {0, 0, 0, std::nan(""), 1, 1, 1}), Status::invalid_argument,
               "knots_u: knot 3 is nan, not a finite number");
  expect_error(make(2, {0, 0, 0, INFINITY, 1, 1, 1}), Status::invalid_argument,
               "knots_u: knot 3 is inf");
  expect_error(make(2, {0, 0, 0.5, 1, 1, 1}), Status::invalid_argument,
               "knots_u: knot 0 (0) is repeated 2 times; a clamped knot vector repeats its "
               "first knot exactly degree + 1 = 3 times");
  expect_error(make(2, {0, 0, 0, 0, 1, 1, 1}), Status::invalid_argument,
               "knot 0 (0) is repeated 4 times");
  expect_error(make(2, {0, 0, 0, 0.5, 1, 1}), Status::invalid_argument,
               "knots_u: knot 4 (1) is repeated 2 times; a clamped knot vector repeats its last");
  expect_error(make(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}), Status::invalid_argument,
               "knots_u: knot 3 (0.5) is repeated 3 times; interior knots may repeat at most "
               "degree = 2 times");
  expect_error(make(1, {1, 1, 1, 1}), Status::invalid_argument, "knots_u: all knots are equal (1)");
  expect_error([] { KnotVector::clamped_uniform(3, 3, 0.0, 1.0, "knots_v"); },
               Status::invalid_argument, "knots_v: 3 control points are too few for degree 3");
  expect_error([] { KnotVector::clamped_uniform(2, 3, 1.0, 1.0, "knots_v"); },
               Status::invalid_argument, "knots_v: the domain [1, 1]");
}

// ------------------------------------------------------------------ evaluation

TEST(BSplineSurface, BilinearPatchIsTheBilinearInterpolant) {
  const Vec3 p00{0, 0, 0}, p01{0, 2, 1}, p10{3, 0, -1}, p11{4, 3, 2};
  const BSplineSurface s = BSplineSurface::uniform(1, 1, 2, 2, {p00, p01, p10, p11});
  EXPECT_FALSE(s.is_rational());
  for (double u : {0.0, 0.1, 0.5, 0.77, 1.0}) {
    for (double v : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      const Vec3 expected = add(add(scale(p00, (1 - u) * (1 - v)), scale(p10, u * (1 - v))),
                                add(scale(p01, (1 - u) * v), scale(p11, u * v)));
      const SurfacePoint e = s.evaluate(u, v);
      EXPECT_VEC_NEAR(e.position, expected, 1e-14);
      EXPECT_VEC_NEAR(e.du, add(scale(sub(p10, p00), 1 - v), scale(sub(p11, p01), v)), 1e-14);
      EXPECT_VEC_NEAR(e.dv, add(scale(sub(p01, p00), 1 - u), scale(sub(p11, p10), u)), 1e-14);
      EXPECT_VEC_NEAR(e.duv, add(sub(p11, p10), sub(p00, p01)), 1e-14);
      EXPECT_VEC_NEAR(e.duu, (Vec3{0, 0, 0}), 0.0);
      EXPECT_VEC_NEAR(e.dvv, (Vec3{0, 0, 0}), 0.0);
    }
  }
}

TEST(BSplineSurface, DegreeOneNetInterpolatesPiecewiseBilinearly) {
  // A 3 x 4 net of degree (1, 1): the control points sit at the knots
  // (u_i = i / 2, v_j = j / 3) and each cell is a bilinear patch.
  std::vector<Vec3> net;
  const auto height = [](int i, int j) { return std::sin(1.0 + i) * std::cos(0.5 * j); };
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) net.push_back({i * 1.0, j * 2.0, height(i, j)});
  }
  const BSplineSurface s = BSplineSurface::uniform(1, 1, 3, 4, net);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_VEC_NEAR(s.point(i / 2.0, j / 3.0), s.control_point(i, j), 1e-15);
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double u = t(rng), v = t(rng);
    const int i = std::min(static_cast<int>(u * 2), 1);
    const int j = std::min(static_cast<int>(v * 3), 2);
    const double a = u * 2 - i, b = v * 3 - j;
    const Vec3 expected = add(add(scale(s.control_point(i, j), (1 - a) * (1 - b)),
                                  scale(s.control_point(i + 1, j), a * (1 - b))),
                              add(scale(s.control_point(i, j + 1), (1 - a) * b),
                                  scale(s.control_point(i + 1, j + 1), a * b)));
    EXPECT_VEC_NEAR(s.point(u, v), expected, 1e-14);
  }
}

// Pu, Pv, Puu, Puv, Pvv (and third derivatives) against central differences.
void check_against_finite_differences(const BSplineSurface& s, unsigned seed) {
  std::mt19937 rng(seed);
  const double h = 1e-5;
  for (int trial = 0; trial < 8; ++trial) {
    const double u = away_from_knots(s.knots_u(), rng, 3 * h);
    const double v = away_from_knots(s.knots_v(), rng, 3 * h);
    const auto d = s.derivatives(u, v, 3);
    const auto du_plus = s.derivatives(u + h, v, 2);
    const auto du_minus = s.derivatives(u - h, v, 2);
    const auto dv_plus = s.derivatives(u, v + h, 2);
    const auto dv_minus = s.derivatives(u, v - h, 2);
    const auto fd = [h](const Vec3& plus, const Vec3& minus) {
      return scale(sub(plus, minus), 1.0 / (2 * h));
    };
    const auto tol = [](const Vec3& x) { return 1e-6 * (1.0 + norm(x)); };
    const std::string where = "degrees (" + std::to_string(s.degree_u()) + ", " +
                              std::to_string(s.degree_v()) + ")" +
                              (s.is_rational() ? " rational" : "") + " at (" + std::to_string(u) +
                              ", " + std::to_string(v) + ")";
    SCOPED_TRACE(where);
    EXPECT_VEC_NEAR(d[1][0], fd(du_plus[0][0], du_minus[0][0]), tol(d[1][0]));
    EXPECT_VEC_NEAR(d[0][1], fd(dv_plus[0][0], dv_minus[0][0]), tol(d[0][1]));
    EXPECT_VEC_NEAR(d[2][0], fd(du_plus[1][0], du_minus[1][0]), tol(d[2][0]));
    EXPECT_VEC_NEAR(d[1][1], fd(du_plus[0][1], du_minus[0][1]), tol(d[1][1]));
    EXPECT_VEC_NEAR(d[1][1], fd(dv_plus[1][0], dv_minus[1][0]), tol(d[1][1]));
    EXPECT_VEC_NEAR(d[0][2], fd(dv_plus[0][1], dv_minus[0][1]), tol(d[0][2]));
    EXPECT_VEC_NEAR(d[3][0], fd(du_plus[2][0], du_minus[2][0]), tol(d[3][0]));
    EXPECT_VEC_NEAR(d[2][1], fd(dv_plus[2][0], dv_minus[2][0]), tol(d[2][1]));
    EXPECT_VEC_NEAR(d[1][2], fd(du_plus[0][2], du_minus[0][2]), tol(d[1][2]));
    EXPECT_VEC_NEAR(d[0][3], fd(dv_plus[0][2], dv_minus[0][2]), tol(d[0][3]));
    // evaluate() packs the same numbers.
    const SurfacePoint e = s.evaluate(u, v);
    EXPECT_EQ(e.position, d[0][0]);
    EXPECT_EQ(e.du, d[1][0]);
    EXPECT_EQ(e.dv, d[0][1]);
    EXPECT_EQ(e.duu, d[2][0]);
    EXPECT_EQ(e.duv, d[1][1]);
    EXPECT_EQ(e.dvv, d[0][2]);
    EXPECT_EQ(s.point(u, v), d[0][0]);
  }
}

TEST(BSplineSurface, DerivativesMatchFiniteDifferencesForDegreesOneToFive) {
  unsigned seed = 100;
  for (int p = 1; p <= 5; ++p) {
    for (int q = 1; q <= 5; ++q) {
      for (bool rational : {false, true}) {
        const BSplineSurface s = random_surface(p, q, p + 3, q + 2, rational, ++seed);
        check_against_finite_differences(s, seed);
      }
    }
  }
}

TEST(BSplineSurface, DerivativesBeyondTheDegreeVanish) {
  const BSplineSurface s = random_surface(2, 1, 4, 3, false, 5);
  const auto d = s.derivatives(0.4, 0.6, 4);
  EXPECT_EQ(d[3][0], (Vec3{0, 0, 0}));
  EXPECT_EQ(d[0][2], (Vec3{0, 0, 0}));
  EXPECT_EQ(d[4][0], (Vec3{0, 0, 0}));
  expect_error([&] { s.derivatives(0.4, 0.6, -1); }, Status::invalid_argument, "order: -1");
}

TEST(BSplineSurface, EndsInterpolateTheCornerControlPoints) {
  for (bool rational : {false, true}) {
    const BSplineSurface s = random_surface(3, 2, 6, 5, rational, 21);
    EXPECT_VEC_NEAR(s.point(0, 0), s.control_point(0, 0), 1e-15);
    EXPECT_VEC_NEAR(s.point(1, 0), s.control_point(5, 0), 1e-15);
    EXPECT_VEC_NEAR(s.point(0, 1), s.control_point(0, 4), 1e-15);
    EXPECT_VEC_NEAR(s.point(1, 1), s.control_point(5, 4), 1e-15);
  }
}

// ------------------------------------------------------------ exact geometry

// A quarter cylinder x^2 + y^2 = R^2, 0 <= z <= H: the exact rational
// quadratic arc along u, a line (degree 1) or a straight quadratic along v.
BSplineSurface quarter_cylinder(double r, double height, int degree_v) {
  const std::vector<Vec3> arc = {{r, 0, 0}, {r, r, 0}, {0, r, 0}};
  const std::vector<double> arc_w = {1, kHalfSqrt2, 1};
  const int nv = degree_v + 1;
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < nv; ++j) {
      points.push_back({arc[i][0], arc[i][1], height * j / degree_v});
      weights.push_back(arc_w[i]);
    }
  }
  return BSplineSurface::uniform(2, degree_v, 3, nv, points, weights);
}

TEST(ExactGeometry, QuarterCylinder) {
  const double r = 2.0, height = 3.0;
  for (int degree_v : {1, 2}) {
    const BSplineSurface s = quarter_cylinder(r, height, degree_v);
    EXPECT_TRUE(s.is_rational());
    for (int a = 0; a <= 10; ++a) {
      for (int b = 0; b <= 10; ++b) {
        const double u = a / 10.0, v = b / 10.0;
        const Vec3 p = s.point(u, v);
        EXPECT_NEAR(std::hypot(p[0], p[1]), r, 1e-14) << u << ", " << v;
        EXPECT_NEAR(p[2], height * v, 1e-14);
        const Curvature c = s.curvature(u, v);
        // The normal points outwards (Pu along the arc, Pv up), the surface
        // bends away from it: H = -1 / (2R), k1 = 0 (along z), k2 = -1 / R.
        EXPECT_VEC_NEAR(c.normal, (Vec3{p[0] / r, p[1] / r, 0.0}), 1e-14);
        EXPECT_NEAR(c.gaussian, 0.0, 1e-14);
        EXPECT_NEAR(c.mean, -1.0 / (2 * r), 1e-14);
        EXPECT_NEAR(c.k1, 0.0, 1e-14);
        EXPECT_NEAR(c.k2, -1.0 / r, 1e-14);
        EXPECT_NEAR(std::abs(c.direction1[2]), 1.0, 1e-12);  // the ruling
        EXPECT_NEAR(c.direction2[2], 0.0, 1e-12);            // the circle
        EXPECT_NEAR(norm(c.direction2), 1.0, 1e-14);
        EXPECT_VEC_NEAR(s.normal(u, v), c.normal, 0.0);
      }
    }
  }
}

// A full circle of radius r as 9 rational quadratic control points (double interior knots).
TEST(ExactGeometry, FullCylinderWithDoubleKnots) {
  const double r = 0.75;
  const std::vector<Vec3> circle = {{r, 0, 0},   {r, r, 0},  {0, r, 0},  {-r, r, 0}, {-r, 0, 0},
                                    {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 2; ++j) {
      points.push_back({circle[i][0], circle[i][1], 1.0 * j});
      weights.push_back(i % 2 == 1 ? kHalfSqrt2 : 1.0);
    }
  }
  const BSplineSurface s(2, 1, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}, {0, 0, 1, 1},
                         points, weights);
  for (int a = 0; a <= 40; ++a) {
    const double u = a / 40.0;
    const Vec3 p = s.point(u, 0.5);
    EXPECT_NEAR(std::hypot(p[0], p[1]), r, 1e-14) << u;
    const Curvature c = s.curvature(u, 0.5);
    EXPECT_NEAR(c.gaussian, 0.0, 1e-13);
    EXPECT_NEAR(c.mean, -1.0 / (2 * r), 1e-13);
  }
}

// A sphere octant of radius r as a rational biquadratic surface of
// revolution: a quarter meridian from the north pole (u = 0) to the equator
// (u = 1), swept a quarter turn about z (v). Row u = 0 collapses to the pole.
BSplineSurface sphere_octant(double r) {
  const std::vector<Vec3> meridian = {{0, 0, r}, {r, 0, r}, {r, 0, 0}};
  const std::vector<std::array<double, 2>> turn = {{1, 0}, {1, 1}, {0, 1}};
  const std::vector<double> w = {1, kHalfSqrt2, 1};
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      points.push_back({meridian[i][0] * turn[j][0], meridian[i][0] * turn[j][1], meridian[i][2]});
      weights.push_back(w[i] * w[j]);
    }
  }
  return BSplineSurface::uniform(2, 2, 3, 3, points, weights);
}

TEST(ExactGeometry, SphereOctant) {
  const double r = 1.5;
  const BSplineSurface s = sphere_octant(r);
  for (int a = 1; a <= 10; ++a) {
    for (int b = 0; b <= 10; ++b) {
      const double u = a / 10.0, v = b / 10.0;
      const Vec3 p = s.point(u, v);
      EXPECT_NEAR(norm(p), r, 1e-14) << u << ", " << v;
      const Curvature c = s.curvature(u, v);
      EXPECT_NEAR(c.gaussian, 1.0 / (r * r), 1e-13) << u << ", " << v;
      EXPECT_NEAR(c.mean, -1.0 / r, 1e-13);  // outward normal, see Curvature
      EXPECT_NEAR(c.k1, -1.0 / r, 1e-7);     // an umbilic: k1 = k2 up to sqrt(rounding)
      EXPECT_NEAR(c.k2, -1.0 / r, 1e-7);
      EXPECT_VEC_NEAR(c.normal, scale(p, 1.0 / r), 1e-14);
      EXPECT_NEAR(linea::subdiv::dot(c.direction1, c.direction2), 0.0, 1e-12);
      EXPECT_NEAR(linea::subdiv::dot(c.direction1, c.normal), 0.0, 1e-12);
    }
  }
  // The pole: Pv vanishes, the tangent plane is degenerate.
  EXPECT_VEC_NEAR(s.point(0.0, 0.3), (Vec3{0, 0, r}), 1e-15);
  EXPECT_FALSE(s.try_normal(0.0, 0.3).has_value());
  expect_error([&] { s.normal(0.0, 0.3); }, Status::invalid_argument,
               "(u, v) = (0, 0.3): the tangent plane is degenerate");
  expect_error([&] { s.curvature(0.0, 0.3); }, Status::invalid_argument,
               "the curvature is undefined there");
}

TEST(ExactGeometry, SaddleAsBiquadraticBezier) {
  // z = x y on [-1, 1]^2: x = -1 + 2u, y = -1 + 2v, and the Bezier control
  // values of x y are the products of the control abscissae.
  std::vector<Vec3> points;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double x = -1.0 + i, y = -1.0 + j;
      points.push_back({x, y, x * y});
    }
  }
  const BSplineSurface s = BSplineSurface::uniform(2, 2, 3, 3, points);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double u = trial == 0 ? 0.5 : t(rng), v = trial == 0 ? 0.5 : t(rng);
    const double x = -1 + 2 * u, y = -1 + 2 * v;
    const Vec3 p = s.point(u, v);
    EXPECT_NEAR(p[0], x, 1e-15);
    EXPECT_NEAR(p[1], y, 1e-15);
    EXPECT_NEAR(p[2], x * y, 1e-15);
    const Curvature c = s.curvature(u, v);
    const double g = 1 + x * x + y * y;
    EXPECT_NEAR(c.gaussian, -1.0 / (g * g), 1e-14) << x << ", " << y;
    // Upward normal (Pu x Pv along +z): H = -x y / g^(3/2).
    EXPECT_NEAR(c.mean, -x * y / std::pow(g, 1.5), 1e-14);
    EXPECT_NEAR(c.k1 * c.k2, c.gaussian, 1e-14);
    EXPECT_NEAR(0.5 * (c.k1 + c.k2), c.mean, 1e-14);
    EXPECT_GE(c.k1, c.k2);
    EXPECT_GT(c.normal[2], 0.0);
  }
}

TEST(ExactGeometry, FlatPatchHasNoCurvature) {
  // A tilted plane with an uneven net in it, polynomial and rational.
  const Vec3 origin{1, -2, 0.5}, e1{1, 0.5, 0.25}, e2{-0.3, 1, 0.8};
  const Vec3 n = linea::subdiv::normalized(linea::subdiv::cross(e1, e2));
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double a = i + jitter(rng), b = j + jitter(rng);
      points.push_back(add(origin, add(scale(e1, a), scale(e2, b))));
      weights.push_back(weight(rng));
    }
  }
  for (bool rational : {false, true}) {
    const BSplineSurface s =
        BSplineSurface::uniform(3, 3, 5, 6, points, rational ? weights : std::vector<double>{});
    for (double u : {0.0, 0.2, 0.45, 0.8, 1.0}) {
      for (double v : {0.0, 0.33, 0.6, 1.0}) {
        const Curvature c = s.curvature(u, v);
        EXPECT_NEAR(c.gaussian, 0.0, 1e-12);
        EXPECT_NEAR(c.mean, 0.0, 1e-12);
        EXPECT_NEAR(c.k1, 0.0, 1e-12);
        EXPECT_NEAR(c.k2, 0.0, 1e-12);
        EXPECT_VEC_NEAR(c.normal, n, 1e-13);
        const Vec3 p = s.point(u, v);
        EXPECT_NEAR(linea::subdiv::dot(sub(p, origin), n), 0.0, 1e-13);
      }
    }
  }
}

// ------------------------------------------------------------ basis weights

TEST(BSplineSurface, BasisWeightsReproducePointAndTangents) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  for (bool rational : {false, true}) {
    for (int p = 1; p <= 5; p += 2) {
      const BSplineSurface s = random_surface(p, 2, p + 3, 5, rational, 40 + p);
      for (int trial = 0; trial < 20; ++trial) {
        const double u = trial == 0 ? 1.0 : t(rng), v = trial == 0 ? 0.0 : t(rng);
        const BasisWeights b = s.basis_weights(u, v);
        ASSERT_EQ(b.indices.size(), static_cast<std::size_t>((p + 1) * 3));
        ASSERT_EQ(b.alpha.size(), b.indices.size());
        Vec3 pos{0, 0, 0}, pu{0, 0, 0}, pv{0, 0, 0};
        double sa = 0, sb = 0, sg = 0;
        for (std::size_t k = 0; k < b.indices.size(); ++k) {
          const Vec3& x = s.control_points()[static_cast<std::size_t>(b.indices[k])];
          pos = add(pos, scale(x, b.alpha[k]));
          pu = add(pu, scale(x, b.beta[k]));
          pv = add(pv, scale(x, b.gamma[k]));
          sa += b.alpha[k];
          sb += b.beta[k];
          sg += b.gamma[k];
        }
        const SurfacePoint e = s.evaluate(u, v);
        EXPECT_VEC_NEAR(pos, e.position, 1e-13);
        EXPECT_VEC_NEAR(pu, e.du, 1e-12 * (1 + norm(e.du)));
        EXPECT_VEC_NEAR(pv, e.dv, 1e-12 * (1 + norm(e.dv)));
        EXPECT_NEAR(sa, 1.0, 1e-14);
        EXPECT_NEAR(sb, 0.0, 1e-11);
        EXPECT_NEAR(sg, 0.0, 1e-11);
      }
    }
  }
}

TEST(BSplineSurface, BasisWeightsAreLinearInTheControlPointsWithFixedWeights) {
  // What the Force Density Method relies on: move the control points, keep
  // the weights, and the same coefficients give the new P, Pu, Pv.
  const BSplineSurface s = random_surface(3, 3, 6, 6, true, 77);
  std::vector<Vec3> moved = s.control_points();
  std::mt19937 rng(78);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  for (Vec3& x : moved) x = add(x, {d(rng), d(rng), d(rng)});
  const BSplineSurface m = s.with_control_points(moved);
  const BasisWeights b = s.basis_weights(0.3, 0.65);
  Vec3 pos{0, 0, 0}, pu{0, 0, 0};
  for (std::size_t k = 0; k < b.indices.size(); ++k) {
    pos = add(pos, scale(moved[static_cast<std::size_t>(b.indices[k])], b.alpha[k]));
    pu = add(pu, scale(moved[static_cast<std::size_t>(b.indices[k])], b.beta[k]));
  }
  EXPECT_VEC_NEAR(pos, m.point(0.3, 0.65), 1e-13);
  EXPECT_VEC_NEAR(pu, m.evaluate(0.3, 0.65).du, 1e-12);
  EXPECT_EQ(m.weights(), s.weights());
}

// ------------------------------------------------------------- bad surfaces

TEST(BSplineSurface, RejectsBadInput) {
  const std::vector<double> k2 = {0, 0, 0, 1, 1, 1};
  const std::vector<Vec3> net9(9, Vec3{0, 0, 0});
  const auto make = [](int p, int q, std::vector<double> ku, std::vector<double> kv,
                       std::vector<Vec3> pts, std::vector<double> w) {
    return [=] { BSplineSurface(p, q, ku, kv, pts, w); };
  };
  expect_error(make(0, 2, {0, 1}, k2, net9, {}), Status::invalid_argument,
               "degree_u: 0 is not in 1..9");
  expect_error(make(2, 10, k2, k2, net9, {}), Status::invalid_argument,
               "degree_v: 10 is not in 1..9");
  expect_error(make(2, 2, {0, 0, 0, 1, 0.5, 1, 1}, k2, net9, {}), Status::invalid_argument,
               "knots_u: knot 4 (0.5) is smaller than knot 3 (1)");
  expect_error(make(2, 2, k2, {0, 0, 0.5, 1, 1, 1}, net9, {}), Status::invalid_argument,
               "knots_v: knot 0 (0) is repeated 2 times");
  expect_error(make(2, 2, k2, k2, std::vector<Vec3>(8, Vec3{0, 0, 0}), {}),
               Status::invalid_argument,
               "control_points: the knot vectors and degrees make a 3 x 3 net of 9 points, but 8 "
               "were given");
  std::vector<Vec3> bad = net9;
  bad[5][1] = std::nan("");
  expect_error(make(2, 2, k2, k2, bad, {}), Status::invalid_argument,
               "control_points: point 5 (i = 1, j = 2) has a non-finite coordinate (nan)");
  expect_error(make(2, 2, k2, k2, net9, {1, 1}), Status::invalid_argument,
               "weights: 2 weights given");
  std::vector<double> w(9, 1.0);
  w[7] = 0.0;
  expect_error(make(2, 2, k2, k2, net9, w), Status::invalid_argument,
               "weights: weight 7 (i = 2, j = 1) is 0; weights must be finite and > 0");
  w[7] = -1.0;
  expect_error(make(2, 2, k2, k2, net9, w), Status::invalid_argument,
               "weight 7 (i = 2, j = 1) is -1");
  w[7] = INFINITY;
  expect_error(make(2, 2, k2, k2, net9, w), Status::invalid_argument, "is inf");
  expect_error([&] { BSplineSurface::uniform(3, 2, 3, 3, net9); }, Status::invalid_argument,
               "count_u: 3 control points are too few for degree 3");
  expect_error([&] { BSplineSurface::uniform(2, 0, 3, 3, net9); }, Status::invalid_argument,
               "degree_v: 0");
  const BSplineSurface s = BSplineSurface::uniform(2, 2, 3, 3, net9);
  expect_error([&] { s.with_control_points({}); }, Status::invalid_argument, "control_points:");
}

TEST(BSplineSurface, RejectsParametersOutsideTheDomain) {
  const BSplineSurface s = sphere_octant(1.0);
  expect_error([&] { s.point(1.0000001, 0.5); }, Status::out_of_range,
               "u: 1.0000001 is outside the parameter range [0, 1]");
  expect_error([&] { s.evaluate(0.5, -0.25); }, Status::out_of_range,
               "v: -0.25 is outside the parameter range [0, 1]");
  expect_error([&] { s.curvature(std::nan(""), 0.5); }, Status::invalid_argument,
               "u: nan is not a finite number");
  expect_error([&] { s.basis_weights(0.5, INFINITY); }, Status::invalid_argument,
               "v: inf is not a finite number");
  expect_error([&] { s.normal(2, 0); }, Status::out_of_range, "u: 2");
}

// ------------------------------------------------------------ knot insertion

double max_difference(const BSplineSurface& a, const BSplineSurface& b, int order) {
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const double u = i / 20.0, v = j / 20.0;
      const auto da = a.derivatives(u, v, order);
      const auto db = b.derivatives(u, v, order);
      for (int k = 0; k <= order; ++k) {
        for (int l = 0; k + l <= order; ++l) worst = std::max(worst, distance(da[k][l], db[k][l]));
      }
    }
  }
  return worst;
}

TEST(KnotInsertion, LeavesTheSurfaceUnchanged) {
  for (bool rational : {false, true}) {
    const BSplineSurface s = random_surface(3, 2, 6, 5, rational, 91);
    for (int times = 1; times <= 3; ++times) {
      const BSplineSurface r = insert_knot(s, Direction::u, 0.37, times);
      EXPECT_EQ(r.count_u(), 6 + times);
      EXPECT_EQ(r.count_v(), 5);
      EXPECT_EQ(r.knots_u().multiplicity(0.37), times);
      EXPECT_EQ(r.knots_v().knots(), s.knots_v().knots());
      EXPECT_EQ(r.is_rational(), rational);
      EXPECT_LE(max_difference(s, r, 0), 1e-14) << times;
      EXPECT_LE(max_difference(s, r, 1), 1e-11) << times;
    }
    const BSplineSurface r = insert_knot(s, Direction::v, 0.61, 2);
    EXPECT_EQ(r.count_v(), 7);
    EXPECT_EQ(r.knots_v().multiplicity(0.61), 2);
    EXPECT_LE(max_difference(s, r, 0), 1e-14);
    // Raising the multiplicity of an existing interior knot.
    const double existing = s.knots_u()[4];
    const BSplineSurface e =
        insert_knot(s, Direction::u, existing, 3 - s.knots_u().multiplicity(existing));
    EXPECT_EQ(e.knots_u().multiplicity(existing), 3);
    EXPECT_LE(max_difference(s, e, 0), 1e-14);
  }
}

TEST(KnotInsertion, RefineKnotsInsertsAList) {
  const BSplineSurface s = sphere_octant(2.0);
  const BSplineSurface r = refine_knots(s, Direction::u, {0.8, 0.2, 0.5, 0.2});
  EXPECT_EQ(r.knots_u().knots(), (std::vector<double>{0, 0, 0, 0.2, 0.2, 0.5, 0.8, 1, 1, 1}));
  EXPECT_EQ(r.count_u(), 7);
  const BSplineSurface rv = refine_knots(r, Direction::v, {0.25, 0.5, 0.75});
  EXPECT_EQ(rv.count_v(), 6);
  EXPECT_LE(max_difference(s, rv, 0), 1e-14);
  for (int a = 1; a <= 8; ++a) {
    EXPECT_NEAR(norm(rv.point(a / 8.0, 0.3)), 2.0, 1e-14);
    EXPECT_NEAR(rv.curvature(a / 8.0, 0.3).gaussian, 0.25, 1e-13);
  }
  EXPECT_EQ(refine_knots(s, Direction::u, {}).knots_u().knots(), s.knots_u().knots());
}

TEST(KnotInsertion, RejectsBadKnots) {
  const BSplineSurface s = random_surface(3, 2, 6, 5, false, 5);
  expect_error([&] { insert_knot(s, Direction::u, 1.5); }, Status::out_of_range,
               "knot: 1.5 is outside the parameter range [0, 1]");
  expect_error([&] { insert_knot(s, Direction::u, 0.0); }, Status::out_of_range,
               "knot: 0 is an end of the domain");
  expect_error([&] { insert_knot(s, Direction::v, 1.0); }, Status::out_of_range,
               "knot: 1 is an end of the domain");
  expect_error([&] { insert_knot(s, Direction::v, std::nan("")); }, Status::invalid_argument,
               "knot: nan is not a finite number");
  expect_error([&] { insert_knot(s, Direction::u, 0.5, 4); }, Status::invalid_argument,
               "knot: 0.5 already has multiplicity 0; inserting it 4 more times would exceed "
               "the degree 3");
  expect_error([&] { insert_knot(s, Direction::u, 0.5, 0); }, Status::invalid_argument,
               "times: 0 is not >= 1");
  expect_error(
      [&] {
        refine_knots(s, Direction::v, {0.5, 0.7, 0.5, 0.5});
      },
      Status::invalid_argument,
      "knots[0]: 0.5 already has multiplicity 0; inserting "
      "it 3 more times would exceed the degree 2");
  expect_error(
      [&] {
        refine_knots(s, Direction::v, {0.5, 0.7, -3});
      },
      Status::out_of_range, "knots[2]: -3 is outside");
}

// -------------------------------------------------------------- tessellation

TEST(Tessellation, SamplesTheSphereOctant) {
  const double r = 1.25;
  const BSplineSurface s = sphere_octant(r);
  const SurfaceSampling t = tessellate(s, 5, 7);
  EXPECT_EQ(t.samples_u, 5);
  EXPECT_EQ(t.samples_v, 7);
  ASSERT_EQ(t.mesh.vertex_count(), 35u);
  ASSERT_EQ(t.normals.size(), 105u);
  ASSERT_EQ(t.parameters.size(), 70u);
  ASSERT_EQ(t.mesh.face_count(), 24u);
  ASSERT_EQ(t.mesh.face_vertices.size(), 96u);
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 7; ++b) {
      const std::size_t k = static_cast<std::size_t>(a * 7 + b);
      const double u = t.parameters[2 * k], v = t.parameters[2 * k + 1];
      EXPECT_DOUBLE_EQ(u, a / 4.0);
      EXPECT_DOUBLE_EQ(v, b / 6.0);
      const Vec3 p{t.mesh.positions[3 * k], t.mesh.positions[3 * k + 1],
                   t.mesh.positions[3 * k + 2]};
      EXPECT_EQ(p, s.point(u, v));
      const Vec3 n{t.normals[3 * k], t.normals[3 * k + 1], t.normals[3 * k + 2]};
      // Also at the pole (a = 0), where the normal is taken from next to it.
      EXPECT_VEC_NEAR(n, scale(p, 1.0 / r), a == 0 ? 1e-6 : 1e-14);
    }
  }
  // Quads turn counter-clockwise about the normal (skip the pole row,
  // whose quads have two coinciding corners).
  for (std::size_t f = 0; f < t.mesh.face_count(); ++f) {
    const auto corner = [&](int c) {
      const auto k = static_cast<std::size_t>(t.mesh.face_vertices[4 * f + c]);
      return Vec3{t.mesh.positions[3 * k], t.mesh.positions[3 * k + 1],
                  t.mesh.positions[3 * k + 2]};
    };
    if (f < 6) continue;
    const Vec3 turn = linea::subdiv::cross(sub(corner(1), corner(0)), sub(corner(3), corner(0)));
    EXPECT_GT(linea::subdiv::dot(turn, corner(0)), 0.0) << "face " << f;
  }
  EXPECT_EQ((std::vector<int32_t>(t.mesh.face_vertices.begin(), t.mesh.face_vertices.begin() + 4)),
            (std::vector<int32_t>{0, 7, 8, 1}));
}

TEST(Tessellation, WritesThroughTheMeshWriters) {
  const SurfaceSampling t = tessellate(quarter_cylinder(1.0, 2.0, 1), 4, 3);
  std::stringstream obj;
  linea::io::write_obj(obj, t.mesh);
  const linea::mesh::MeshData back = linea::io::read_obj(obj, "sampling.obj");
  EXPECT_EQ(back.positions, t.mesh.positions);
  EXPECT_EQ(back.face_sizes, t.mesh.face_sizes);
  EXPECT_EQ(back.face_vertices, t.mesh.face_vertices);
  std::stringstream off, ply, stl;
  EXPECT_NO_THROW(linea::io::write_off(off, t.mesh));
  EXPECT_NO_THROW(linea::io::write_ply(ply, t.mesh));
  EXPECT_NO_THROW(linea::io::write_stl(stl, t.mesh));
}

TEST(Tessellation, RejectsTooFewSamples) {
  const BSplineSurface s = sphere_octant(1.0);
  expect_error([&] { tessellate(s, 1, 4); }, Status::invalid_argument, "samples_u: 1 is not >= 2");
  expect_error([&] { tessellate(s, 4, -3); }, Status::invalid_argument, "samples_v: -3");
}

// ---------------------------------------------------------------- text files

class BSplineFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("linea_test_bspline_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& file) const { return (dir_ / file).string(); }
  std::filesystem::path dir_;
};

void expect_bit_identical(const BSplineSurface& a, const BSplineSurface& b) {
  ASSERT_EQ(a.degree_u(), b.degree_u());
  ASSERT_EQ(a.degree_v(), b.degree_v());
  ASSERT_EQ(a.knots_u().size(), b.knots_u().size());
  ASSERT_EQ(a.knots_v().size(), b.knots_v().size());
  ASSERT_EQ(a.control_points().size(), b.control_points().size());
  ASSERT_EQ(a.weights().size(), b.weights().size());
  for (std::size_t i = 0; i < a.knots_u().size(); ++i) {
    EXPECT_TRUE(same_bits(a.knots_u()[i], b.knots_u()[i])) << i;
  }
  for (std::size_t i = 0; i < a.knots_v().size(); ++i) {
    EXPECT_TRUE(same_bits(a.knots_v()[i], b.knots_v()[i])) << i;
  }
  for (std::size_t k = 0; k < a.control_points().size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(same_bits(a.control_points()[k][c], b.control_points()[k][c])) << k;
    }
  }
  for (std::size_t k = 0; k < a.weights().size(); ++k) {
    EXPECT_TRUE(same_bits(a.weights()[k], b.weights()[k])) << k;
  }
}

TEST_F(BSplineFileTest, WritesTheDocumentedLayout) {
  const BSplineSurface s(1, 2, {0, 0, 1, 1}, {0, 0, 0, 0.5, 1, 1, 1},
                         {{0, 0, 0},
                          {0, 1, 0},
                          {0, 2, 0.5},
                          {0, 3, 0},
                          {1, 0, 0},
                          {1, 1, 0.25},
                          {1, 2, 0},
                          {1, 3, -1}},
                         {1, 2, 0.5, 1, 1, 1, 1, 0.125});
  std::stringstream out;
  write_bspline(out, s);
  EXPECT_EQ(out.str(),
            "linea-bspline 1\n"
            "degree 1 2\n"
            "rational 1\n"
            "knots_u 4 0 0 1 1\n"
            "knots_v 7 0 0 0 0.5 1 1 1\n"
            "control 2 4\n"
            "0 0 0 1\n0 1 0 2\n0 2 0.5 0.5\n0 3 0 1\n"
            "1 0 0 1\n1 1 0.25 1\n1 2 0 1\n1 3 -1 0.125\n");
}

TEST_F(BSplineFileTest, RoundTripIsBitIdentical) {
  for (bool rational : {false, true}) {
    BSplineSurface s = random_surface(3, 4, 7, 6, rational, 123);
    // Awkward values: no short decimal form, tiny, huge, negative zero.
    std::vector<Vec3> points = s.control_points();
    points[0] = {0.1, 1.0 / 3.0, -0.0};
    points[1] = {1e-300, 6.02214076e23, M_PI};
    points[2] = {-std::nextafter(1.0, 2.0), 4.9e-324, -1.7976931348623157e308};
    s = s.with_control_points(points);
    std::stringstream first;
    write_bspline(first, s);
    std::stringstream in(first.str());
    const BSplineSurface back = read_bspline(in, "mem.bsp");
    expect_bit_identical(s, back);
    std::stringstream second;
    write_bspline(second, back);
    EXPECT_EQ(first.str(), second.str());

    const std::string file = path(rational ? "rational.bsp" : "polynomial.bsp");
    write_bspline_file(file, s);
    expect_bit_identical(s, read_bspline_file(file));
  }
}

TEST_F(BSplineFileTest, ReadsCommentsBlankLinesAndCrlf) {
  const std::string text =
      "# a bilinear patch\r\n"
      "linea-bspline 1   # version\r\n"
      "\r\n"
      "degree 1 1\r\n"
      "rational 0\r\n"
      "knots_u 4  0 0 2 2\r\n"
      "knots_v 4\t-1 -1 1 1\r\n"
      "control 2 2\r\n"
      "0 0 0\r\n"
      "  # the second point\r\n"
      "0 1 +1.5\r\n"
      "1 0 0\r\n"
      "1 1 1e0\r\n"
      "# end\r\n";
  std::stringstream in(text);
  const BSplineSurface s = read_bspline(in, "crlf.bsp");
  EXPECT_EQ(s.u_end(), 2.0);
  EXPECT_EQ(s.v_start(), -1.0);
  EXPECT_EQ(s.control_point(0, 1), (Vec3{0, 1, 1.5}));
  EXPECT_FALSE(s.is_rational());
}

TEST_F(BSplineFileTest, ReportsMalformedFilesWithTheirLine) {
  const std::string head = "linea-bspline 1\ndegree 1 1\nrational 0\n";
  const std::string knots = "knots_u 4 0 0 1 1\nknots_v 4 0 0 1 1\n";
  const std::string net = "control 2 2\n0 0 0\n0 1 0\n1 0 0\n1 1 1\n";
  struct Case {
    std::string text;
    Status status;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", Status::parse_error, "bad.bsp:1: empty file"},
      {"# only a comment\n", Status::parse_error, "bad.bsp:1: empty file"},
      {"solid x\n", Status::parse_error, "bad.bsp:1: not a linea-bspline file"},
      {"linea-bspline 2\n", Status::unsupported, "bad.bsp:1: format version 2 is not supported"},
      {"linea-bspline\n", Status::parse_error, "bad.bsp:1: expected 'linea-bspline VERSION'"},
      {"linea-bspline one\n", Status::parse_error,
       "bad.bsp:1: format version 'one' is not an integer"},
      {"linea-bspline 1\n", Status::parse_error,
       "bad.bsp:1: the file ends where 'degree P Q' was expected"},
      {"linea-bspline 1\nrational 0\n", Status::parse_error,
       "bad.bsp:2: expected 'degree P Q', found 'rational'"},
      {"linea-bspline 1\ndegree 0 1\n", Status::parse_error,
       "bad.bsp:2: degree_u 0 is not in 1..9"},
      {"linea-bspline 1\ndegree 1 12\n", Status::parse_error,
       "bad.bsp:2: degree_v 12 is not in 1..9"},
      {"linea-bspline 1\ndegree 1 x\n", Status::parse_error,
       "bad.bsp:2: degree_v 'x' is not an integer"},
      {"linea-bspline 1\ndegree 1\n", Status::parse_error, "bad.bsp:2: expected 'degree P Q'"},
      {"linea-bspline 1\ndegree 1 1\nrational 2\n", Status::parse_error,
       "bad.bsp:3: rational flag 2 is neither 0 nor 1"},
      {head + "knots_u 4 0 0 1\n", Status::parse_error,
       "bad.bsp:4: knots_u announces 4 knots but the line holds 3"},
      {head + "knots_u\n", Status::parse_error, "bad.bsp:4: expected 'knots_u COUNT KNOT...'"},
      {head + "knots_u 4 0 0 abc 1\n", Status::parse_error,
       "bad.bsp:4: knots_u knot 2 'abc' is not a number"},
      {head + "knots_u 4 0 0 nan 1\n", Status::parse_error,
       "bad.bsp:4: knots_u knot 2 'nan' is not a finite number"},
      {head + "knots_u 4 0 1 0 1\n", Status::parse_error,
       "bad.bsp:4: knots_u: knot 2 (0) is smaller than knot 1 (1)"},
      {head + "knots_u 4 0 0 1 1\nknots_v 5 0 0 0 1 1\n", Status::parse_error,
       "bad.bsp:5: knots_v: knot 0 (0) is repeated 3 times"},
      {head + "knots_u 4 0 0 1 1\ncontrol 2 2\n", Status::parse_error,
       "bad.bsp:5: expected 'knots_v COUNT KNOT...', found 'control'"},
      {head + knots + "control 2 3\n", Status::parse_error,
       "bad.bsp:6: control net 2 x 3 does not match the knots and degrees, which make it 2 x 2"},
      {head + knots + "control 2 2\n0 0 0\n0 1\n", Status::parse_error,
       "bad.bsp:8: control point 1 (i = 0, j = 1): expected 'x y z' (3 numbers), found 2 tokens"},
      {head + knots + "control 2 2\n0 0 0\n0 1 0 1\n", Status::parse_error,
       "bad.bsp:8: control point 1 (i = 0, j = 1): expected 'x y z' (3 numbers), found 4"},
      {head + knots + "control 2 2\n0 0 0\n0 1 0\n1 inf 0\n", Status::parse_error,
       "bad.bsp:9: control point 2 (i = 1, j = 0) y 'inf' is not a finite number"},
      {head + knots + "control 2 2\n0 0 0\n0 1 0\n1 0 0\n", Status::parse_error,
       "bad.bsp:9: the file ends after 3 of 4 control points"},
      {head + knots + net + "extra\n", Status::parse_error,
       "bad.bsp:11: unexpected 'extra' after the last control point"},
      {"linea-bspline 1\ndegree 1 1\nrational 1\n" + knots +
           "control 2 2\n0 0 0 1\n0 1 0 0\n1 0 0 1\n1 1 1 1\n",
       Status::parse_error, "bad.bsp:8: control point 1 (i = 0, j = 1): weight '0' is not > 0"},
      {"linea-bspline 1\ndegree 1 1\nrational 1\n" + knots +
           "control 2 2\n0 0 0 1\n0 1 0 -2\n1 0 0 1\n1 1 1 1\n",
       Status::parse_error, "bad.bsp:8: control point 1 (i = 0, j = 1): weight '-2' is not > 0"},
      {"linea-bspline 1\ndegree 1 1\nrational 1\n" + knots + "control 2 2\n0 0 0\n",
       Status::parse_error, "bad.bsp:7: control point 0 (i = 0, j = 0): expected 'x y z w'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    std::stringstream in(c.text);
    expect_error([&] { read_bspline(in, "bad.bsp"); }, c.status, c.message);
  }
  // The valid file these cases break does read.
  std::stringstream good(head + knots + net);
  EXPECT_NO_THROW(read_bspline(good, "good.bsp"));
}

TEST_F(BSplineFileTest, ReportsFilesThatCannotBeOpened) {
  expect_error([&] { read_bspline_file(path("missing.bsp")); }, Status::io_error,
               "cannot open '" + path("missing.bsp") + "' for reading");
  expect_error([&] { read_bspline_file(dir_.string()); }, Status::io_error, "for reading");
  expect_error([&] { write_bspline_file(path("no/such/dir.bsp"), sphere_octant(1)); },
               Status::io_error, "for writing");
}

// ---------------------------------------------------------------------- IGES

// Splits free-format IGES data into parameters, reading Hollerith strings
// whole; `last` is set to the delimiter that closed the final parameter.
std::vector<std::string> iges_parameters(const std::string& data, char& last) {
  std::vector<std::string> out;
  std::size_t i = 0;
  std::string current;
  last = 0;
  while (i < data.size()) {
    const char c = data[i];
    // Blanks around parameters (line padding) mean nothing.
    if (c == ' ') {
      ++i;
      continue;
    }
    if (c == ',' || c == ';') {
      out.push_back(current);
      current.clear();
      last = c;
      ++i;
      if (c == ';') break;
      continue;
    }
    if (current.empty() && std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < data.size() && std::isdigit(static_cast<unsigned char>(data[j]))) ++j;
      if (j < data.size() && data[j] == 'H') {
        const std::size_t n = std::stoul(data.substr(i, j - i));
        current = data.substr(j + 1, n);
        i = j + 1 + n;
        continue;
      }
    }
    current += c;
    ++i;
  }
  return out;
}

double iges_number(const std::string& text) {
  std::string t = text;
  for (char& c : t) {
    if (c == 'D') c = 'E';
  }
  double value = 0.0;
  const auto result = std::from_chars(t.data(), t.data() + t.size(), value);
  EXPECT_EQ(result.ptr, t.data() + t.size()) << "'" << text << "' is not a number";
  return value;
}

struct IgesFile {
  std::vector<std::string> start, global, directory, parameter, terminate;
};

IgesFile split_iges(const std::string& text) {
  IgesFile f;
  std::istringstream in(text);
  std::string line;
  std::string order;
  std::map<char, int> next_sequence;
  while (std::getline(in, line)) {
    EXPECT_EQ(line.size(), 80u) << "'" << line << "'";
    if (line.size() != 80) continue;
    const char section = line[72];
    if (order.empty() || order.back() != section) order += section;
    const int sequence = std::stoi(line.substr(73));
    EXPECT_EQ(sequence, ++next_sequence[section]) << line;
    const std::string data = line.substr(0, 72);
    switch (section) {
      case 'S':
        f.start.push_back(data);
        break;
      case 'G':
        f.global.push_back(data);
        break;
      case 'D':
        f.directory.push_back(data);
        break;
      case 'P':
        f.parameter.push_back(data);
        break;
      case 'T':
        f.terminate.push_back(data);
        break;
      default:
        ADD_FAILURE() << "unknown section letter in '" << line << "'";
    }
  }
  EXPECT_EQ(order, "SGDPT");
  return f;
}

void check_iges(const BSplineSurface& s, const std::string& text) {
  const IgesFile f = split_iges(text);
  ASSERT_EQ(f.directory.size(), 2u);
  ASSERT_EQ(f.terminate.size(), 1u);
  ASSERT_FALSE(f.parameter.empty());

  // Terminate: the record counts.
  const std::string& t = f.terminate[0];
  EXPECT_EQ(t.substr(0, 1), "S");
  EXPECT_EQ(std::stoi(t.substr(1, 7)), static_cast<int>(f.start.size()));
  EXPECT_EQ(t.substr(8, 1), "G");
  EXPECT_EQ(std::stoi(t.substr(9, 7)), static_cast<int>(f.global.size()));
  EXPECT_EQ(t.substr(16, 1), "D");
  EXPECT_EQ(std::stoi(t.substr(17, 7)), 2);
  EXPECT_EQ(t.substr(24, 1), "P");
  EXPECT_EQ(std::stoi(t.substr(25, 7)), static_cast<int>(f.parameter.size()));

  // Directory entry: nine 8-column fields per record.
  const auto field = [&](int record, int n) {
    return f.directory[static_cast<std::size_t>(record)].substr(
        static_cast<std::size_t>(8 * (n - 1)), 8);
  };
  EXPECT_EQ(std::stoi(field(0, 1)), 128);
  EXPECT_EQ(std::stoi(field(0, 2)), 1);  // parameter data starts at P1
  EXPECT_EQ(field(0, 9), "00000000");
  EXPECT_EQ(std::stoi(field(1, 1)), 128);
  EXPECT_EQ(std::stoi(field(1, 4)), static_cast<int>(f.parameter.size()));
  EXPECT_EQ(std::stoi(field(1, 5)), 0);  // form 0

  // Global section.
  std::string global;
  for (const std::string& g : f.global) global += g;
  char last = 0;
  const std::vector<std::string> gp = iges_parameters(global, last);
  EXPECT_EQ(last, ';');
  ASSERT_EQ(gp.size(), 25u);
  EXPECT_EQ(gp[0], ",");
  EXPECT_EQ(gp[1], ";");
  EXPECT_EQ(gp[3], "part.igs");
  EXPECT_EQ(gp[13], "2");
  EXPECT_EQ(gp[14], "MM");
  EXPECT_EQ(gp[17], "20240229.235958");
  EXPECT_EQ(gp[22], "11");
  EXPECT_EQ(gp[20], "A. Stylist");

  // Parameter data: 64 data columns, then the DE pointer.
  std::string data;
  for (const std::string& p : f.parameter) {
    EXPECT_EQ(p[64], ' ');
    EXPECT_EQ(std::stoi(p.substr(65, 7)), 1);
    data += p.substr(0, 64);
  }
  const std::vector<std::string> pd = iges_parameters(data, last);
  EXPECT_EQ(last, ';');
  const int nu = s.count_u(), nv = s.count_v();
  const std::size_t knots = s.knots_u().size() + s.knots_v().size();
  const std::size_t expected = 10 + knots + 4 * static_cast<std::size_t>(nu * nv) + 4;
  ASSERT_EQ(pd.size(), expected);
  EXPECT_EQ(pd[0], "128");
  EXPECT_EQ(std::stoi(pd[1]), nu - 1);
  EXPECT_EQ(std::stoi(pd[2]), nv - 1);
  EXPECT_EQ(std::stoi(pd[3]), s.degree_u());
  EXPECT_EQ(std::stoi(pd[4]), s.degree_v());
  EXPECT_EQ(pd[7], s.is_rational() ? "0" : "1");
  EXPECT_EQ(pd[8], "0");
  EXPECT_EQ(pd[9], "0");
  std::size_t at = 10;
  for (double k : s.knots_u().knots()) EXPECT_TRUE(same_bits(iges_number(pd[at++]), k));
  for (double k : s.knots_v().knots()) EXPECT_TRUE(same_bits(iges_number(pd[at++]), k));
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) EXPECT_TRUE(same_bits(iges_number(pd[at++]), s.weight(i, j)));
  }
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(same_bits(iges_number(pd[at++]), s.control_point(i, j)[c]))
            << "point (" << i << ", " << j << ")";
      }
    }
  }
  EXPECT_EQ(iges_number(pd[at++]), s.u_start());
  EXPECT_EQ(iges_number(pd[at++]), s.u_end());
  EXPECT_EQ(iges_number(pd[at++]), s.v_start());
  EXPECT_EQ(iges_number(pd[at++]), s.v_end());
  // Every real carries a decimal point.
  for (std::size_t i = 10; i < pd.size(); ++i) {
    EXPECT_NE(pd[i].find('.'), std::string::npos) << pd[i];
  }
}

IgesOptions test_options() {
  IgesOptions o;
  o.file_name = "part.igs";
  o.author = "A. Stylist";
  o.timestamp = "20240229.235958";
  return o;
}

TEST(Iges, WritesEntity128ForRationalAndPolynomialSurfaces) {
  const BSplineSurface cylinder = quarter_cylinder(2.0, 3.0, 2);
  std::stringstream a;
  write_iges(a, cylinder, test_options());
  check_iges(cylinder, a.str());

  const BSplineSurface poly = random_surface(3, 2, 9, 7, false, 55);
  std::stringstream b;
  write_iges(b, poly, test_options());
  check_iges(poly, b.str());
  // Reproducible with a fixed timestamp.
  std::stringstream c;
  write_iges(c, poly, test_options());
  EXPECT_EQ(b.str(), c.str());
}

TEST(Iges, FlagsClosedDirections) {
  // A full cylinder: the first and last rows of the net coincide along u.
  const double r = 1.0;
  const std::vector<Vec3> circle = {{r, 0, 0},   {r, r, 0},  {0, r, 0},  {-r, r, 0}, {-r, 0, 0},
                                    {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 2; ++j) {
      points.push_back({circle[i][0], circle[i][1], 1.0 * j});
      weights.push_back(i % 2 == 1 ? kHalfSqrt2 : 1.0);
    }
  }
  const BSplineSurface s(2, 1, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}, {0, 0, 1, 1},
                         points, weights);
  std::stringstream out;
  write_iges(out, s, test_options());
  check_iges(s, out.str());
  const IgesFile f = split_iges(out.str());
  std::string data;
  for (const std::string& p : f.parameter) data += p.substr(0, 64);
  char last = 0;
  const std::vector<std::string> pd = iges_parameters(data, last);
  EXPECT_EQ(pd[5], "1");  // closed in u
  EXPECT_EQ(pd[6], "0");  // open in v
}

TEST(Iges, RejectsBadOptions) {
  const BSplineSurface s = sphere_octant(1.0);
  std::stringstream out;
  IgesOptions o = test_options();
  o.timestamp = "2024-02-29";
  expect_error([&] { write_iges(out, s, o); }, Status::invalid_argument,
               "options.timestamp: '2024-02-29' is not of the form YYYYMMDD.HHNNSS");
  o = test_options();
  o.author = "tab\there";
  expect_error([&] { write_iges(out, s, o); }, Status::invalid_argument,
               "options.author: IGES text must be printable ASCII");
  o = test_options();
  o.product_id.clear();
  expect_error([&] { write_iges(out, s, o); }, Status::invalid_argument,
               "options.product_id: must not be empty");
  o = test_options();
  o.resolution = 0.0;
  expect_error([&] { write_iges(out, s, o); }, Status::invalid_argument, "options.resolution: 0");
}

TEST_F(BSplineFileTest, WritesIgesFilesWithTheCurrentTime) {
  const std::string file = path("octant.igs");
  IgesOptions o = test_options();
  o.timestamp.clear();
  write_iges_file(file, sphere_octant(1.0), o);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const IgesFile f = split_iges(text.str());
  EXPECT_EQ(f.directory.size(), 2u);
  expect_error([&] { write_iges_file(path("no/dir.igs"), sphere_octant(1.0)); }, Status::io_error,
               "for writing");
}

}  // namespace
