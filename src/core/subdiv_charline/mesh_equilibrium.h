// The Force Density Method's equilibrium on the edges of a control mesh, Dl factored once.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/fdm/bar_network.h"
#include "core/mesh/mesh_data.h"

namespace linea::subdiv_charline {

// Bars = the control mesh's edges, each once (first < second), in the
// order of their first appearance in the face loops.
std::vector<fdm::Bar> mesh_bars(const mesh::MeshData& data);

// fdm::Equilibrium's algebra for any graph of bars: Dl = Clᵀ Q Cl,
// Df = Clᵀ Q Cf, xl = Dl⁻¹ (f − Df xf), with Dl factored once by a sparse
// LDLᵀ and the factor kept (fdm::BarNetwork only knows control grids).
// Matrices of positions and forces are n x 3 in free / fixed node order.
//
// Errors: Error(invalid_argument) "force_density: ..." (not finite or
// <= 0), "fixed: ..." (wrong size), "network: ..." naming free nodes with
// no path of bars to a fixed node.
class MeshEquilibrium {
 public:
  MeshEquilibrium(int node_count, std::vector<fdm::Bar> bars, double force_density,
                  const std::vector<bool>& fixed);
  MeshEquilibrium(const MeshEquilibrium&) = delete;
  MeshEquilibrium& operator=(const MeshEquilibrium&) = delete;

  int node_count() const { return static_cast<int>(slot_.size()); }
  int free_count() const { return static_cast<int>(free_nodes_.size()); }
  const std::vector<int>& free_nodes() const { return free_nodes_; }
  const std::vector<int>& fixed_nodes() const { return fixed_nodes_; }
  int free_slot(int node) const { return slot_[static_cast<std::size_t>(node)]; }
  const std::vector<fdm::Bar>& bars() const { return bars_; }
  int factorization_count() const { return factorizations_; }

  Eigen::MatrixXd apply_inverse(const Eigen::MatrixXd& rhs) const;
  Eigen::MatrixXd free_positions(const Eigen::MatrixXd& forces, const Eigen::MatrixXd& xf) const;
  Eigen::MatrixXd forces_for(const Eigen::MatrixXd& xl, const Eigen::MatrixXd& xf) const;
  // Rows of a flat position array (3 doubles per node).
  Eigen::MatrixXd gather(const std::vector<double>& positions, bool fixed) const;
  // `positions` with the free nodes replaced; fixed nodes stay bit-identical.
  std::vector<double> scatter_free(const std::vector<double>& positions,
                                   const Eigen::MatrixXd& xl) const;

 private:
  std::vector<fdm::Bar> bars_;
  std::vector<int> free_nodes_, fixed_nodes_, slot_;
  Eigen::SparseMatrix<double> dl_, df_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor_;
  int factorizations_ = 0;
};

}  // namespace linea::subdiv_charline
