// Responses: one batch of sparse solves for the new columns, and the new rows of the Gram matrix.
#include "core/fdm/responses.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "core/error.h"
#include "core/fdm/column_dots.h"
#include "core/bspline/avx_dispatch.h"

#if LINEA_AVX
#include <immintrin.h>
#endif

namespace linea::fdm {

namespace {

using Index = Eigen::Index;

}  // namespace

void Responses::reserve(Eigen::Index capacity) {
  if (capacity <= capacity_) return;
  Workspace& w = *workspace_;
  const auto n = static_cast<std::size_t>(nl_);
  const auto cap = static_cast<std::size_t>(capacity);
  const auto count = static_cast<std::size_t>(count_);
  const auto old_cap = static_cast<std::size_t>(capacity_);
  // The Gram matrix first: if its buffer must grow, the columns go to their
  // places in a new block (a failure leaves everything as it was) ...
  if (w.responses_gram.size() < cap * cap) {
    Workspace::Buffer gram;
    double* g = gram.at_least(cap * cap);
    for (std::size_t j = 0; j < count; ++j)
      std::copy_n(w.responses_gram.data() + j * old_cap, count, g + j * cap);
    w.responses.grow(n * cap, n * count);
    std::swap(w.responses_gram, gram);
  } else {
    w.responses.grow(n * cap, n * count);
    // ... else they move to the wider stride in place, the last first (a
    // column's new place never overlaps the old places of those before it).
    double* g = w.responses_gram.data();
    for (std::size_t j = count; j-- > 0;)
      std::copy_backward(g + j * old_cap, g + j * old_cap + count, g + j * cap + count);
  }
  capacity_ = capacity;
}

std::vector<int> Responses::columns_for(const Equilibrium& equilibrium,
                                        const Eigen::SparseMatrix<double>& weights) {
  const Eigen::Index nl = equilibrium.free_count();
  if (equilibrium_ != &equilibrium || nl_ != nl) {
    equilibrium_ = &equilibrium;
    index_.clear();
    nl_ = nl;
    capacity_ = 0;
    count_ = 0;
  }
  const Eigen::Index m = weights.cols();
  std::vector<int> result(static_cast<std::size_t>(m), -1);
  std::vector<Key> fresh;  // the new columns, in order of first appearance
  std::map<Key, int> pending;
  for (Eigen::Index col = 0; col < m; ++col) {
    Key key;
    for (Eigen::SparseMatrix<double>::InnerIterator it(weights, col); it; ++it) {
      const int slot = equilibrium.free_slot(static_cast<int>(it.row()));
      if (slot >= 0) key.emplace_back(slot, it.value());  // fixed nodes are not unknowns
    }
    std::sort(key.begin(), key.end());
    const auto kept = index_.find(key);
    if (kept != index_.end()) {
      result[static_cast<std::size_t>(col)] = kept->second;
      continue;
    }
    const auto [at, inserted] =
        pending.emplace(key, count_ + static_cast<int>(fresh.size()));
    if (inserted) fresh.push_back(std::move(key));
    result[static_cast<std::size_t>(col)] = at->second;
  }
  if (fresh.empty()) return result;

  const Eigen::Index added = static_cast<Eigen::Index>(fresh.size());
  const Eigen::Index total = count_ + added;
  if (total > capacity_) {
    // Room for growth: the adaptive loop adds a few dozen columns per step;
    // a workspace kept from earlier calls may have room for all of them.
    Eigen::Index capacity = std::max<Eigen::Index>(total, 2 * capacity_);
    if (nl > 0) {
      const Workspace& w = *workspace_;
      const auto fits_y = static_cast<Eigen::Index>(w.responses.size()) / nl;
      auto fits_gram = static_cast<Eigen::Index>(std::sqrt(double(w.responses_gram.size())));
      while (fits_gram * fits_gram > static_cast<Eigen::Index>(w.responses_gram.size())) --fits_gram;
      capacity = std::max(capacity, std::min(fits_y, fits_gram));
    }
    reserve(capacity);
  }
  Workspace& w = *workspace_;
  // The batch's right-hand sides: the free entries of the new columns.
  const auto rhs_size = static_cast<std::size_t>(nl * added);
  double* rhs = w.right_sides.at_least(rhs_size);
  std::fill(rhs, rhs + rhs_size, 0.0);
  for (Eigen::Index k = 0; k < added; ++k) {
    for (const auto& [slot, value] : fresh[static_cast<std::size_t>(k)]) rhs[k * nl + slot] += value;
  }
  double* y = w.responses.data();
  equilibrium.apply_inverse(Eigen::Map<const Eigen::MatrixXd>(rhs, nl, added),
                            Eigen::Map<Eigen::MatrixXd>(y + count_ * nl, nl, added), w.sweep);
  // The new rows (and, by symmetry, columns) of Yᵀ Y, one dot product of
  // two contiguous columns each (four at a time, summed as Eigen's dot
  // sums), so the matrix is exactly symmetric.
  double* gram = w.responses_gram.data();
  std::vector<double> row(static_cast<std::size_t>(total));
  for (Eigen::Index k = count_; k < total; ++k) {
    dots_with(y, nl, k + 1, y + k * nl, nl, row.data());
    for (Eigen::Index j = 0; j <= k; ++j)
      gram[j + k * capacity_] = gram[k + j * capacity_] = row[static_cast<std::size_t>(j)];
  }
  for (Eigen::Index k = 0; k < added; ++k) {
    index_.emplace(std::move(fresh[static_cast<std::size_t>(k)]), static_cast<int>(count_ + k));
  }
  count_ = static_cast<int>(total);
  return result;
}

#if LINEA_AVX
namespace {

// The blocks of eight rows of Responses::times on AVX: two four-lane
// accumulators per column hold what its four two-lane ones hold, each lane
// summing the same products in the same order. Returns the first row left.
LINEA_TARGET_AVX Index times_avx(const double* y, Index stride, Index n, Index m,
                                     const Eigen::MatrixX3d& lambda, Eigen::MatrixXd& out) {
  Index i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256d acc[2][3];
    for (auto& row : acc)
      for (__m256d& a : row) a = _mm256_setzero_pd();
    for (Index k = 0; k < m; ++k) {
      const double* yk = y + k * stride + i;
      const __m256d l0 = _mm256_set1_pd(lambda(k, 0));
      const __m256d l1 = _mm256_set1_pd(lambda(k, 1));
      const __m256d l2 = _mm256_set1_pd(lambda(k, 2));
      for (int r = 0; r < 2; ++r) {
        const __m256d a = _mm256_loadu_pd(yk + 4 * r);
        acc[r][0] = _mm256_add_pd(_mm256_mul_pd(a, l0), acc[r][0]);
        acc[r][1] = _mm256_add_pd(_mm256_mul_pd(a, l1), acc[r][1]);
        acc[r][2] = _mm256_add_pd(_mm256_mul_pd(a, l2), acc[r][2]);
      }
    }
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) _mm256_storeu_pd(out.col(c).data() + i + 4 * r, acc[r][c]);
  }
  return i;
}

}  // namespace
#endif

