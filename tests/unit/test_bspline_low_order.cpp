// Unit tests of the low-order basis routine and the surface sums built on it, against A2.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/bspline/bspline_surface.h"
#include "core/bspline/knot_vector.h"
#include "core/error.h"

namespace {

using namespace linea::bspline;

// Clamped knots on [0, 1] with `spans` uneven spans and, for degree >= 2, one
// interior knot repeated twice (a place where lower-degree functions vanish).
std::vector<double> uneven_knots(int degree, int spans, std::mt19937& rng) {
  std::uniform_real_distribution<double> gap(0.3, 1.7);
  std::vector<double> interior;
  double sum = 0.0;
  std::vector<double> gaps;
  for (int i = 0; i < spans; ++i) {
    gaps.push_back(gap(rng));
    sum += gaps.back();
  }
  double at = 0.0;
  for (int i = 0; i + 1 < spans; ++i) {
    at += gaps[static_cast<std::size_t>(i)] / sum;
    interior.push_back(at);
    if (degree >= 2 && i == spans / 2) interior.push_back(at);
  }
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), 1.0);
  return knots;
}

// Parameters to test on: both ends, every knot, and random points.
std::vector<double> parameters(const KnotVector& k, std::mt19937& rng) {
  std::vector<double> t(k.knots());
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int i = 0; i < 40; ++i) t.push_back(any(rng));
  return t;
}

