// Limit-stencil linearisation and the Newton steps on the forces of the mesh network.
#include "core/subdiv_charline/subdiv_solve.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/fdm/minimum_norm.h"

namespace linea::subdiv_charline {

SubdivConstraints build_subdiv_constraints(const LimitModel& model, const SubdivPlan& plan) {
  SubdivConstraints out;
  for (const SubdivLine& line : plan.lines) {
    for (std::size_t j = 0; j < line.points.size(); ++j) {
      const SubdivPoint& p = line.points[j];
      const std::string name =
          line.name + ", point " + std::to_string(j) + " on face " + std::to_string(p.where.face);
      const LimitStencil stencil = model.stencils.stencil(p.where);
      out.set.add_position(p.where.s, p.where.t, p.target, name);
      out.stencils.push_back(stencil);
      out.points.push_back(p);
      if (p.tangency) {
        out.set.add_tangency(p.where.s, p.where.t, fdm::Plane{p.target, p.normal}, name);
        out.stencils.push_back(stencil);
        out.points.push_back(p);
      }
    }
  }
  return out;
}

fdm::Linearisation linearise(const SubdivConstraints& constraints,
                             const std::vector<double>& positions) {
  const fdm::ConstraintSet& set = constraints.set;
  const Eigen::Index rows = set.row_count();
  const Eigen::Index nodes = static_cast<Eigen::Index>(positions.size() / 3);
  fdm::Linearisation lin;
  lin.residuals.resize(rows);
  lin.directions = Eigen::MatrixX3d::Zero(rows, 3);
  lin.weight_of_row.resize(static_cast<std::size_t>(rows));
  std::vector<Eigen::Triplet<double>> weights, jac;
  int column = 0;
  auto add_column = [&](const std::vector<int>& ns, const std::vector<double>& w) {
    for (std::size_t k = 0; k < ns.size(); ++k) weights.emplace_back(ns[k], column, w[k]);
    return column++;
  };
  for (int k = 0; k < set.size(); ++k) {
    const fdm::Constraint& c = set[k];
    const LimitStencil& s = constraints.stencils[static_cast<std::size_t>(k)];
    const int row = set.first_row(k);
    if (c.kind == fdm::ConstraintKind::position) {
      const Vec3 p = apply(s.p, s.nodes, positions);
      const int col = add_column(s.nodes, s.p);
      for (int d = 0; d < 3; ++d) {
        lin.residuals(row + d) = p[static_cast<std::size_t>(d)] - c.target[static_cast<std::size_t>(d)];
        lin.directions(row + d, d) = 1.0;
        lin.weight_of_row[static_cast<std::size_t>(row + d)] = col;
        for (std::size_t n = 0; n < s.nodes.size(); ++n)
          jac.emplace_back(row + d, 3 * s.nodes[n] + d, s.p[n]);
      }
    } else {  // tangency: Pu·N = 0 and Pv·N = 0
      const std::vector<double>* ws[2] = {&s.du, &s.dv};
      for (int d = 0; d < 2; ++d) {
        const Vec3 t = apply(*ws[d], s.nodes, positions);
        lin.residuals(row + d) = subdiv::dot(t, c.plane.normal);
        lin.weight_of_row[static_cast<std::size_t>(row + d)] = add_column(s.nodes, *ws[d]);
        for (int e = 0; e < 3; ++e) {
          lin.directions(row + d, e) = c.plane.normal[static_cast<std::size_t>(e)];
          for (std::size_t n = 0; n < s.nodes.size(); ++n)
            jac.emplace_back(row + d, 3 * s.nodes[n] + e,
                             (*ws[d])[n] * c.plane.normal[static_cast<std::size_t>(e)]);
        }
      }
    }
  }
  lin.weights.resize(nodes, column);
  lin.weights.setFromTriplets(weights.begin(), weights.end());
  lin.jacobian.resize(rows, 3 * nodes);
  lin.jacobian.setFromTriplets(jac.begin(), jac.end());
  return lin;
}

namespace {

double max_abs(const Eigen::VectorXd& g) { return g.size() == 0 ? 0.0 : g.cwiseAbs().maxCoeff(); }

}  // namespace

SubdivSolveResult solve_subdiv(const MeshEquilibrium& equilibrium,
                               const std::vector<double>& original,
                               const SubdivConstraints& constraints,
                               const fdm::SolveOptions& options, double diagonal) {
  const Eigen::Index nl = equilibrium.free_count();
  const Eigen::Index unknowns = 3 * nl;
  Eigen::MatrixXd xl = equilibrium.gather(original, false);

  SubdivSolveResult result;
  result.tolerance = options.tolerance * (diagonal > 0.0 ? diagonal : 1.0);
  result.positions = original;
  fdm::Linearisation lin = linearise(constraints, original);
  double norm = max_abs(lin.residuals);
  while (norm > result.tolerance && result.iterations < options.max_iterations) {
    fdm::check_not_over_constrained(lin.residuals.size(), unknowns, constraints.set);
    // Wl: the weight columns restricted to the free nodes; Y = Dl⁻¹ Wl.
    Eigen::MatrixXd wl = Eigen::MatrixXd::Zero(nl, lin.weights.cols());
    for (Eigen::Index col = 0; col < lin.weights.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(lin.weights, col); it; ++it) {
        const int slot = equilibrium.free_slot(static_cast<int>(it.row()));
        if (slot >= 0) wl(slot, col) += it.value();
      }
    const Eigen::MatrixXd y = equilibrium.apply_inverse(wl);
    // Jᵀ(3a + c, r) = Y(a, w_r) d_r[c].
    const Eigen::Index n_g = lin.residuals.size();
    Eigen::MatrixXd jt(unknowns, n_g);
    for (Eigen::Index r = 0; r < n_g; ++r) {
      const auto column = y.col(lin.weight_of_row[static_cast<std::size_t>(r)]);
      for (Eigen::Index a = 0; a < nl; ++a)
        for (int c = 0; c < 3; ++c) jt(3 * a + c, r) = column(a) * lin.directions(r, c);
    }
    const Eigen::VectorXd step = fdm::minimum_norm_step(jt, lin.residuals, constraints.set, unknowns,
                                                        options.rank_tolerance, result.tolerance);
    Eigen::MatrixXd df(nl, 3);
    for (Eigen::Index a = 0; a < nl; ++a)
      for (int c = 0; c < 3; ++c) df(a, c) = step(3 * a + c);
    const Eigen::MatrixXd trial_xl = xl + equilibrium.apply_inverse(df);
    std::vector<double> trial = equilibrium.scatter_free(original, trial_xl);
    fdm::Linearisation trial_lin = linearise(constraints, trial);
    const double trial_norm = max_abs(trial_lin.residuals);
    ++result.iterations;
    if (!(trial_norm < norm)) break;  // the round-off floor: keep the better mesh
    xl = trial_xl;
    result.positions = std::move(trial);
    lin = std::move(trial_lin);
    norm = trial_norm;
  }
  result.residual_norm = norm;
  result.converged = norm <= result.tolerance;
  return result;
}

}  // namespace linea::subdiv_charline
