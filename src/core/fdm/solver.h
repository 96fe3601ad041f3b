// solve(): the forces at the free nodes that make the surface meet its constraints (SPEC §3.4).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/bspline/bspline_surface.h"
#include "core/fdm/constraints.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/responses.h"
#include "core/fdm/workspace.h"

namespace linea::fdm {

struct SolveOptions {
  // Stop when max |G| <= tolerance x (diagonal of the control net's bounding
  // box): relative, so that millimetre and metre models behave alike. It
  // also tells redundant constraints (same requirement twice) from
  // conflicting ones (see minimum_norm_step).
  double tolerance = 1e-12;
  // The iterations of the linearised Newton scheme. With fixed (u, v) and
  // fixed planes G is linear in F and one step reaches round-off; the bound
  // is for the nonlinear cases (sliding points, rotating normals).
  int max_iterations = 8;
  // Relative pivot threshold of the rank-revealing QR of the row-scaled Jᵀ.
  double rank_tolerance = 1e-10;
};

struct SolveResult {
  std::vector<Vec3> control_points;          // the whole net; fixed nodes bit-identical
  Eigen::MatrixXd forces;                    // nl x 3, F at the free nodes (Equilibrium order)
  std::vector<double> constraint_residuals;  // per constraint: max |G| over its rows
  double residual_norm = 0.0;                // max |G| over all rows
  double tolerance = 0.0;                    // the absolute tolerance that was applied
  int iterations = 0;                        // linearised steps tried (a last step that did
                                             // not reduce max |G| is counted, then discarded)
  double max_free_change = 0.0;              // largest displacement of a free node
  bool converged = false;                    // residual_norm <= tolerance
};

// Deforms `surface` (its net must match equilibrium.network()) so that the
// constraints hold. The unknowns are the external forces F at the free
// nodes; they start at F0 = Dl xl + Df xf, the forces that hold the current
// net in equilibrium, so that no constraint means no change and ΔF
// measures the change of shape. Each step takes J = (∂G/∂xl) Dl⁻¹, applied
// through the equilibrium's kept factor (the object is only read, so one
// Equilibrium serves any number of solves), and the minimum-norm update
// ΔF = −Jᵀ (J Jᵀ)⁻¹ G: from the small Gram matrix J Jᵀ when it is clearly
// well conditioned (well_conditioned_multipliers), else through the
// rank-revealing QR (see minimum_norm_step for the refusals).
//
// `responses`, when given, keeps the Dl⁻¹ solves of the constraints' basis
// columns for later solves on the same Equilibrium (an adaptive loop that
// adds constraint points); without it they are kept for this call only.
// `workspace`, when given, holds the solve's large scratch buffers (the
// Gram matrix, the product's panels, the sweeps' block) so that repeated
// solves allocate none of them again; the result does not depend on it.
//
// Stops when converged, after max_iterations, or when a step no longer
// reduces max |G|; `converged` tells which. Errors: Error(invalid_argument)
// "surface: ..." (net size mismatch), "options: ...", and those of
// ConstraintSet::linearise and minimum_norm_step.
SolveResult solve(const Equilibrium& equilibrium, const bspline::BSplineSurface& surface,
                  const ConstraintSet& constraints, const SolveOptions& options = {},
                  Responses* responses = nullptr, Workspace* workspace = nullptr);

}  // namespace linea::fdm
