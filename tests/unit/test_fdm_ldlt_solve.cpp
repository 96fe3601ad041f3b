// Unit tests of fdm::solve_in_sweeps: bit for bit Eigen's own SimplicialLDLT solve, for dense and sparse right-hand sides.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

#include <Eigen/Core>

#include "core/fdm/bar_network.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/ldlt_solve.h"

namespace {

using linea::fdm::BarNetwork;
using linea::fdm::Equilibrium;
using linea::fdm::LdltFactor;
using linea::fdm::Topology;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Every entry of `got` has the bits of the same entry of `want`.
void expect_bitwise_equal(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want,
                          const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  int differing = 0;
  for (Eigen::Index c = 0; c < want.cols(); ++c)
    for (Eigen::Index r = 0; r < want.rows(); ++r)
      if (bits(got(r, c)) != bits(want(r, c))) ++differing;
  EXPECT_EQ(differing, 0) << what << ": " << differing << " of " << want.size()
                          << " entries differ";
}

// A net with its border fixed and non-uniform force densities, so that the
// factor's entries are not small integers.
BarNetwork net(int count, Topology topology, unsigned seed) {
  BarNetwork n(count, count, topology);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> q(0.3, 3.0);
  std::vector<double> densities(static_cast<std::size_t>(n.bar_count()));
  for (double& d : densities) d = q(rng);
  n.set_force_densities(densities);
  n.fix_border();
  return n;
}

// Right-hand sides with `per_column` non-zeros in a random block of nodes
// (like a constraint point's basis weights), or dense when per_column is 0.
Eigen::MatrixXd right_hand_sides(Eigen::Index n, Eigen::Index k, int per_column, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    if (per_column == 0) {
      for (Eigen::Index r = 0; r < n; ++r) b(r, c) = value(rng);
      continue;
    }
    std::uniform_int_distribution<Eigen::Index> start(0, n - per_column);
    const Eigen::Index s = start(rng);
    for (int e = 0; e < per_column; ++e) b(s + e, c) = 0.5 + 0.5 * value(rng);
  }
  return b;
}

TEST(FdmLdltSolve, DenseRightHandSidesMatchTheFactorsOwnSolveBitForBit) {
  for (const Topology topology :
       {Topology::grid, Topology::diagonals | Topology::second_neighbours}) {
    const BarNetwork network = net(14, topology, 7);
    const Equilibrium eq(network);
    const LdltFactor factor(eq.dl());
    ASSERT_EQ(factor.info(), Eigen::Success);
    // Every block width (1, 2, 4, 8 lanes, padded and not) and several sweeps.
    for (const Eigen::Index k : {1, 2, 3, 4, 5, 7, 8, 9, 13, 21}) {
      const Eigen::MatrixXd b = right_hand_sides(eq.free_count(), k, 0, 11 + static_cast<unsigned>(k));
      const Eigen::MatrixXd want = factor.solve(b);
      expect_bitwise_equal(linea::fdm::solve_in_sweeps(factor, b), want, "dense");
    }
  }
}

TEST(FdmLdltSolve, SparseRightHandSidesMatchTheFactorsOwnSolveBitForBit) {
  const BarNetwork network = net(30, Topology::grid, 3);
  const Equilibrium eq(network);
  const LdltFactor factor(eq.dl());
  ASSERT_EQ(factor.info(), Eigen::Success);
  // 36 non-zeros a column, as a degree-5 point's basis weights; some
  // columns of a block reach nodes the others leave at zero.
  for (const Eigen::Index k : {1, 6, 8, 40}) {
    const Eigen::MatrixXd b = right_hand_sides(eq.free_count(), k, 36, 5 + static_cast<unsigned>(k));
    const Eigen::MatrixXd want = factor.solve(b);
    expect_bitwise_equal(linea::fdm::solve_in_sweeps(factor, b), want, "sparse");
    // And the solve through the Equilibrium, which uses it.
    expect_bitwise_equal(eq.apply_inverse(b), want, "apply_inverse");
  }
  // Columns that are all zero give zero, like the factor's solve.
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(eq.free_count(), 3);
  expect_bitwise_equal(linea::fdm::solve_in_sweeps(factor, zero), factor.solve(zero), "zero");
}

TEST(FdmLdltSolve, SolvesTheSystem) {
  const BarNetwork network = net(9, Topology::diagonals, 1);
  const Equilibrium eq(network);
  const LdltFactor factor(eq.dl());
  const Eigen::MatrixXd b = right_hand_sides(eq.free_count(), 5, 0, 2);
  const Eigen::MatrixXd x = linea::fdm::solve_in_sweeps(factor, b);
  const Eigen::MatrixXd dl = Eigen::MatrixXd(eq.dl());
  EXPECT_LT((dl * x - b).cwiseAbs().maxCoeff(), 1e-12 * b.cwiseAbs().maxCoeff());
  // No columns: an empty result of the right height.
  EXPECT_EQ(linea::fdm::solve_in_sweeps(factor, Eigen::MatrixXd(eq.free_count(), 0)).rows(),
            eq.free_count());
}

}  // namespace
