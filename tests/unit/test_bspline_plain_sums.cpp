// Unit tests of the plain-loop evaluation sums (the AVX build's forms): bit for bit their references, all fixed degrees.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "core/bspline/evaluation_kernels.h"
#include "core/bspline/knot_vector.h"

namespace {

using linea::bspline::KnotVector;
using linea::subdiv::Vec3;
namespace detail = linea::bspline::detail;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Coordinates of two result tables that differ in any bit.
template <std::size_t N>
int differing_bits(const std::array<Vec3, N>& a, const std::array<Vec3, N>& b) {
  int count = 0;
  for (std::size_t e = 0; e < N; ++e)
    for (std::size_t c = 0; c < 3; ++c)
      if (bits(a[e][c]) != bits(b[e][c])) ++count;
  return count;
}

// Clamped knots of `spans` spans of uneven widths on [0, 1].
std::vector<double> knots(int degree, int spans, std::mt19937& rng) {
  std::uniform_real_distribution<double> gap(0.3, 1.7);
  std::vector<double> widths(static_cast<std::size_t>(spans));
  double sum = 0.0;
  for (double& w : widths) sum += (w = gap(rng));
  std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
  double at = 0.0;
  for (int i = 0; i + 1 < spans; ++i) k.push_back(at += widths[static_cast<std::size_t>(i)] / sum);
  k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
  return k;
}

// The plain and the Eigen-array forms of polynomial_sums and of u_sums.
struct PlainAgainstEigen {
  template <int Order, int P, int Q>
  static int differing_at(const Vec3* corner, int count_v, const KnotVector::LowOrderBasis& nu,
                          const KnotVector::LowOrderBasis& nv) {
    std::array<Vec3, (Order + 1) * (Order + 1)> plain{}, eigen{};
    detail::polynomial_sums<Order, P, Q, true>(corner, count_v, P, Q, nu, nv, plain.data());
    detail::polynomial_sums<Order, P, Q, false>(corner, count_v, P, Q, nu, nv, eigen.data());
    int count = differing_bits(plain, eigen);
    detail::RowTable row_plain{}, row_eigen{};
    detail::u_sums<Order, P, Q, true>(corner, count_v, P, Q, nu, row_plain);
    detail::u_sums<Order, P, Q, false>(corner, count_v, P, Q, nu, row_eigen);
    if (std::memcmp(&row_plain, &row_eigen, sizeof row_plain) != 0) ++count;
    return count;
  }
};

// polynomial_sums_by_column against the two passes it replaces (the plain u_sums, then v_sums).
struct ByColumnAgainstTwoPasses {
  template <int Order, int P, int Q>
  static int differing_at(const Vec3* corner, int count_v, const KnotVector::LowOrderBasis& nu,
                          const KnotVector::LowOrderBasis& nv) {
    std::array<Vec3, (Order + 1) * (Order + 1)> by_column{}, two_passes{};
    detail::polynomial_sums_by_column<Order, P, Q>(corner, count_v, P, nu, nv, by_column.data());
    detail::RowTable row{};
    detail::u_sums<Order, P, Q, true>(corner, count_v, P, Q, nu, row);
    detail::v_sums<Order, Q>(row, Q, nv, two_passes.data());
    return differing_bits(by_column, two_passes);
  }
};

// Two forms of the sums of order `Order` compared by `Forms` at random
// points of a net of mixed magnitudes (so that any change of order shows in
// the last bits), span ends included; returns how many coordinates differ.
template <typename Forms, int Order, int P, int Q>
int differing(std::mt19937& rng) {
  const KnotVector ku(P, knots(P, P + 3, rng)), kv(Q, knots(Q, Q + 4, rng));
  const int count_v = kv.control_count();
  std::uniform_real_distribution<double> c(-3.0, 3.0), any(0.0, 1.0);
  std::vector<Vec3> net(static_cast<std::size_t>(ku.control_count() * count_v));
  for (Vec3& x : net) x = {c(rng), 1e3 * c(rng), 1e-3 * c(rng)};
  int count = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double u = trial == 0 ? 0.0 : any(rng), v = trial == 0 ? 1.0 : any(rng);
    const int su = ku.find_span(u), sv = kv.find_span(v);
    KnotVector::LowOrderBasis nu{}, nv{};
    ku.low_order_derivatives(su, u, Order, nu);
    kv.low_order_derivatives(sv, v, Order, nv);
    const Vec3* corner = net.data() + (su - P) * count_v + (sv - Q);
    count += Forms::template differing_at<Order, P, Q>(corner, count_v, nu, nv);
  }
  return count;
}

template <typename Forms, int Order, int P>
int differing_all_q(std::mt19937& rng) {
  return differing<Forms, Order, P, 1>(rng) + differing<Forms, Order, P, 2>(rng) +
         differing<Forms, Order, P, 3>(rng) + differing<Forms, Order, P, 4>(rng) +
         differing<Forms, Order, P, 5>(rng);
}

template <typename Forms, int Order>
int differing_all(std::mt19937& rng) {
  return differing_all_q<Forms, Order, 1>(rng) + differing_all_q<Forms, Order, 2>(rng) +
         differing_all_q<Forms, Order, 3>(rng) + differing_all_q<Forms, Order, 4>(rng) +
         differing_all_q<Forms, Order, 5>(rng);
}

TEST(PlainRowSums, EqualTheEigenArraySumsBitForBit) {
  std::mt19937 rng(71);
  EXPECT_EQ((differing_all<PlainAgainstEigen, 0>(rng)), 0);
  EXPECT_EQ((differing_all<PlainAgainstEigen, 1>(rng)), 0);
  EXPECT_EQ((differing_all<PlainAgainstEigen, 2>(rng)), 0);
}

TEST(ColumnSums, EqualTheTwoPassSumsBitForBit) {
  std::mt19937 rng(73);
  EXPECT_EQ((differing_all<ByColumnAgainstTwoPasses, 0>(rng)), 0);
  EXPECT_EQ((differing_all<ByColumnAgainstTwoPasses, 1>(rng)), 0);
  EXPECT_EQ((differing_all<ByColumnAgainstTwoPasses, 2>(rng)), 0);
}

}  // namespace
