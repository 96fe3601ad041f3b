// Responses: one batch of sparse solves for the new columns, and the new rows of the Gram matrix.
#include "core/fdm/responses.h"

#include <algorithm>

namespace linea::fdm {

std::vector<int> Responses::columns_for(const Equilibrium& equilibrium,
                                        const Eigen::SparseMatrix<double>& weights) {
  const Eigen::Index nl = equilibrium.free_count();
  if (equilibrium_ != &equilibrium || y_.rows() != nl) {
    equilibrium_ = &equilibrium;
    index_.clear();
    y_.resize(nl, 0);
    gram_.resize(0, 0);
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
  Eigen::MatrixXd wl = Eigen::MatrixXd::Zero(nl, added);
  for (Eigen::Index k = 0; k < added; ++k) {
    for (const auto& [slot, value] : fresh[static_cast<std::size_t>(k)]) wl(slot, k) += value;
  }
  const Eigen::MatrixXd y_new = equilibrium.apply_inverse(wl);
  const Eigen::Index total = count_ + added;
  if (total > y_.cols()) {
    // Room for growth: the adaptive loop adds a few dozen columns per step.
    const Eigen::Index capacity = std::max<Eigen::Index>(total, 2 * y_.cols());
    y_.conservativeResize(nl, capacity);
    gram_.conservativeResize(capacity, capacity);
  }
  y_.middleCols(count_, added) = y_new;
  // The new rows (and, by symmetry, columns) of Yᵀ Y, one dot product of
  // two contiguous columns each (a few dozen columns: no blocked, threaded
  // product needed), so the matrix is exactly symmetric.
  for (Eigen::Index k = count_; k < total; ++k) {
    for (Eigen::Index j = 0; j <= k; ++j) {
      gram_(j, k) = gram_(k, j) = y_.col(j).dot(y_.col(k));
    }
  }
  for (Eigen::Index k = 0; k < added; ++k) {
    index_.emplace(std::move(fresh[static_cast<std::size_t>(k)]), static_cast<int>(count_ + k));
  }
  count_ = static_cast<int>(total);
  return result;
}

}  // namespace linea::fdm
