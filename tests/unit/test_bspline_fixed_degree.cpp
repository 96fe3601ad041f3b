// Unit tests of the fixed-degree evaluation kernels: bit for bit the runtime-degree ones.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/bspline/evaluation_kernels.h"
#include "core/bspline/knot_vector.h"

namespace {

using namespace linea::bspline;

// Clamped knots on [0, 1] with uneven spans and, for degree >= 2, one
// interior knot repeated twice (where lower-degree functions vanish).
std::vector<double> uneven_knots(int degree, int spans, std::mt19937& rng) {
  std::uniform_real_distribution<double> gap(0.3, 1.7);
  std::vector<double> gaps;
  double sum = 0.0;
  for (int i = 0; i < spans; ++i) {
    gaps.push_back(gap(rng));
    sum += gaps.back();
  }
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
  double at = 0.0;
  for (int i = 0; i + 1 < spans; ++i) {
    at += gaps[static_cast<std::size_t>(i)] / sum;
    knots.push_back(at);
    if (degree >= 2 && i == spans / 2) knots.push_back(at);
  }
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), 1.0);
  return knots;
}

// Both ends, every knot and random parameters.
std::vector<double> parameters(const KnotVector& k, std::mt19937& rng) {
  std::vector<double> t(k.knots());
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int i = 0; i < 60; ++i) t.push_back(any(rng));
  return t;
}

// Bit for bit, so that -0.0 against 0.0 or a last-bit difference fails.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <int P>
int compare_basis(std::mt19937& rng) {
  int compared = 0;
  const KnotVector k(P, uneven_knots(P, P + 5, rng));
  for (const double t : parameters(k, rng)) {
    const int span = k.find_span(t);
    for (int order = 0; order <= 2; ++order) {
      KnotVector::LowOrderBasis fixed{};
      KnotVector::LowOrderBasis general{};
      detail::low_order_basis<P>(k.knots().data(), k.reciprocals(span), span, P, t, order, fixed);
      detail::low_order_basis<0>(k.knots().data(), k.reciprocals(span), span, P, t, order, general);
      for (int row = 0; row <= order; ++row) {
        for (int j = 0; j <= P; ++j) {
          EXPECT_TRUE(same_bits(fixed[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)],
                                general[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)]))
              << "degree " << P << " order " << order << " row " << row << " function " << j
              << " at " << t;
          ++compared;
        }
      }
      // The public routine takes the fixed kernel for this degree.
      KnotVector::LowOrderBasis routed{};
      k.low_order_derivatives(span, t, order, routed);
      for (int row = 0; row <= order; ++row) {
        for (int j = 0; j <= P; ++j) {
          EXPECT_TRUE(same_bits(routed[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)],
                                general[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)]));
        }
      }
    }
    std::array<double, max_degree + 1> fixed{};
    std::array<double, max_degree + 1> general{};
    detail::basis_functions_in_place<P>(k.knots().data(), k.reciprocals(span), span, P, t, fixed.data());
    detail::basis_functions_in_place<0>(k.knots().data(), k.reciprocals(span), span, P, t, general.data());
    for (int j = 0; j <= P; ++j) EXPECT_TRUE(same_bits(fixed[static_cast<std::size_t>(j)], general[static_cast<std::size_t>(j)]));
  }
  return compared;
}

TEST(FixedDegreeKernels, BasisEqualsTheRuntimeDegreeKernelBitForBit) {
  std::mt19937 rng(21);
  int compared = compare_basis<1>(rng);
  compared += compare_basis<2>(rng);
  compared += compare_basis<3>(rng);
  compared += compare_basis<4>(rng);
  compared += compare_basis<5>(rng);
  EXPECT_GT(compared, 3000);
}

// A net with coordinates of mixed signs and magnitudes, so that the order
// of every sum shows in the last bits.
std::vector<Vec3> random_net(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::vector<Vec3> net(static_cast<std::size_t>(count));
  for (Vec3& x : net) x = {coordinate(rng), 1e3 * coordinate(rng), 1e-3 * coordinate(rng)};
  return net;
}

