// Minimum-norm step through a rank-revealing QR, and the diagnosis of dependent constraints.
#include "core/fdm/minimum_norm.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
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

// Whether every Gram entry of the responses the rows use is finite: then
// rows whose directions share no non-zero coordinate give a zero entry without reading it.
bool finite_responses_gram(const RowGram& gram) {
  std::vector<int> used(gram.column);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (const int j : used) {
    for (const int i : used) {
      if (!std::isfinite(gram.responses_gram[i + j * gram.stride])) return false;
    }
  }
  return true;
}

// The connected groups of rows of the Gram matrix (rows r, s joined when
// entry (r, s) is not zero), each in ascending order. Each row is compared
// with the rows not yet grouped only.
std::vector<std::vector<Eigen::Index>> coupled_blocks(const RowGram& gram) {
  const Eigen::Index n = gram.size();
  const bool finite = finite_responses_gram(gram);
  // Which coordinates of each row's direction are not zero: two rows that
  // share none have a direction product of zeros only, exactly zero
  // whatever the order of its sums (the x, y and z rows of position
  // constraints), so with finite Gram entries their entry is zero.
  std::vector<unsigned char> support(static_cast<std::size_t>(n));
  for (Eigen::Index r = 0; r < n; ++r) {
    unsigned char bits = 0;
    for (int c = 0; c < 3; ++c)
      if (gram.directions(r, c) != 0.0) bits |= static_cast<unsigned char>(1u << c);
    support[static_cast<std::size_t>(r)] = bits;
  }
  std::vector<Eigen::Index> ungrouped(static_cast<std::size_t>(n));
  for (Eigen::Index r = 0; r < n; ++r) ungrouped[static_cast<std::size_t>(r)] = r;
  std::vector<std::vector<Eigen::Index>> blocks;
  std::size_t first = 0;  // ungrouped[first..] are not grouped yet, in ascending order
  while (first < ungrouped.size()) {
    std::vector<Eigen::Index> rows{ungrouped[first++]};
    for (std::size_t next = 0; next < rows.size(); ++next) {
      const Eigen::Index r = rows[next];
      const unsigned char reach = support[static_cast<std::size_t>(r)];
      // Keep the rows it does not reach, in their order.
      std::size_t kept = first;
      for (std::size_t i = first; i < ungrouped.size(); ++i) {
        const Eigen::Index s = ungrouped[i];
        const bool apart = finite && (reach & support[static_cast<std::size_t>(s)]) == 0;
        if (!apart && gram(r, s) != 0.0) {
          rows.push_back(s);
        } else {
          ungrouped[kept++] = s;
        }
      }
      ungrouped.resize(kept);
    }
    std::sort(rows.begin(), rows.end());
    blocks.push_back(std::move(rows));
  }
  return blocks;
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

std::optional<Eigen::VectorXd> well_conditioned_multipliers(
    const RowGram& gram, const Eigen::VectorXd& g,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply_gram,
    double residual_target) {
  const Eigen::Index n_g = g.size();
  if (n_g == 0) return Eigen::VectorXd(0);
  // The row norms of J are the square roots of the Gram diagonal; a zero
  // (or round-off) row is minimum_norm_step's to name.
  Eigen::VectorXd norms(n_g);
  for (Eigen::Index r = 0; r < n_g; ++r) norms(r) = std::sqrt(std::max(gram(r, r), 0.0));
  const double max_norm = norms.maxCoeff();
  if (!(max_norm > 0.0) || !std::isfinite(max_norm)) return std::nullopt;
  for (Eigen::Index row = 0; row < n_g; ++row) {
    if (!(norms(row) > 1e-13 * max_norm)) return std::nullopt;
  }
  const Eigen::VectorXd inverse_norms = norms.cwiseInverse();
  // Rows whose directions are orthogonal do not couple (position rows x, y
  // and z never do): the Gram matrix splits into independent blocks, each
  // factored alone (three blocks of nG / 3 cost a ninth of one of nG).
  // Blocks whose scaled matrices are equal entry for entry share one factor:
  // the x, y and z rows of position constraints give three equal blocks.
  const std::vector<std::vector<Eigen::Index>> blocks = coupled_blocks(gram);
  std::vector<Eigen::MatrixXd> distinct;  // the scaled matrix of each factor
  std::vector<std::size_t> source;        // the block each was made from
  std::vector<Eigen::LLT<Eigen::MatrixXd>> factors;
  std::vector<std::size_t> factor_of_block;
  factors.reserve(blocks.size());
  // A block whose rows all have one direction, bit for bit, has entries
  // (d . d) G(c_r, c_s) and norms from the same products: two such blocks
  // with the same direction product and the same columns in the same
  // order have the same scaled matrix entry for entry, found without
  // forming the second (the x, y and z blocks of position constraints).
  auto one_direction = [&](const std::vector<Eigen::Index>& rows) {
    for (const Eigen::Index r : rows) {
      for (int c = 0; c < 3; ++c) {
        const double a = gram.directions(r, c), b = gram.directions(rows[0], c);
        if (std::memcmp(&a, &b, sizeof a) != 0) return false;
      }
    }
    return true;
  };
  auto same_shape = [&](const std::vector<Eigen::Index>& a, const std::vector<Eigen::Index>& b) {
    if (a.size() != b.size() || !one_direction(a) || !one_direction(b)) return false;
    const double da = gram.directions.row(a[0]).dot(gram.directions.row(a[0]));
    const double db = gram.directions.row(b[0]).dot(gram.directions.row(b[0]));
    if (std::memcmp(&da, &db, sizeof da) != 0) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (gram.column[static_cast<std::size_t>(a[i])] != gram.column[static_cast<std::size_t>(b[i])])
        return false;
    }
    return true;
  };
  for (std::size_t block = 0; block < blocks.size(); ++block) {
    const std::vector<Eigen::Index>& rows = blocks[block];
    const auto like = std::find_if(source.begin(), source.end(),
                                   [&](std::size_t k) { return same_shape(blocks[k], rows); });
    if (like != source.end()) {
      factor_of_block.push_back(static_cast<std::size_t>(like - source.begin()));
      continue;
    }
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd scaled(n, n);
    for (Eigen::Index b = 0; b < n; ++b) {
      for (Eigen::Index a = 0; a < n; ++a) {
        scaled(a, b) = gram(rows[a], rows[b]) * inverse_norms(rows[a]) * inverse_norms(rows[b]);
      }
    }
    const auto same = std::find_if(distinct.begin(), distinct.end(), [&](const Eigen::MatrixXd& m) {
      return m.rows() == n && m == scaled;
    });
    if (same != distinct.end()) {
      factor_of_block.push_back(static_cast<std::size_t>(same - distinct.begin()));
      continue;
    }
    factor_of_block.push_back(factors.size());
    source.push_back(block);
    factors.emplace_back(scaled);
    distinct.push_back(std::move(scaled));
    const Eigen::LLT<Eigen::MatrixXd>& llt = factors.back();
    if (llt.info() != Eigen::Success) return std::nullopt;
    // The pivots are the squares of L's diagonal; a tiny one is a nearly
    // dependent row even where the condition estimate is optimistic.
    const Eigen::VectorXd pivots = llt.matrixLLT().diagonal().cwiseAbs2();
    if (!(pivots.minCoeff() > gram_rcond_floor * pivots.maxCoeff())) return std::nullopt;
    if (!(llt.rcond() > gram_rcond_floor)) return std::nullopt;
  }
  // (J Jᵀ) δ = r through the factors of the scaled blocks.
  auto solve = [&](const Eigen::VectorXd& r) -> Eigen::VectorXd {
    Eigen::VectorXd out(n_g);
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const std::vector<Eigen::Index>& rows = blocks[k];
      Eigen::VectorXd part(static_cast<Eigen::Index>(rows.size()));
      for (std::size_t a = 0; a < rows.size(); ++a)
        part(static_cast<Eigen::Index>(a)) = r(rows[a]) * inverse_norms(rows[a]);
      factors[factor_of_block[k]].solveInPlace(part);
      for (std::size_t a = 0; a < rows.size(); ++a)
        out(rows[a]) = part(static_cast<Eigen::Index>(a)) * inverse_norms(rows[a]);
    }
    return out;
  };
  // Corrected semi-normal equations: the factor of the (rounded) Gram
  // matrix is only a preconditioner; the residual is taken through J itself,
  // so the step ends as accurate as a QR's. Each round gains about
  // -log10(n_g eps cond(J Jᵀ)) digits.
  Eigen::VectorXd mu = solve(g);
  double previous = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 8; ++round) {
    const Eigen::VectorXd r = g - apply_gram(mu);
    const double size = r.cwiseAbs().maxCoeff();
    if (!std::isfinite(size)) return std::nullopt;
    if (!(size < 0.5 * previous)) break;  // round-off floor reached
    previous = size;
    if (size <= residual_target) break;  // as close as the caller needs
    mu += solve(r);
  }
  if (!mu.allFinite()) return std::nullopt;
  return mu;
}

}  // namespace linea::fdm
