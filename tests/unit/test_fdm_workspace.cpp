// Unit tests of the FDM workspace: kept buffers, dirty or of another size, change no value bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/error.h"
#include "core/fdm/bar_network.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/ldlt_solve.h"
#include "core/fdm/responses.h"
#include "core/fdm/transposed_product.h"
#include "core/fdm/workspace.h"

namespace {

using linea::fdm::BarNetwork;
using linea::fdm::Equilibrium;
using linea::fdm::Responses;
using linea::fdm::Workspace;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

int differing(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  if (got.rows() != want.rows() || got.cols() != want.cols()) return -1;
  int count = 0;
  for (Eigen::Index c = 0; c < want.cols(); ++c)
    for (Eigen::Index r = 0; r < want.rows(); ++r)
      if (bits(got(r, c)) != bits(want(r, c))) ++count;
  return count;
}

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = value(rng);
  return m;
}

// A workspace whose every buffer holds `size` NaNs: what an earlier call
// may have left, of any size.
Workspace dirty_workspace(std::size_t size) {
  Workspace w;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Workspace::Buffer* b :
       {&w.responses, &w.responses_gram, &w.right_sides})
    std::fill_n(b->at_least(size), size, nan);
  w.sweep.assign(size, nan);
  return w;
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

TEST(FdmWorkspace, TransposedProductIsEigensColumnDotsBitForBit) {
  // One row, odd sizes (the packets' remainders), and the 50 x 50 net's 1196 x 97.
  const std::vector<std::pair<int, int>> sizes = {{5, 3},   {1, 30}, {40, 1},   {17, 9},
                                                  {64, 40}, {301, 57}, {1196, 97}, {2000, 130}};
  for (const auto& [depth, width] : sizes) {
    const Eigen::MatrixXd y = random_matrix(depth, width, 3u + unsigned(depth));
    const Eigen::MatrixXd f = random_matrix(depth, 3, 5u + unsigned(width));
    const Eigen::Map<const Eigen::MatrixXd> ym(y.data(), depth, width);
    Eigen::MatrixX3d want(width, 3);
    for (int j = 0; j < width; ++j)
      for (int c = 0; c < 3; ++c) want(j, c) = y.col(j).dot(f.col(c));
    const Eigen::MatrixX3d got = linea::fdm::transposed_product(ym, f);
    EXPECT_EQ(differing(got, want), 0) << depth << " x " << width;
    // And the product itself, to round-off.
    EXPECT_LT((got - Eigen::MatrixX3d(y.transpose() * f)).cwiseAbs().maxCoeff(),
              1e-13 * std::max(1, depth))
        << depth << " x " << width;
  }
  const Eigen::MatrixXd y = random_matrix(10, 4, 1);
  EXPECT_THROW(linea::fdm::transposed_product(Eigen::Map<const Eigen::MatrixXd>(y.data(), 10, 4),
                                              random_matrix(9, 3, 2)),
               linea::Error);
}

TEST(FdmWorkspace, SweepsIntoKeptBuffersAreTheSolveBitForBit) {
  BarNetwork net(14, 14);
  net.fix_border();
  const Equilibrium eq(net);
  for (const int k : {1, 3, 8, 13}) {
    const Eigen::MatrixXd b = random_matrix(eq.free_count(), k, unsigned(k));
    const Eigen::MatrixXd want = eq.apply_inverse(b);
    std::vector<double> scratch(7, std::numeric_limits<double>::quiet_NaN());
    Eigen::MatrixXd out = Eigen::MatrixXd::Constant(eq.free_count(), k, 1e300);
    eq.apply_inverse(b, out, scratch);
    EXPECT_EQ(differing(out, want), 0) << k << " columns";
    // Again with the scratch as the first solve left it.
    eq.apply_inverse(b, out, scratch);
    EXPECT_EQ(differing(out, want), 0) << k << " columns, kept scratch";
  }
  std::vector<double> scratch;
  Eigen::MatrixXd out(3, 1);
  EXPECT_THROW(eq.apply_inverse(Eigen::MatrixXd::Zero(3, 1), out, scratch), linea::Error);
}

// Everything a Responses holds, in order.
struct Kept {
  Eigen::MatrixXd responses;
  Eigen::MatrixXd gram;
  Eigen::MatrixXd times;
  std::vector<int> columns;
};

Kept kept_of(const Equilibrium& eq, Responses& r) {
  Kept k;
  // Three batches: the kept buffers grow (in place or anew) in between.
  for (int batch = 0; batch < 3; ++batch) {
    const std::vector<int> c = r.columns_for(eq, weights(eq.node_count(), 5 + 9 * batch, 7u + unsigned(batch)));
    k.columns.insert(k.columns.end(), c.begin(), c.end());
  }
  k.responses = r.all();
  k.gram.resize(r.size(), r.size());
  for (int i = 0; i < r.size(); ++i)
    for (int j = 0; j < r.size(); ++j) k.gram(i, j) = r.gram(i, j);
  Eigen::MatrixX3d lambda = random_matrix(r.size(), 3, 11);
  k.times = r.times(lambda);
  return k;
}

TEST(FdmWorkspace, ResponsesInAKeptWorkspaceAreThoseOfAFreshOne) {
  BarNetwork net(11, 11);
  net.fix_border();
  const Equilibrium eq(net);
  Responses fresh;
  const Kept want = kept_of(eq, fresh);
  // Dirty buffers too small, large enough for some batches, and for all.
  // The last: room for ten responses but a Gram buffer for far more, so
  // that the Gram matrix is laid out anew in place as the count grows.
  for (const std::size_t dirt :
       {std::size_t{10}, std::size_t{2000}, std::size_t{30000}, std::size_t{1}}) {
    Workspace w;
    if (dirt == 1) {
      // Made anew so that the responses' buffer is the small one.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      std::fill_n(w.responses.at_least(std::size_t(eq.free_count()) * 10), eq.free_count() * 10, nan);
      std::fill_n(w.responses_gram.at_least(30000), 30000, nan);
    } else {
      w = dirty_workspace(dirt);
    }
    for (int round = 0; round < 2; ++round) {  // and again with what the first round left
      Responses reused(&w);
      const Kept got = kept_of(eq, reused);
      EXPECT_EQ(got.columns, want.columns);
      EXPECT_EQ(differing(got.responses, want.responses), 0) << dirt << ", round " << round;
      EXPECT_EQ(differing(got.gram, want.gram), 0) << dirt << ", round " << round;
      EXPECT_EQ(differing(got.times, want.times), 0) << dirt << ", round " << round;
    }
  }
  // Another net in the same workspace: other sizes, the same values as fresh.
  BarNetwork other(8, 13);
  other.fix_border();
  const Equilibrium eq2(other);
  Responses fresh2;
  const Kept want2 = kept_of(eq2, fresh2);
  Workspace w = dirty_workspace(30000);
  {
    Responses first(&w);
    kept_of(eq, first);
  }
  Responses second(&w);
  const Kept got2 = kept_of(eq2, second);
  EXPECT_EQ(differing(got2.responses, want2.responses), 0);
  EXPECT_EQ(differing(got2.gram, want2.gram), 0);
  EXPECT_EQ(differing(got2.times, want2.times), 0);
}

}  // namespace