template <int Order, int P, int Q>
int compare_sums(std::mt19937& rng) {
  int compared = 0;
  const KnotVector ku(P, uneven_knots(P, P + 3, rng));
  const KnotVector kv(Q, uneven_knots(Q, Q + 4, rng));
  const int count_v = kv.control_count();
  const std::vector<Vec3> net = random_net(ku.control_count() * count_v, rng);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int trial = 0; trial < 25; ++trial) {
    const double u = trial == 0 ? 0.0 : trial == 1 ? 1.0 : any(rng);
    const double v = trial == 0 ? 1.0 : trial == 1 ? 0.0 : any(rng);
    const int su = ku.find_span(u), sv = kv.find_span(v);
    KnotVector::LowOrderBasis nu{}, nv{};
    detail::low_order_basis<0>(ku.knots().data(), ku.reciprocals(su), su, P, u, Order, nu);
    detail::low_order_basis<0>(kv.knots().data(), kv.reciprocals(sv), sv, Q, v, Order, nv);
    const Vec3* corner = net.data() + (su - P) * count_v + (sv - Q);
    constexpr int size = (Order + 1) * (Order + 1);
    std::array<Vec3, size> fixed{}, general{};
    detail::polynomial_sums<Order, P, Q>(corner, count_v, P, Q, nu, nv, fixed.data());
    detail::polynomial_sums<Order, 0, 0>(corner, count_v, P, Q, nu, nv, general.data());
    for (int k = 0; k <= Order; ++k) {
      for (int l = 0; k + l <= Order; ++l) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_TRUE(same_bits(fixed[static_cast<std::size_t>(k * (Order + 1) + l)][static_cast<std::size_t>(c)],
                                general[static_cast<std::size_t>(k * (Order + 1) + l)][static_cast<std::size_t>(c)]))
              << "degrees " << P << ", " << Q << " derivative (" << k << ", " << l << ") at (" << u
              << ", " << v << ")";
          ++compared;
        }
      }
    }
  }
  return compared;
}

template <int Order, int P>
int compare_sums_all_q(std::mt19937& rng) {
  return compare_sums<Order, P, 1>(rng) + compare_sums<Order, P, 2>(rng) +
         compare_sums<Order, P, 3>(rng) + compare_sums<Order, P, 4>(rng) +
         compare_sums<Order, P, 5>(rng);
}

template <int Order>
int compare_sums_all(std::mt19937& rng) {
  return compare_sums_all_q<Order, 1>(rng) + compare_sums_all_q<Order, 2>(rng) +
         compare_sums_all_q<Order, 3>(rng) + compare_sums_all_q<Order, 4>(rng) +
         compare_sums_all_q<Order, 5>(rng);
}

TEST(FixedDegreeKernels, SumsEqualTheRuntimeDegreeKernelBitForBit) {
  std::mt19937 rng(34);
  const int compared = compare_sums_all<0>(rng) + compare_sums_all<1>(rng) + compare_sums_all<2>(rng);
  // 25 degree pairs, 25 points each, 1 + 3 + 6 derivatives of 3 coordinates.
  EXPECT_EQ(compared, 25 * 25 * 10 * 3);
}

// What the surface routes through the kernels (degrees 1-5 fixed, 6
// variable, mixed pairs) agrees with the runtime-degree kernels on the
// same bases, and point() with evaluate().
TEST(FixedDegreeKernels, SurfaceEvaluationRoutesToTheSameSums) {
  std::mt19937 rng(55);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  const std::vector<std::pair<int, int>> degrees{{1, 1}, {3, 3}, {5, 5}, {3, 5}, {5, 2}, {6, 6}, {6, 3}};
  for (const auto& [p, q] : degrees) {
    const KnotVector ku(p, uneven_knots(p, p + 3, rng));
    const KnotVector kv(q, uneven_knots(q, q + 2, rng));
    const BSplineSurface s(ku, kv, random_net(ku.control_count() * kv.control_count(), rng));
    for (int trial = 0; trial < 30; ++trial) {
      const double u = any(rng), v = any(rng);
      const int su = ku.find_span(u), sv = kv.find_span(v);
      KnotVector::LowOrderBasis nu{}, nv{};
      detail::low_order_basis<0>(ku.knots().data(), ku.reciprocals(su), su, p, u, 2, nu);
      detail::low_order_basis<0>(kv.knots().data(), kv.reciprocals(sv), sv, q, v, 2, nv);
      std::array<Vec3, 9> want{};
      detail::polynomial_sums<2, 0, 0>(s.control_points().data() + s.index(su - p, sv - q),
                                       s.count_v(), p, q, nu, nv, want.data());
      const SurfacePoint e = s.evaluate(u, v);
      EXPECT_EQ(e.position, want[0]) << "degrees " << p << ", " << q;
      EXPECT_EQ(e.dv, want[1]);
      EXPECT_EQ(e.dvv, want[2]);
      EXPECT_EQ(e.du, want[3]);
      EXPECT_EQ(e.duv, want[4]);
      EXPECT_EQ(e.duu, want[6]);
      EXPECT_EQ(s.point(u, v), want[0]);
      const BSplineSurface::Basis bu = s.basis_u(u), bv = s.basis_v(v);
      const SurfacePoint g = s.evaluate(s.row_sums(bu, bv.span), bv);
      EXPECT_EQ(g.position, want[0]);
      EXPECT_EQ(g.duv, want[4]);
      EXPECT_EQ(g.dvv, want[2]);
    }
  }
}

}  // namespace