// The kept responses times lambda: each entry is summed over k in order
// from zero, as Eigen's matrix product kernel sums it when the kept count
// fits in one of its depth blocks (some hundreds); here the rows go in
// blocks of four packets with all three columns in registers, and nothing
// is copied into a panel format first as Eigen does for every product.
Eigen::MatrixXd Responses::times(const Eigen::MatrixX3d& lambda) const {
  const double* y = workspace_->responses.data();
  const Eigen::Index stride = nl_;
  const Eigen::Index n = nl_;
  const Eigen::Index m = count_;
  if (lambda.rows() != m) {
    throw Error(Status::invalid_argument, "lambda: " + std::to_string(lambda.rows()) +
                                              " rows given, " + std::to_string(m) +
                                              " responses are kept");
  }
  namespace ei = Eigen::internal;
  using Packet = ei::packet_traits<double>::type;
  constexpr Eigen::Index P = ei::packet_traits<double>::size;
  constexpr int kRows = 4;  // packets of rows per block
  Eigen::MatrixXd out(n, 3);
  Eigen::Index i = 0;
#if LINEA_AVX
  if (bspline::avx_available()) i = times_avx(y, stride, n, m, lambda, out);
#endif
  if (ei::packet_traits<double>::Vectorizable && i == 0) {
    for (; i + kRows * P <= n; i += kRows * P) {
      Packet acc[kRows][3];
      for (auto& row : acc)
        for (Packet& a : row) a = ei::pset1<Packet>(0.0);
      for (Eigen::Index k = 0; k < m; ++k) {
        const double* yk = y + k * stride + i;
        const Packet l0 = ei::pset1<Packet>(lambda(k, 0));
        const Packet l1 = ei::pset1<Packet>(lambda(k, 1));
        const Packet l2 = ei::pset1<Packet>(lambda(k, 2));
        for (int r = 0; r < kRows; ++r) {
          const Packet a = ei::ploadu<Packet>(yk + r * P);
          acc[r][0] = ei::padd(ei::pmul(a, l0), acc[r][0]);
          acc[r][1] = ei::padd(ei::pmul(a, l1), acc[r][1]);
          acc[r][2] = ei::padd(ei::pmul(a, l2), acc[r][2]);
        }
      }
      for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < 3; ++c) ei::pstoreu(out.col(c).data() + i + r * P, acc[r][c]);
    }
  }
  for (; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      double acc = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) acc = y[k * stride + i] * lambda(k, c) + acc;
      out(i, c) = acc;
    }
  }
  return out;
}

}  // namespace linea::fdm
