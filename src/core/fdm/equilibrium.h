// Equilibrium: the static equilibrium of a bar network, with Dl factored once and the factor kept.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/fdm/bar_network.h"
#include "core/fdm/ldlt_solve.h"
#include "core/subdiv/vec3.h"

namespace linea::fdm {

using Vec3 = subdiv::Vec3;

// With Cl, Cf the free / fixed columns of the branch-node matrix and
// Q = diag(q):  Dl = Clᵀ Q Cl (nl x nl, SPD),  Df = Clᵀ Q Cf (nl x nf), and
// the free nodes are at  xl = Dl⁻¹ (f − Df xf)  for each coordinate.
//
// The constructor assembles Dl and factors it once (sparse LDLᵀ with a
// fill-reducing ordering); every solve afterwards reuses that factor. That
// is what makes repeated constraint solves on one network cheap, so the
// object is neither copyable nor movable (the factor holds the work).
//
// Matrices of positions and forces are n x 3 (one row per node in
// free_nodes() / fixed_nodes() order, columns x, y, z).
//
// Errors: Error(Status::invalid_argument) "network: ..." when some free
// nodes have no path of bars to a fixed node (their position is then
// undetermined and Dl singular), naming those nodes; Error(internal_error)
// if the factorisation fails anyway; "forces: ..." / "fixed_positions: ..."
// / "points: ..." for matrices of the wrong size.
class Equilibrium {
 public:
  explicit Equilibrium(const BarNetwork& network);
  Equilibrium(const Equilibrium&) = delete;
  Equilibrium& operator=(const Equilibrium&) = delete;

  const BarNetwork& network() const { return network_; }
  int node_count() const { return network_.node_count(); }
  int free_count() const { return static_cast<int>(free_nodes_.size()); }
  int fixed_count() const { return static_cast<int>(fixed_nodes_.size()); }
  const std::vector<int>& free_nodes() const { return free_nodes_; }
  const std::vector<int>& fixed_nodes() const { return fixed_nodes_; }
  // The row of `node` in the free-node matrices, or -1 for a fixed node.
  int free_slot(int node) const { return slot_[static_cast<std::size_t>(node)]; }

  const Eigen::SparseMatrix<double>& dl() const { return dl_; }
  const Eigen::SparseMatrix<double>& df() const { return df_; }
  // How many times Dl has been factored: 1 for the object's whole life (0
  // when no node is free and there is nothing to factor).
  int factorization_count() const { return factorizations_; }

  // Dl⁻¹ rhs for an nl x k right-hand side, through the kept factor.
  Eigen::MatrixXd apply_inverse(const Eigen::MatrixXd& rhs) const;
  // The same into `out` (nl x k), with `scratch` for the solve's work
  // (solve_in_sweeps): no allocation once both are large enough.
  void apply_inverse(const Eigen::Ref<const Eigen::MatrixXd>& rhs, Eigen::Ref<Eigen::MatrixXd> out,
                     std::vector<double>& scratch) const;
  // xl = Dl⁻¹ (forces − Df xf): forces nl x 3, fixed_positions nf x 3.
  Eigen::MatrixXd free_positions(const Eigen::MatrixXd& forces,
                                 const Eigen::MatrixXd& fixed_positions) const;
  // The external forces that hold the free nodes at `free_positions`:
  // f = Dl xl + Df xf (the inverse of free_positions()).
  Eigen::MatrixXd forces_for(const Eigen::MatrixXd& free_positions,
                             const Eigen::MatrixXd& fixed_positions) const;

  // The free / fixed rows of a whole net (node_count() points).
  Eigen::MatrixXd gather_free(const std::vector<Vec3>& points) const;
  Eigen::MatrixXd gather_fixed(const std::vector<Vec3>& points) const;
  // `points` with the free nodes replaced by `free_positions`; fixed nodes
  // are copied, so they stay bit-identical.
  std::vector<Vec3> scatter_free(const std::vector<Vec3>& points,
                                 const Eigen::MatrixXd& free_positions) const;

 private:
  void check_points(const std::vector<Vec3>& points) const;

  BarNetwork network_;
  std::vector<int> free_nodes_;
  std::vector<int> fixed_nodes_;
  std::vector<int> slot_;
  Eigen::SparseMatrix<double> dl_;
  Eigen::SparseMatrix<double> df_;
  LdltFactor factor_;
  int factorizations_ = 0;
};

}  // namespace linea::fdm
