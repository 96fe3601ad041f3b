// Minimum-norm step through a rank-revealing QR, and the diagnosis of dependent constraints.
#include "core/fdm/minimum_norm.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "core/error.h"
#include "core/fdm/messages.h"

namespace linea::fdm {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(Status::invalid_argument, "constraints: " + what);
}

std::string join_constraints(const std::set<int>& ks, const ConstraintSet& constraints) {
  std::string text;
  std::size_t m = 0;
  for (int k : ks) {
    if (m > 0) text += (m + 1 == ks.size()) ? " and " : ", ";
    text += constraints.describe(k);
    ++m;
  }
  return text;
}

// What one dependent constraint relates to.
struct Dependency {
  std::set<int> partners;
  bool conflicting = false;
  double mismatch = 0.0;
};

[[noreturn]] void report_dependencies(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr,
                                      const Eigen::VectorXd& scaled_g,
                                      const Eigen::VectorXd& row_norms,
                                      const ConstraintSet& constraints, double residual_tolerance) {
  const Eigen::Index n_g = scaled_g.size();
  const Eigen::Index rank = qr.rank();
  const auto& perm = qr.colsPermutation().indices();
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(rank, n_g).triangularView<Eigen::Upper>();
  const auto r11 = r.leftCols(rank).triangularView<Eigen::Upper>();

  std::map<int, Dependency> dependent;  // by constraint, in index order
  for (Eigen::Index j = rank; j < n_g; ++j) {
    const int row = perm(j);
    // Scaled row `row` ≈ Σ c_i (scaled row perm(i)), i < rank.
    const Eigen::VectorXd c = r11.solve(r.col(j));
    double mismatch = scaled_g(row);
    const double c_max = c.size() > 0 ? c.cwiseAbs().maxCoeff() : 0.0;
    Dependency& dep = dependent[constraints.constraint_of_row(row)];
    for (Eigen::Index i = 0; i < rank; ++i) {
      mismatch -= c(i) * scaled_g(perm(i));
      if (std::abs(c(i)) > 1e-8 * c_max)
        dep.partners.insert(constraints.constraint_of_row(perm(i)));
    }
    mismatch *= row_norms(row);  // back in the units of the row's own residual
    if (std::abs(mismatch) > residual_tolerance) {
      dep.conflicting = true;
      dep.mismatch = std::max(dep.mismatch, std::abs(mismatch));
    }
  }

  std::string text = "the " + std::to_string(n_g) + " constraint equations have rank " +
                     std::to_string(rank) + ", so they are not independent:";
  bool first = true;
  for (auto& [k, dep] : dependent) {
    dep.partners.erase(k);
    text += first ? " " : "; ";
    first = false;
    text += constraints.describe(k);
    if (dep.partners.empty()) {
      text += dep.conflicting ? " contradicts itself" : " has dependent rows of its own";
    } else if (dep.conflicting) {
      text += " conflicts with " + join_constraints(dep.partners, constraints) +
              " (no shape satisfies them all; mismatch " + detail::short_number(dep.mismatch) + ")";
    } else {
      text += " is redundant with " + join_constraints(dep.partners, constraints) +
              " (it asks nothing they do not already impose)";
    }
  }
  text += ". Remove or change the dependent constraints";
  fail(text);
}

}  // namespace

void check_not_over_constrained(Eigen::Index rows, Eigen::Index unknowns,
                                const ConstraintSet& constraints) {
  if (rows <= unknowns) return;
  auto count = [](Eigen::Index n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  fail("over-constrained: " + count(rows, "constraint equation") + " (" +
       count(constraints.size(), "constraint") + ") but only " + count(unknowns, "free unknown") +
       " (" + count(unknowns / 3, "free control point") +
       " x 3); free more control points or remove constraints");
}

Eigen::VectorXd minimum_norm_step(const Eigen::MatrixXd& jt, const Eigen::VectorXd& g,
                                  const ConstraintSet& constraints, Eigen::Index unknowns,
                                  double rank_tolerance, double residual_tolerance) {
  const Eigen::Index n_g = g.size();
  if (n_g == 0) return Eigen::VectorXd::Zero(jt.rows());
  check_not_over_constrained(n_g, unknowns, constraints);

  // A row that no free node reaches is exactly zero (Dl⁻¹ of a zero
  // right-hand side, and Householder reflections keep a zero column zero);
  // treat the round-off neighbourhood of zero alike.
  const Eigen::VectorXd norms = jt.colwise().norm().transpose();
  const double max_norm = norms.maxCoeff();
  std::set<int> inert;
  for (Eigen::Index row = 0; row < n_g; ++row) {
    if (!(norms(row) > 1e-13 * max_norm))
      inert.insert(constraints.constraint_of_row(static_cast<int>(row)));
  }
  if (!inert.empty()) {
    fail(join_constraints(inert, constraints) + (inert.size() == 1 ? " depends" : " depend") +
         " only on fixed control points, so no force on the free nodes can satisfy " +
         (inert.size() == 1 ? "it; free control points near it or remove it"
                            : "them; free control points near them or remove them"));
  }

  const Eigen::MatrixXd a = jt * norms.cwiseInverse().asDiagonal();
  const Eigen::VectorXd scaled_g = g.cwiseQuotient(norms);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(rank_tolerance);
  if (qr.rank() < n_g) report_dependencies(qr, scaled_g, norms, constraints, residual_tolerance);

  // J̃ᵀ P = Q R  ⇒  ΔF = −J̃ᵀ (J̃ J̃ᵀ)⁻¹ G̃ = −Q R⁻ᵀ Pᵀ G̃.
  const auto& perm = qr.colsPermutation().indices();
  Eigen::VectorXd pg(n_g);
  for (Eigen::Index j = 0; j < n_g; ++j) pg(j) = scaled_g(perm(j));
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(n_g, n_g).triangularView<Eigen::Upper>();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(jt.rows());
  y.head(n_g) = r.triangularView<Eigen::Upper>().transpose().solve(pg);
  return -(qr.householderQ() * y);
}

}  // namespace linea::fdm
