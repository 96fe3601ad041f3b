// The constraint solve on a control mesh: limit-stencil rows, Dl⁻¹ through the kept factor, minimum-norm forces.
#pragma once

#include <vector>

#include "core/fdm/constraints.h"
#include "core/fdm/solver.h"
#include "core/subdiv_charline/mesh_equilibrium.h"
#include "core/subdiv_charline/subdiv_plan.h"

namespace linea::subdiv_charline {

// The plan's points as rows in fdm's factored form (fdm::Linearisation):
// a position point gives 3 rows over one weight column (the stencil's P
// weights), a tangency point 2 rows over its Pu and Pv weight columns with
// the plane normal as direction. The matching fdm::ConstraintSet carries
// the names and row layout fdm::minimum_norm_step reports with; its (u, v)
// are the face's (s, t) and the name says the face.
struct SubdivConstraints {
  fdm::ConstraintSet set;
  std::vector<LimitStencil> stencils;  // one per constraint of `set`
  std::vector<SubdivPoint> points;     // one per constraint of `set`
};
SubdivConstraints build_subdiv_constraints(const LimitModel& model, const SubdivPlan& plan);

fdm::Linearisation linearise(const SubdivConstraints& constraints, const std::vector<double>& positions);

struct SubdivSolveResult {
  std::vector<double> positions;  // every control vertex; fixed ones bit-identical
  double residual_norm = 0.0;     // max |G|
  double tolerance = 0.0;
  int iterations = 0;
  bool converged = false;
};

// fdm::solve's scheme on the mesh network: F starts at the forces holding
// the original mesh, each step is ΔF = −Jᵀ (J Jᵀ)⁻¹ G with
// J = (∂G/∂xl) Dl⁻¹ and x(F + ΔF) = x(F) + Dl⁻¹ ΔF. Refusals (over-
// constrained, dependent constraints) are fdm::minimum_norm_step's.
SubdivSolveResult solve_subdiv(const MeshEquilibrium& equilibrium,
                               const std::vector<double>& original,
                               const SubdivConstraints& constraints,
                               const fdm::SolveOptions& options, double diagonal);

}  // namespace linea::subdiv_charline
