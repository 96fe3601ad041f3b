// Responses: Dl⁻¹ of the constraints' basis-weight columns and their Gram matrix, kept across solves.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/fdm/equilibrium.h"
#include "core/fdm/workspace.h"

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
//
// The responses, their Gram matrix and the batches' right-hand sides live
// in a Workspace's buffers: a given one (kept by the caller between calls,
// so that they are not allocated and faulted in again), else the object's
// own. Either way the object starts empty and reads only what it wrote.
class Responses {
 public:
  explicit Responses(Workspace* workspace = nullptr)
      : workspace_(workspace != nullptr ? workspace : &own_) {}
  Responses(const Responses&) = delete;
  Responses& operator=(const Responses&) = delete;

  // The index of every column of `weights` (nn x m) among the kept
  // responses, solving the new ones (one batch through the kept factor) and
  // extending the Gram matrix.
  std::vector<int> columns_for(const Equilibrium& equilibrium,
                               const Eigen::SparseMatrix<double>& weights);

  // The response of kept column k (nl entries) and the Gram entry yᵢᵀ yⱼ.
  auto response(int k) const { return all().col(k); }
  // All kept responses side by side (nl x size()), column k being response(k).
  Eigen::Map<const Eigen::MatrixXd> all() const {
    return {workspace_->responses.data(), nl_, count_};
  }
  double gram(int i, int j) const { return gram_data()[i + j * gram_stride()]; }
  // The Gram matrix's storage, column-major, with its leading dimension.
  const double* gram_data() const { return workspace_->responses_gram.data(); }
  Eigen::Index gram_stride() const { return capacity_; }
  // all() * lambda for a size() x 3 lambda (nl x 3): the same sums as
  // Eigen's product, without its packing of all() on every call.
  Eigen::MatrixXd times(const Eigen::MatrixX3d& lambda) const;
  int size() const { return count_; }

 private:
  using Key = std::vector<std::pair<int, double>>;  // (free slot, value), in slot order

  // Room for `capacity` responses, keeping the count_ there are.
  void reserve(Eigen::Index capacity);

  Workspace own_;
  // responses: nl x capacity_ (the first count_ columns used); responses_gram:
  // capacity_ x capacity_ (the leading count_ x count_ block used).
  Workspace* workspace_;
  const Equilibrium* equilibrium_ = nullptr;
  std::map<Key, int> index_;
  Eigen::Index nl_ = 0;
  Eigen::Index capacity_ = 0;
  int count_ = 0;
};

}  // namespace linea::fdm