// The derivative-only v sums (what a curvature sample takes) are the full
// sums bit for bit without the position, and try_gaussian from row sums
// is try_gaussian from the two bases.
template <int Q>
int compare_derivative_sums(std::mt19937& rng) {
  int compared = 0;
  const KnotVector kv(Q, uneven_knots(Q, Q + 4, rng));
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (int trial = 0; trial < 25; ++trial) {
    const double v = trial == 0 ? 0.0 : trial == 1 ? 1.0 : std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    KnotVector::LowOrderBasis nv{};
    detail::low_order_basis<0>(kv.knots().data(), kv.reciprocals(kv.find_span(v)), kv.find_span(v), Q, v, 2, nv);
    detail::RowTable row{};
    for (auto& order : row) {
      for (auto& point : order) {
        for (double& c : point) c = coordinate(rng);
      }
    }
    std::array<Vec3, 9> full{}, derivatives{}, general{};
    detail::v_sums<2, Q>(row, Q, nv, full.data());
    detail::v_sums<2, Q, false>(row, Q, nv, derivatives.data());
    detail::v_sums<2, 0, false>(row, Q, nv, general.data());  // the variable-degree kernel
    EXPECT_EQ(derivatives[0], (Vec3{0.0, 0.0, 0.0}));
    EXPECT_EQ(general[0], (Vec3{0.0, 0.0, 0.0}));
    for (const std::size_t k : {1u, 2u, 3u, 4u, 6u}) {
      for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_TRUE(same_bits(full[k][c], derivatives[k][c]))
            << "degree " << Q << " entry " << k << " at " << v;
        EXPECT_TRUE(same_bits(full[k][c], general[k][c]));
        ++compared;
      }
    }
  }
  return compared;
}

TEST(FixedDegreeKernels, CurvatureSumsAreTheFullSumsWithoutThePosition) {
  std::mt19937 rng(89);
  const int compared = compare_derivative_sums<1>(rng) + compare_derivative_sums<2>(rng) +
                       compare_derivative_sums<3>(rng) + compare_derivative_sums<4>(rng) +
                       compare_derivative_sums<5>(rng) + compare_derivative_sums<6>(rng);
  EXPECT_EQ(compared, 6 * 25 * 5 * 3);

  std::uniform_real_distribution<double> any(0.0, 1.0);
  const std::vector<std::pair<int, int>> degrees{{3, 3}, {5, 5}, {3, 5}, {6, 2}};
  for (const auto& [p, q] : degrees) {
    const KnotVector ku(p, uneven_knots(p, p + 3, rng));
    const KnotVector kv(q, uneven_knots(q, q + 2, rng));
    const BSplineSurface s(ku, kv, random_net(ku.control_count() * kv.control_count(), rng));
    for (int trial = 0; trial < 30; ++trial) {
      const BSplineSurface::Basis bu = s.basis_u(any(rng)), bv = s.basis_v(any(rng));
      const std::optional<double> want = s.try_gaussian(bu, bv);
      const std::optional<double> got = s.try_gaussian(s.row_sums(bu, bv.span), bv);
      ASSERT_EQ(got.has_value(), want.has_value()) << "degrees " << p << ", " << q;
      if (want) EXPECT_TRUE(same_bits(*got, *want)) << "degrees " << p << ", " << q;
    }
  }
}
