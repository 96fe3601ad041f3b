// Unit tests of the column-ordered sums of polynomial_sums: bit for bit u_sums then v_sums, all fixed degrees.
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

// polynomial_sums_by_column against the two passes it replaces (the plain
// u_sums, then v_sums) at random points of a net of mixed magnitudes (so
// that any change of order shows in the last bits), span ends included;
// returns how many coordinates differ.
template <int Order, int P, int Q>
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
    std::array<Vec3, (Order + 1) * (Order + 1)> by_column{}, two_passes{};
    detail::polynomial_sums_by_column<Order, P, Q>(corner, count_v, P, nu, nv, by_column.data());
    detail::RowTable row{};
    detail::u_sums<Order, P, Q, true>(corner, count_v, P, Q, nu, row);
    detail::v_sums<Order, Q>(row, Q, nv, two_passes.data());
    for (std::size_t e = 0; e < by_column.size(); ++e)
      for (int a = 0; a < 3; ++a)
        if (bits(by_column[e][static_cast<std::size_t>(a)]) !=
            bits(two_passes[e][static_cast<std::size_t>(a)]))
          ++count;
  }
  return count;
}

template <int Order, int P>
int differing_all_q(std::mt19937& rng) {
  return differing<Order, P, 1>(rng) + differing<Order, P, 2>(rng) + differing<Order, P, 3>(rng) +
         differing<Order, P, 4>(rng) + differing<Order, P, 5>(rng);
}

template <int Order>
int differing_all(std::mt19937& rng) {
  return differing_all_q<Order, 1>(rng) + differing_all_q<Order, 2>(rng) +
         differing_all_q<Order, 3>(rng) + differing_all_q<Order, 4>(rng) +
         differing_all_q<Order, 5>(rng);
}

TEST(ColumnSums, EqualTheTwoPassSumsBitForBit) {
  std::mt19937 rng(73);
  EXPECT_EQ(differing_all<0>(rng), 0);
  EXPECT_EQ(differing_all<1>(rng), 0);
  EXPECT_EQ(differing_all<2>(rng), 0);
}

}  // namespace
