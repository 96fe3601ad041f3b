// solve_in_sweeps(): the forward, diagonal and backward sweeps of a SimplicialLDLT factor over blocks of columns.
#include "core/fdm/ldlt_solve.h"

#include <vector>

#include "core/bspline/avx_dispatch.h"

namespace linea::fdm {

namespace {

using Index = Eigen::Index;

// The strictly lower unit triangle L of the factor, by columns (the diagonal
// is implicit, D is kept apart).
struct LowerColumns {
  const int* outer;
  const int* inner_count;  // null when compressed
  const int* index;
  const double* value;

  // The entries of column j below the diagonal, skipped past rows <= j
  // exactly as Eigen's triangular solves do (in a factor there are none).
  Index first_below(Index j) const {
    Index p = outer[j];
    const Index stop = end(j);
    while (p < stop && index[p] < j) ++p;
    if (p < stop && index[p] == j) ++p;
    return p;
  }
  Index end(Index j) const { return inner_count ? outer[j] + inner_count[j] : outer[j + 1]; }
};

// Columns first .. first + width of rhs (width <= W) through one sweep; the
// scratch block x holds row i of the permuted system at x[i * W .. i * W + W).
template <int W>
inline __attribute__((always_inline)) void solve_block(const LowerColumns& l, const std::vector<double>& inverse_d, const int* perm,
                 const int* perm_inverse, const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                 Index first, Index width, std::vector<double>& x, Eigen::Ref<Eigen::MatrixXd>& out) {
  const Index n = rhs.rows();
  x.assign(static_cast<std::size_t>(n * W), 0.0);  // unused lanes stay zero
  // dest = P b: row perm[i] of dest is row i of b.
  for (Index c = 0; c < width; ++c) {
    const double* b = rhs.col(first + c).data();
    for (Index i = 0; i < n; ++i) x[static_cast<std::size_t>((perm ? perm[i] : i) * W + c)] = b[i];
  }
  double* xs = x.data();

  // L y = P b, by columns; a node whose every lane is still zero changes nothing.
  for (Index i = 0; i < n; ++i) {
    double t[W];
    bool any = false;
    for (int c = 0; c < W; ++c) {
      t[c] = xs[i * W + c];
      any |= t[c] != 0.0;
    }
    if (!any) continue;
    for (Index p = l.first_below(i), stop = l.end(i); p < stop; ++p) {
      const double v = l.value[p];
      double* xj = xs + static_cast<Index>(l.index[p]) * W;
      for (int c = 0; c < W; ++c) xj[c] -= t[c] * v;
    }
  }
  // D⁻¹ y, as Eigen multiplies: by the reciprocal of each pivot.
  for (Index i = 0; i < n; ++i) {
    const double s = inverse_d[static_cast<std::size_t>(i)];
    for (int c = 0; c < W; ++c) xs[i * W + c] = s * xs[i * W + c];
  }
  // Lᵀ z = y, row by row of Lᵀ (column by column of L) from the last.
  for (Index i = n - 1; i >= 0; --i) {
    double t[W];
    for (int c = 0; c < W; ++c) t[c] = xs[i * W + c];
    for (Index p = l.first_below(i), stop = l.end(i); p < stop; ++p) {
      const double v = l.value[p];
      const double* xj = xs + static_cast<Index>(l.index[p]) * W;
      for (int c = 0; c < W; ++c) t[c] -= v * xj[c];
    }
    for (int c = 0; c < W; ++c) xs[i * W + c] = t[c];
  }
  // out = P⁻¹ z: row perm_inverse[i] of out is row i of z.
  for (Index c = 0; c < width; ++c) {
    double* o = out.col(first + c).data();
    for (Index i = 0; i < n; ++i)
      o[perm_inverse ? perm_inverse[i] : i] = xs[i * W + c];
  }
}

#if LINEA_AVX
template <int W>
LINEA_TARGET_AVX void sweep_avx(const LowerColumns& l, const std::vector<double>& inverse_d,
                                    const int* perm, const int* perm_inverse,
                                    const Eigen::Ref<const Eigen::MatrixXd>& rhs, Index first,
                                    Index width, std::vector<double>& x,
                                    Eigen::Ref<Eigen::MatrixXd>& out) {
  solve_block<W>(l, inverse_d, perm, perm_inverse, rhs, first, width, x, out);
}
#endif

// solve_block compiled for the baseline and, where built, for AVX: the
// lanes' loops then take four lanes per instruction, each lane's
// operations unchanged (see avx_dispatch.h).
template <int W>
void sweep(const LowerColumns& l, const std::vector<double>& inverse_d, const int* perm,
           const int* perm_inverse, const Eigen::Ref<const Eigen::MatrixXd>& rhs, Index first,
           Index width, std::vector<double>& x, Eigen::Ref<Eigen::MatrixXd>& out, bool avx) {
#if LINEA_AVX
  if (avx) {
    sweep_avx<W>(l, inverse_d, perm, perm_inverse, rhs, first, width, x, out);
    return;
  }
#endif
  (void)avx;
  solve_block<W>(l, inverse_d, perm, perm_inverse, rhs, first, width, x, out);
}

}  // namespace

Eigen::MatrixXd solve_in_sweeps(const LdltFactor& factor, const Eigen::MatrixXd& rhs) {
  Eigen::MatrixXd out(rhs.rows(), rhs.cols());
  std::vector<double> scratch;
  solve_in_sweeps(factor, rhs, out, scratch);
  return out;
}

void solve_in_sweeps(const LdltFactor& factor, const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                     Eigen::Ref<Eigen::MatrixXd> out, std::vector<double>& scratch) {
  const Index n = rhs.rows();
  if (n == 0 || rhs.cols() == 0) return;
  const auto& lower = factor.matrixL().nestedExpression();
  const LowerColumns l{lower.outerIndexPtr(), lower.innerNonZeroPtr(), lower.innerIndexPtr(),
                       lower.valuePtr()};
  const auto& d = factor.vectorD();
  std::vector<double> inverse_d(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) inverse_d[static_cast<std::size_t>(i)] = 1.0 / d(i);
  const bool permuted = factor.permutationP().size() > 0;
  const int* perm = permuted ? factor.permutationP().indices().data() : nullptr;
  const int* perm_inverse = permuted ? factor.permutationPinv().indices().data() : nullptr;

  const bool avx = bspline::avx_available();
  for (Index first = 0; first < rhs.cols();) {
    // Eight lanes for five or more columns (the unused lanes cost less than
    // another sweep), else the narrowest block that holds them.
    const Index left = rhs.cols() - first;
    if (left >= 5) {
      const Index width = left < 8 ? left : 8;
      sweep<8>(l, inverse_d, perm, perm_inverse, rhs, first, width, scratch, out, avx);
      first += width;
    } else if (left >= 3) {
      sweep<4>(l, inverse_d, perm, perm_inverse, rhs, first, left, scratch, out, avx);
      first += left;
    } else if (left == 2) {
      sweep<2>(l, inverse_d, perm, perm_inverse, rhs, first, 2, scratch, out, avx);
      first += 2;
    } else {
      sweep<1>(l, inverse_d, perm, perm_inverse, rhs, first, 1, scratch, out, avx);
      first += 1;
    }
  }
}

}  // namespace linea::fdm
