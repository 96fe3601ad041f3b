// solve(): Newton steps on the external forces with the minimum-norm update.
#include "core/fdm/solver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "core/error.h"
#include "core/fdm/messages.h"
#include "core/fdm/minimum_norm.h"
#include "core/fdm/transposed_product.h"

namespace linea::fdm {

namespace {

void check_options(const SolveOptions& o) {
  auto bad = [](const std::string& what) {
    throw Error(Status::invalid_argument, "options: " + what);
  };
  if (!std::isfinite(o.tolerance) || !(o.tolerance > 0.0)) {
    bad("tolerance " + detail::number(o.tolerance) + " must be finite and > 0");
  }
  if (o.max_iterations < 1)
    bad("max_iterations " + std::to_string(o.max_iterations) + " must be >= 1");
  if (!std::isfinite(o.rank_tolerance) || !(o.rank_tolerance > 0.0) || o.rank_tolerance >= 1.0) {
    bad("rank_tolerance " + detail::number(o.rank_tolerance) + " must be in (0, 1)");
  }
}

double bounding_diagonal(const std::vector<Vec3>& points) {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-lo[0], -lo[1], -lo[2]};
  for (const Vec3& p : points) {
    for (std::size_t d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  const Vec3 e{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  return std::sqrt(subdiv::dot(e, e));
}

// The Jacobian J = (∂G/∂xl) Dl⁻¹ in compressed form. Row r of ∂G/∂xl is
// direction_r ⊗ (free rows of column w_r of W), so with Y = Dl⁻¹ Wl
// (m solves through the one factor, Dl being symmetric) and the thin QR
// Y = Q_Y R_Y:  Jᵀ[3a + c, r] = Y(a, w_r) d_r[c] = Σ_i Q_Y(a, i) K(3i + c, r)
// with K(3i + c, r) = R_Y(i, w_r) d_r[c]. (I ⊗ Q_Y) has orthonormal
// columns, so K carries all of J's rank information on 3 min(nl, m) rows
// instead of 3 nl, and the dense work on nl-sized data is one QR of Y.
struct CompressedJacobian {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_y;
  Eigen::MatrixXd k;  // 3 min(nl, m) x nG
};

CompressedJacobian compressed_jacobian(const Equilibrium& eq, const Linearisation& lin) {
  const Eigen::Index nl = eq.free_count();
  const Eigen::Index m = lin.weights.cols();
  Eigen::MatrixXd wl = Eigen::MatrixXd::Zero(nl, m);
  for (Eigen::Index col = 0; col < m; ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(lin.weights, col); it; ++it) {
      const int slot = eq.free_slot(static_cast<int>(it.row()));
      if (slot >= 0) wl(slot, col) += it.value();  // fixed nodes are not unknowns
    }
  }
  CompressedJacobian out;
  out.qr_y.compute(eq.apply_inverse(wl));
  const Eigen::Index rank_bound = std::min(nl, m);
  const Eigen::MatrixXd r_y =
      out.qr_y.matrixQR().topRows(rank_bound).triangularView<Eigen::Upper>();
  const Eigen::Index n_g = lin.residuals.size();
  out.k.resize(3 * rank_bound, n_g);
  for (Eigen::Index r = 0; r < n_g; ++r) {
    const auto column = r_y.col(lin.weight_of_row[static_cast<std::size_t>(r)]);
    for (Eigen::Index i = 0; i < rank_bound; ++i) {
      for (int c = 0; c < 3; ++c) out.k(3 * i + c, r) = column(i) * lin.directions(r, c);
    }
  }
  return out;
}

// ΔF (nl x 3) = (I ⊗ Q_Y) ΔF_K.
Eigen::MatrixXd expand_step(const CompressedJacobian& jac, const Eigen::VectorXd& step,
                            Eigen::Index nl) {
  Eigen::MatrixXd df = Eigen::MatrixXd::Zero(nl, 3);
  for (Eigen::Index i = 0; i < step.size() / 3; ++i) {
    for (int c = 0; c < 3; ++c) df(i, c) = step(3 * i + c);
  }
  return jac.qr_y.householderQ() * df;
}

// ΔF = −Jᵀ (J Jᵀ)⁻¹ G from the responses: with Y the responses of W's
// columns, Jᵀ[3a + c, r] = Y(a, w_r) d_r[c], so (J Jᵀ)(r, s) =
// (d_r · d_s) (Yᵀ Y)(w_r, w_s) and, with the multipliers μ,
// ΔF = −Y Λ where Λ(w, c) = Σ over the rows r with w_r = w of d_r[c] μ_r.
// Empty when well_conditioned_multipliers declines.
Eigen::MatrixXd gram_step(const Equilibrium& eq, const Linearisation& lin, Responses& responses,
                          double residual_target) {
  const std::vector<int> columns = responses.columns_for(eq, lin.weights);
  const Eigen::Index n_g = lin.residuals.size();
  std::vector<int> kept(static_cast<std::size_t>(n_g));
  for (Eigen::Index r = 0; r < n_g; ++r) {
    kept[static_cast<std::size_t>(r)] =
        columns[static_cast<std::size_t>(lin.weight_of_row[static_cast<std::size_t>(r)])];
  }
  const RowGram gram{lin.directions, kept, responses.gram_data(), responses.gram_stride()};
  // Jᵀ μ = Y Λ(μ), nl x 3, with Y all kept responses and Λ's row k the sum
  // of d_r μ_r over the rows r whose column is kept column k: one dense
  // product instead of one outer product per column (a column no row uses
  // has a zero row).
  const auto y = responses.all();
  auto lambda_of = [&](const Eigen::VectorXd& mu) {
    Eigen::MatrixX3d lambda = Eigen::MatrixX3d::Zero(y.cols(), 3);
    for (Eigen::Index r = 0; r < n_g; ++r)
      lambda.row(kept[static_cast<std::size_t>(r)]) += mu(r) * lin.directions.row(r);
    return lambda;
  };
  auto forces_of = [&](const Eigen::VectorXd& mu) -> Eigen::MatrixXd {
    return responses.times(lambda_of(mu));
  };
  // J (Jᵀ μ): row r is d_r · (y_{w_r}ᵀ Jᵀ μ), all the y_kᵀ (Jᵀ μ) in one product.
  // The last μ and its Jᵀ μ are kept: the refinement usually ends on the μ
  // it has just checked, whose forces are then the step's.
  Eigen::VectorXd last_mu;
  Eigen::MatrixXd last_forces;
  auto apply_gram = [&](const Eigen::VectorXd& mu) {
    last_mu = mu;
    last_forces = forces_of(mu);
    const Eigen::MatrixXd& f = last_forces;
    const Eigen::MatrixX3d projected = transposed_product(y, f);
    Eigen::VectorXd out(n_g);
    for (Eigen::Index r = 0; r < n_g; ++r)
      out(r) = lin.directions.row(r).dot(projected.row(kept[static_cast<std::size_t>(r)]));
    return out;
  };
  const std::optional<Eigen::VectorXd> mu =
      well_conditioned_multipliers(gram, lin.residuals, apply_gram, residual_target);
  if (!mu) return {};
  const bool checked = last_mu.size() == mu->size() &&
                       std::memcmp(last_mu.data(), mu->data(),
                                   sizeof(double) * static_cast<std::size_t>(mu->size())) == 0;
  return -(checked ? last_forces : forces_of(*mu));
}

double max_abs(const Eigen::VectorXd& g) {
  return g.size() == 0 ? 0.0 : g.cwiseAbs().maxCoeff();
}

}  // namespace

SolveResult solve(const Equilibrium& equilibrium, const bspline::BSplineSurface& surface,
                  const ConstraintSet& constraints, const SolveOptions& options,
                  Responses* kept_responses, Workspace* kept_workspace) {
  check_options(options);
  Workspace own_workspace;
  Workspace& workspace = kept_workspace ? *kept_workspace : own_workspace;
  Responses own_responses(&workspace);
  Responses& responses = kept_responses ? *kept_responses : own_responses;
  const BarNetwork& network = equilibrium.network();
  if (surface.count_u() != network.count_u() || surface.count_v() != network.count_v()) {
    throw Error(Status::invalid_argument, "surface: its " + std::to_string(surface.count_u()) +
                                              " x " + std::to_string(surface.count_v()) +
                                              " control net does not match the " +
                                              std::to_string(network.count_u()) + " x " +
                                              std::to_string(network.count_v()) + " bar network");
  }

  const std::vector<Vec3>& original = surface.control_points();
  const Eigen::MatrixXd xf = equilibrium.gather_fixed(original);
  const Eigen::MatrixXd xl0 = equilibrium.gather_free(original);
  Eigen::MatrixXd xl = xl0;

  SolveResult result;
  result.forces = equilibrium.forces_for(xl, xf);
  const double scale = bounding_diagonal(original);
  result.tolerance = options.tolerance * (scale > 0.0 ? scale : 1.0);

  bspline::BSplineSurface current = surface;
  Linearisation lin = constraints.linearise_factored(current);
  double norm = max_abs(lin.residuals);
  while (norm > result.tolerance && result.iterations < options.max_iterations) {
    const Eigen::Index unknowns = 3 * static_cast<Eigen::Index>(equilibrium.free_count());
    check_not_over_constrained(lin.residuals.size(), unknowns, constraints);
    // The step's own linearised residual need not be smaller than a
    // hundredth of the tolerance the solve stops at.
    Eigen::MatrixXd df = gram_step(equilibrium, lin, responses, 1e-2 * result.tolerance);
    if (df.size() == 0) {
      // Not clearly well conditioned: the rank-revealing route, which also
      // names dependent or unreachable constraints.
      const CompressedJacobian jac = compressed_jacobian(equilibrium, lin);
      const Eigen::VectorXd step = minimum_norm_step(jac.k, lin.residuals, constraints, unknowns,
                                                     options.rank_tolerance, result.tolerance);
      df = expand_step(jac, step, equilibrium.free_count());
    }
    // x is linear in F: x(F + ΔF) = x(F) + Dl⁻¹ ΔF, which keeps the
    // unconstrained directions exactly where they were.
    Eigen::MatrixXd moved(xl.rows(), 3);
    equilibrium.apply_inverse(df, moved, workspace.sweep);
    const Eigen::MatrixXd trial_xl = xl + moved;
    bspline::BSplineSurface trial =
        surface.with_control_points(equilibrium.scatter_free(original, trial_xl));
    Linearisation trial_lin = constraints.linearise_factored(trial);
    const double trial_norm = max_abs(trial_lin.residuals);
    ++result.iterations;
    if (!(trial_norm < norm)) break;  // round-off floor (or divergence): keep the better net
    xl = trial_xl;
    result.forces += df;
    current = std::move(trial);
    lin = std::move(trial_lin);
    norm = trial_norm;
  }

  result.control_points = current.control_points();
  result.residual_norm = norm;
  result.converged = norm <= result.tolerance;
  result.constraint_residuals.assign(static_cast<std::size_t>(constraints.size()), 0.0);
  for (int row = 0; row < constraints.row_count(); ++row) {
    double& r =
        result.constraint_residuals[static_cast<std::size_t>(constraints.constraint_of_row(row))];
    r = std::max(r, std::abs(lin.residuals(row)));
  }
  for (Eigen::Index a = 0; a < xl.rows(); ++a) {
    result.max_free_change = std::max(result.max_free_change, (xl.row(a) - xl0.row(a)).norm());
  }
  return result;
}

}  // namespace linea::fdm
