// The minimum-norm force update ΔF = −Jᵀ (J Jᵀ)⁻¹ G; dependent constraints are refused, by name.
#pragma once

#include <Eigen/Core>

#include "core/fdm/constraints.h"

namespace linea::fdm {

// `jt` stands for Jᵀ (one column per constraint row of `constraints`):
// either Jᵀ itself (3·nl x nG) or a compressed K with Jᵀ = U K for some U
// with orthonormal columns, which has the same column relations and the
// same Gram matrix J Jᵀ; the step is then returned in K's row space and U
// maps it back. `g` is G; `unknowns` is 3·nl, the true number of free
// unknowns. Returns the ΔF of least ΔFᵀΔF with J ΔF = −G.
//
// Rows of J are first scaled to unit length (which does not change the
// minimum-norm solution) so that position rows and tangency rows, whose
// magnitudes differ by the knot spacing, are judged alike; then the matrix
// is factored by a column-pivoting Householder QR, which reveals the rank.
// ΔF = −Q R⁻ᵀ Pᵀ G never forms J Jᵀ, so its conditioning is not squared.
//
// Every defective case throws Error(Status::invalid_argument) whose message
// names the constraints involved (ConstraintSet::describe), never returning
// a least-squares compromise:
//  - more constraint rows than free unknowns: "over-constrained";
//  - a constraint whose rows touch no free control point;
//  - rank < nG: for each dependent row, the constraints it depends on, and
//    whether they agree ("redundant": the same requirement twice, within
//    `residual_tolerance`) or not ("conflicting": no shape can satisfy
//    them all).
// `rank_tolerance` is relative to the largest pivot of the scaled system.
// Throws the "over-constrained" Error when nG rows exceed the unknowns.
void check_not_over_constrained(Eigen::Index rows, Eigen::Index unknowns,
                                const ConstraintSet& constraints);

Eigen::VectorXd minimum_norm_step(const Eigen::MatrixXd& jt, const Eigen::VectorXd& g,
                                  const ConstraintSet& constraints, Eigen::Index unknowns,
                                  double rank_tolerance, double residual_tolerance);

}  // namespace linea::fdm
