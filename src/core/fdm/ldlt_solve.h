// solve_in_sweeps(): a kept sparse LDLᵀ factor applied to many right-hand sides per sweep, bit for bit its own solve.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace linea::fdm {

using LdltFactor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

// factor.solve(rhs) for an n x k right-hand side: the permutation, the unit
// lower triangle L (forward, skipping the nodes where the right-hand side is
// still zero), D⁻¹ and Lᵀ (backward), with every entry computed by the same
// operations in the same order as Eigen's column-by-column solve, so the
// result is the same value for value (a zero may come out with the other
// sign). The difference is the memory traffic: up to eight columns travel
// through one sweep of L together (row-major in a scratch block), so each
// entry of L is read once for all of them instead of once per column, and
// the inner loops run over contiguous lanes.
//
// The factor must have been computed successfully; rhs.rows() is its size.
Eigen::MatrixXd solve_in_sweeps(const LdltFactor& factor, const Eigen::MatrixXd& rhs);
// The same into `out` (rhs's size, not overlapping it), with `scratch` for
// the sweeps' block (grown as needed): nothing is allocated when both are
// large enough already.
void solve_in_sweeps(const LdltFactor& factor, const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                     Eigen::Ref<Eigen::MatrixXd> out, std::vector<double>& scratch);

}  // namespace linea::fdm
