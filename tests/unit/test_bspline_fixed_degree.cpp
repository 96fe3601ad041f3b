// Unit tests of the fixed-degree evaluation kernels: bit for bit the runtime-degree ones.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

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
      detail::low_order_basis<P>(k.knots().data(), span, P, t, order, fixed);
      detail::low_order_basis<0>(k.knots().data(), span, P, t, order, general);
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
    detail::basis_functions_in_place<P>(k.knots().data(), span, P, t, fixed.data());
    detail::basis_functions_in_place<0>(k.knots().data(), span, P, t, general.data());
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

}  // namespace
