// Responses: Dl⁻¹ of the constraints' basis-weight columns and their Gram matrix, kept across solves.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/fdm/equilibrium.h"

namespace linea::fdm {

// The minimum-norm step needs, for every column w of the constraints'
// basis weights W (Linearisation::weights), its response y = Dl⁻¹ wl (wl:
// the free rows of w) and the Gram matrix Yᵀ Y of the responses. Both
// depend only on the equilibrium and on the column, and a column depends
// only on the constraint's (u, v) and the surface's knots and weights, so
// the Newton iterations of one solve, and the solves of an adaptive loop
// that adds constraint points, share most of them: each distinct column is
// solved (and its Gram row formed) once.
//
// Columns are recognised by their exact free entries (slot and value), so a
// reused response is bit-identical to a fresh one. One object serves one
// Equilibrium; given another it starts afresh.
class Responses {
 public:
  // The index of every column of `weights` (nn x m) among the kept
  // responses, solving the new ones (one batch through the kept factor) and
  // extending the Gram matrix.
  std::vector<int> columns_for(const Equilibrium& equilibrium,
                               const Eigen::SparseMatrix<double>& weights);

  // The response of kept column k (nl entries) and the Gram entry yᵢᵀ yⱼ.
  auto response(int k) const { return y_.col(k); }
  // All kept responses side by side (nl x size()), column k being response(k).
  auto all() const { return y_.leftCols(count_); }
  double gram(int i, int j) const { return gram_(i, j); }
  // all() * lambda for a size() x 3 lambda (nl x 3): the same sums as
  // Eigen's product, without its packing of all() on every call.
  Eigen::MatrixXd times(const Eigen::MatrixX3d& lambda) const;
  int size() const { return count_; }

 private:
  using Key = std::vector<std::pair<int, double>>;  // (free slot, value), in slot order

  const Equilibrium* equilibrium_ = nullptr;
  std::map<Key, int> index_;
  Eigen::MatrixXd y_;     // nl x capacity, the first count_ columns used
  Eigen::MatrixXd gram_;  // capacity x capacity, the leading count_ x count_ block used
  int count_ = 0;
};

}  // namespace linea::fdm
