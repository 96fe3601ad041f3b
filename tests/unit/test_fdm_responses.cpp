// Unit tests of fdm::Responses: kept solves and a Gram matrix equal bit for bit to plain solves and dot products.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/error.h"
#include "core/fdm/bar_network.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/responses.h"

namespace {

using linea::fdm::BarNetwork;
using linea::fdm::Equilibrium;
using linea::fdm::Responses;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// nn x m basis-weight-like columns: a few positive entries on a block of nodes each.
Eigen::SparseMatrix<double> weights(int nodes, int columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> start(0, nodes - 6);
  std::uniform_real_distribution<double> value(0.05, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < columns; ++c) {
    const int s = start(rng);
    for (int e = 0; e < 6; ++e) entries.emplace_back(s + e, c, value(rng));
  }
  Eigen::SparseMatrix<double> w(nodes, columns);
  w.setFromTriplets(entries.begin(), entries.end());
  return w;
}

TEST(FdmResponses, GramEntriesAreTheDotProductsOfTheKeptResponsesBitForBit) {
  // Free-node counts 1, 4, 49 and 64: below, at and beyond the length the
  // blocked dot products need, odd and even.
  for (const int count : {3, 4, 9, 10}) {
    BarNetwork net(count, count);
    net.fix_border();
    const Equilibrium eq(net);
    Responses responses;
    // Two batches: the second extends the kept Gram matrix.
    const Eigen::SparseMatrix<double> first = weights(net.node_count(), 7, 1);
    const Eigen::SparseMatrix<double> second = weights(net.node_count(), 6, 2);
    responses.columns_for(eq, first);
    const std::vector<int> kept = responses.columns_for(eq, second);
    ASSERT_EQ(kept.size(), 6u);
    int differing = 0;
    for (int i = 0; i < responses.size(); ++i) {
      for (int j = 0; j < responses.size(); ++j) {
        const double want = responses.response(i).dot(responses.response(j));
        if (bits(responses.gram(i, j)) != bits(want) && !(want == 0.0 && responses.gram(i, j) == 0.0))
          ++differing;
      }
    }
    EXPECT_EQ(differing, 0) << count << " x " << count << " net";
    // And each response is the solve of its column's free entries.
    Eigen::MatrixXd wl = Eigen::MatrixXd::Zero(eq.free_count(), 1);
    for (Eigen::SparseMatrix<double>::InnerIterator it(second, 5); it; ++it) {
      const int slot = eq.free_slot(static_cast<int>(it.row()));
      if (slot >= 0) wl(slot, 0) += it.value();
    }
    const Eigen::MatrixXd y = eq.apply_inverse(wl);
    for (int a = 0; a < eq.free_count(); ++a)
      EXPECT_EQ(bits(responses.response(kept[5])(a)), bits(y(a, 0))) << a;
  }
}

TEST(FdmResponses, TimesIsTheProductOfTheKeptResponses) {
  BarNetwork net(12, 12);
  net.fix_border();
  const Equilibrium eq(net);
  Responses responses;
  responses.columns_for(eq, weights(net.node_count(), 23, 4));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixX3d lambda(responses.size(), 3);
  for (Eigen::Index r = 0; r < lambda.rows(); ++r)
    for (int c = 0; c < 3; ++c) lambda(r, c) = value(rng);
  const Eigen::MatrixXd want = responses.all() * lambda;
  const Eigen::MatrixXd got = responses.times(lambda);
  ASSERT_EQ(got.rows(), eq.free_count());
  ASSERT_EQ(got.cols(), 3);
  // The same sums in the same order as Eigen's product (one depth block).
  int differing = 0;
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index r = 0; r < got.rows(); ++r)
      if (bits(got(r, c)) != bits(want(r, c))) ++differing;
  EXPECT_EQ(differing, 0);
  // A lambda of the wrong height is refused.
  EXPECT_THROW(responses.times(Eigen::MatrixX3d::Zero(3, 3)), linea::Error);
}

}  // namespace
