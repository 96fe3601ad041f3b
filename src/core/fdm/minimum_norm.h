// The minimum-norm force update ΔF = −Jᵀ (J Jᵀ)⁻¹ G; dependent constraints are refused, by name.
#pragma once

#include <functional>
#include <optional>

#include <Eigen/Core>

#include "core/fdm/constraints.h"
#include "core/fdm/row_gram.h"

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

// The same step from the Gram matrix J Jᵀ (nG x nG, formed by blocks from
// `gram`'s entries) when that is safe: the
// multipliers μ with ΔF = −Jᵀ μ, i.e. (J Jᵀ) μ = G. The Gram matrix is
// scaled to a unit diagonal (the same row scaling as above), split into the
// blocks of rows that couple (position rows x, y, z do not) and each block
// factored by a Cholesky, far less work than a QR of Jᵀ; `apply_gram`
// (μ ↦ J (Jᵀ μ), through J itself) then refines μ until the residual
// stops shrinking (corrected semi-normal equations), so the result is as
// accurate as the QR's, or until it is at most `residual_target` (max |G −
// J Jᵀ μ|, the linearised constraint residual the step leaves: below the
// solver's tolerance more accuracy changes nothing; 0 refines to the end). Squaring J squares its condition number, so the
// shortcut is only taken when the pivots and the factor's reciprocal
// condition estimate are above `gram_rcond_floor` (1e-10: J's own condition
// below about 1e5, orders of magnitude inside the QR's rank tolerance, so
// the QR would find full rank too). Otherwise — a row no free node reaches,
// a dependent or nearly dependent set, more columns than free nodes — it
// returns nullopt and the caller takes minimum_norm_step, which diagnoses
// with the rank-revealing QR (and its messages).
inline constexpr double gram_rcond_floor = 1e-10;
std::optional<Eigen::VectorXd> well_conditioned_multipliers(
    const RowGram& gram, const Eigen::VectorXd& g,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply_gram,
    double residual_target = 0.0);

}  // namespace linea::fdm