TEST(LowOrderBasis, EqualsTheGeneralAlgorithm) {
  std::mt19937 rng(5);
  int compared = 0;
  for (int p = 1; p <= 5; ++p) {
    const KnotVector k(p, uneven_knots(p, p + 4, rng));
    for (const double t : parameters(k, rng)) {
      const int span = k.find_span(t);
      for (int order = 0; order <= 2; ++order) {
        const Eigen::MatrixXd general = k.basis_function_derivatives(span, t, order);
        KnotVector::LowOrderBasis low;
        k.low_order_derivatives(span, t, order, low);
        for (int row = 0; row <= order; ++row) {
          // Derivatives grow with the inverse knot spacing: compare relative
          // to the row's largest entry.
          const double scale = general.row(row).cwiseAbs().maxCoeff() + 1.0;
          for (int j = 0; j <= p; ++j) {
            EXPECT_NEAR(low[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)],
                        general(row, j), 1e-14 * scale)
                << "degree " << p << " order " << order << " row " << row << " function " << j
                << " at " << t;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 2000);
}

TEST(LowOrderBasis, RowsAboveTheDegreeAreZero) {
  const KnotVector k(1, {0.0, 0.0, 0.25, 1.0, 1.0});
  KnotVector::LowOrderBasis low;
  for (auto& row : low) row.fill(7.0);
  k.low_order_derivatives(k.find_span(0.6), 0.6, 2, low);
  EXPECT_DOUBLE_EQ(low[0][0] + low[0][1], 1.0);
  EXPECT_DOUBLE_EQ(low[1][0], -1.0 / 0.75);
  EXPECT_DOUBLE_EQ(low[1][1], 1.0 / 0.75);
  EXPECT_EQ(low[2][0], 0.0);
  EXPECT_EQ(low[2][1], 0.0);
}

// S^(k,l) = sum_r sum_s N_r^(k)(u) N_s^(l)(v) P_rs, summed here from the
// general basis tables.
Vec3 reference(const BSplineSurface& s, double u, double v, int k, int l) {
  const int su = s.knots_u().find_span(u);
  const int sv = s.knots_v().find_span(v);
  const Eigen::MatrixXd nu = s.knots_u().basis_function_derivatives(su, u, k);
  const Eigen::MatrixXd nv = s.knots_v().basis_function_derivatives(sv, v, l);
  Vec3 sum{0.0, 0.0, 0.0};
  for (int r = 0; r <= s.degree_u(); ++r) {
    for (int c = 0; c <= s.degree_v(); ++c) {
      const Vec3& x = s.control_point(su - s.degree_u() + r, sv - s.degree_v() + c);
      for (int d = 0; d < 3; ++d) sum[static_cast<std::size_t>(d)] += nu(k, r) * nv(l, c) * x[static_cast<std::size_t>(d)];
    }
  }
  return sum;
}

double gap(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
double size(const Vec3& a) {
  return std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
}

TEST(LowOrderBasis, SurfaceEvaluationMatchesTheGeneralSums) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int p = 1; p <= 5; ++p) {
    for (const int q : {1, p, 5}) {
      const KnotVector ku(p, uneven_knots(p, p + 3, rng));
      const KnotVector kv(q, uneven_knots(q, q + 2, rng));
      std::vector<Vec3> net(static_cast<std::size_t>(ku.control_count() * kv.control_count()));
      for (Vec3& x : net) x = {coordinate(rng), coordinate(rng), coordinate(rng)};
      const BSplineSurface s(ku, kv, net);
      for (int trial = 0; trial < 30; ++trial) {
        const double u = trial == 0 ? 0.0 : trial == 1 ? 1.0 : any(rng);
        const double v = trial == 0 ? 1.0 : trial == 1 ? 0.0 : any(rng);
        const SurfacePoint e = s.evaluate(u, v);
        const std::array<std::pair<Vec3, std::array<int, 2>>, 6> parts{{
            {e.position, {0, 0}},
            {e.du, {1, 0}},
            {e.dv, {0, 1}},
            {e.duu, {2, 0}},
            {e.duv, {1, 1}},
            {e.dvv, {0, 2}},
        }};
        for (const auto& [value, kl] : parts) {
          const Vec3 want = reference(s, u, v, kl[0], kl[1]);
          EXPECT_LE(gap(value, want), 1e-13 * (size(want) + 1.0))
              << "degrees " << p << ", " << q << " derivative (" << kl[0] << ", " << kl[1]
              << ") at (" << u << ", " << v << ")";
        }
        // point() and evaluate() make the same sums.
        EXPECT_EQ(s.point(u, v), e.position);
        // A grid evaluation from kept bases is the same evaluation.
        const SurfacePoint g = s.evaluate(s.basis_u(u), s.basis_v(v));
        EXPECT_EQ(g.position, e.position);
        EXPECT_EQ(g.duu, e.duu);
        EXPECT_EQ(g.dvv, e.dvv);
        // The general route (order 3) agrees on the orders both compute.
        const auto d3 = s.derivatives(u, v, 3);
        EXPECT_LE(gap(d3[1][1], e.duv), 1e-13 * (size(e.duv) + 1.0));
        EXPECT_LE(gap(d3[2][0], e.duu), 1e-13 * (size(e.duu) + 1.0));
      }
    }
  }
}

TEST(LowOrderBasis, RowSumsFinishTheSameEvaluation) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (const int p : {1, 3, 5}) {
    const KnotVector ku(p, uneven_knots(p, p + 3, rng));
    const KnotVector kv(3, uneven_knots(3, 6, rng));
    std::vector<Vec3> net(static_cast<std::size_t>(ku.control_count() * kv.control_count()));
    for (Vec3& x : net) x = {coordinate(rng), coordinate(rng), coordinate(rng)};
    const BSplineSurface s(ku, kv, net);
    for (int trial = 0; trial < 20; ++trial) {
      const BSplineSurface::Basis bu = s.basis_u(any(rng));
      const BSplineSurface::Basis bv = s.basis_v(any(rng));
      const BSplineSurface::RowSums sums = s.row_sums(bu, bv.span);
      const SurfacePoint a = s.evaluate(sums, bv);
      const SurfacePoint b = s.evaluate(bu, bv);
      EXPECT_EQ(a.position, b.position);
      EXPECT_EQ(a.du, b.du);
      EXPECT_EQ(a.dv, b.dv);
      EXPECT_EQ(a.duu, b.duu);
      EXPECT_EQ(a.duv, b.duv);
      EXPECT_EQ(a.dvv, b.dvv);
      EXPECT_EQ(s.try_gaussian(sums, bv), s.try_gaussian(bu, bv));
    }
    // Another span's basis, a span that does not exist, a rational surface.
    const BSplineSurface::Basis b0 = s.basis_v(0.0);
    const BSplineSurface::Basis b1 = s.basis_v(1.0);
    ASSERT_NE(b0.span, b1.span);
    const BSplineSurface::RowSums sums = s.row_sums(s.basis_u(0.5), b0.span);
    EXPECT_THROW(s.evaluate(sums, b1), linea::Error);
    EXPECT_THROW(s.row_sums(s.basis_u(0.5), 0), linea::Error);
    const BSplineSurface rational(ku, kv, net, std::vector<double>(net.size(), 2.0));
    EXPECT_THROW(rational.row_sums(rational.basis_u(0.5), b0.span), linea::Error);
  }
}

}  // namespace
