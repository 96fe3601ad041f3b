// The basis and the polynomial sums of low-order surface evaluation, for a degree fixed at compile time or not.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "core/bspline/knot_vector.h"
#include "core/subdiv/vec3.h"

namespace linea::bspline::detail {

// Every kernel takes its degree as a template argument P (Q) when P > 0 and
// from its runtime argument p otherwise. The arithmetic is the same either
// way, in the same order, so a fixed-degree kernel returns the runtime one's
// values bit for bit; with a constant degree the compiler unrolls the short
// loops over the p + 1 functions, which is most of the cost of a sample.
// KnotVector and BSplineSurface dispatch degrees 1 to 5 to the fixed
// kernels (styling patches are mostly of degree 3 or 5).

template <int P>
constexpr int degree_of(int p) {
  return P > 0 ? P : p;
}

// Calls f(std::integral_constant<int, D>{}) with D = degree for degrees 1 to
// 5 and D = 0 (the runtime-degree kernels) for the others.
template <class F>
inline void with_degree(int degree, F&& f) {
  switch (degree) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    default: return f(std::integral_constant<int, 0>{});
  }
}

// A span's knot-difference reciprocals (KnotVector::reciprocals): level j's
// entries start at level_offset(j), and its entry r (r < j) is
// 1 / (u_{s+r+1} - u_{s+1-j+r}), the divisor of A2.2's quotient r at degree
// j. They depend on the knots alone, so the basis algorithms multiply by
// them instead of dividing by a difference formed at every t: the
// divisions' latency was most of a basis's cost (measured).
constexpr int level_offset(int j) { return j * (j - 1) / 2; }

// A2.2 in place: the p + 1 basis functions of degree p that are non-zero at
// t in `span`, into n[0..p]; `reciprocals` are the span's.
template <int P>
inline void basis_functions_in_place(const double* knots, const double* reciprocals, int span,
                                     int p_runtime, double t, double* n) {
  const int p = degree_of<P>(p_runtime);
  double left[max_degree + 1];
  double right[max_degree + 1];
  n[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    const double* level = reciprocals + level_offset(j);
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] * level[r];
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
}

// A2.3's triangle: ndu[r][j] (r <= j) the basis functions of degree j (the
// same arithmetic as basis_functions_in_place).
template <int P>
inline void basis_triangle(const double* knots, const double* reciprocals, int span, int p_runtime,
                           double t, double (*ndu)[max_degree + 1]) {
  const int p = degree_of<P>(p_runtime);
  double left[max_degree + 1];
  double right[max_degree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    const double* level = reciprocals + level_offset(j);
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = ndu[r][j - 1] * level[r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
}

// KnotVector::low_order_derivatives (see there) on the knots of a degree-p
// vector and the span's reciprocals.
template <int P>
inline void low_order_basis(const double* knots, const double* reciprocals, int span,
                            int p_runtime, double t, int order, KnotVector::LowOrderBasis& ders) {
  const int p = degree_of<P>(p_runtime);
  const int asked = std::clamp(order, 0, 2);
  const int top = std::min(asked, p);
  for (int k = top + 1; k <= asked; ++k) std::fill_n(ders[static_cast<std::size_t>(k)].begin(), p + 1, 0.0);
  constexpr int size = max_degree + 1;
  if (top == 0) {
    // A2.2 in place, as basis_function_derivatives does for order 0.
    basis_functions_in_place<P>(knots, reciprocals, span, p, t, ders[0].data());
    return;
  }
  // The triangle of basis_function_derivatives: the functions of degrees
  // p - 2, p - 1 and p.
  double ndu[size][size];
  basis_triangle<P>(knots, reciprocals, span, p, t, ndu);
  for (int r = 0; r <= p; ++r) ders[0][static_cast<std::size_t>(r)] = ndu[r][p];
  // A2.3's loop for k = 1 and 2 written out: its coefficients a_{k,j} are
  // a_{1,0} = 1 / (u_{i+p} - u_i) and a_{1,1} = -1 / (u_{i+p+1} - u_{i+1})
  // (i = span - p + r), present where the function of degree p - 1 they
  // weigh can be non-zero, and a_{2,j} their differences over the knot
  // differences of degree p - 1: reciprocals of levels p and p - 1. The
  // same operations in the same order as the general loop (including
  // d = 0 + ... where it adds to zero, and 1 * x where it starts from 1).
  const double* level_p = reciprocals + level_offset(p);
  const double* level_q = reciprocals + level_offset(p - 1);
  const double first = p;
  const double second = first * (p - 1);
  for (int r = 0; r <= p; ++r) {
    double a10 = 0.0;
    double a11 = 0.0;
    double d = 0.0;
    if (r >= 1) {
      a10 = 1.0 * level_p[r - 1];
      d = a10 * ndu[r - 1][p - 1];
    }
    if (r <= p - 1) {
      a11 = -1.0 * level_p[r];
      d += a11 * ndu[r][p - 1];
    }
    ders[1][static_cast<std::size_t>(r)] = d * first;
    if (top < 2) continue;
    d = 0.0;
    if (r >= 2) d = (a10 * level_q[r - 2]) * ndu[r - 2][p - 2];
    if (r >= 1 && r <= p - 1) d += ((a11 - a10) * level_q[r - 1]) * ndu[r - 1][p - 2];
    if (r <= p - 2) d += (-a11 * level_q[r]) * ndu[r][p - 2];
    ders[2][static_cast<std::size_t>(r)] = d * second;
  }
}

// S and its derivatives up to Order (<= 2) of a polynomial surface in two
// passes: row[k][s] = sum_r N^(k)_r(u) P(r, s) (u_sums), then skl[k][l] =
// sum_s N^(l)_s(v) row[k][s] (v_sums). `net` points at the control point
// (span_u - p, span_v - q) of a net count_v points wide. Every sum starts at
// 0 and adds in r (then s) order, as the general sums of BSplineSurface do,
// so the values are the same bit for bit. Rows of nu, nv above the degree
// are zero, so their sums are exactly 0.
using RowTable = double[3][max_degree + 1][3];

// One order's u pass as plain loops: adds to acc[i] (zero on entry), in r
// order for r = 0..p, basis[r] times the i-th double of the block of
// `Width` doubles that starts at row r of the net.
template <int Width, typename Basis>
inline __attribute__((always_inline)) void plain_u_pass(const subdiv::Vec3* net, int count_v, int p,
                                                        const Basis& basis, double (&acc)[Width]) {
  for (int r = 0; r <= p; ++r) {
    const double* line = net[static_cast<std::ptrdiff_t>(r) * count_v].data();
    const double b = basis[static_cast<std::size_t>(r)];
    for (int i = 0; i < Width; ++i) acc[i] += b * line[i];
  }
}

// With Q fixed the q + 1
// points of a row are one contiguous block of 3 (q + 1) coordinates, summed
// as one fixed-size Eigen array: the same products and additions per
// coordinate, two at a time.
//
// Plain (for the AVX build of the kernels, see avx_dispatch.h): the same
// sums as plain loops over the block, which the compiler widens to the
// target's vectors (Eigen's fixed arrays keep the two-double packets of
// the baseline); each coordinate's operations are the same either way.
template <int Order, int P, int Q, bool Plain = false>
inline void u_sums(const subdiv::Vec3* net, int count_v, int p_runtime, int q_runtime,
                   const KnotVector::LowOrderBasis& nu, RowTable& row) {
  static_assert(sizeof(subdiv::Vec3) == 3 * sizeof(double), "Vec3 holds three packed doubles");
  const int p = degree_of<P>(p_runtime);
  const int q = degree_of<Q>(q_runtime);
  if constexpr (Q > 0 && Plain) {
    constexpr int width = 3 * (Q + 1);
    for (int k = 0; k <= Order; ++k) {
      double acc[width] = {};
      plain_u_pass<width>(net, count_v, p, nu[static_cast<std::size_t>(k)], acc);
      double* out = &row[k][0][0];
      for (int i = 0; i < width; ++i) out[i] = acc[i];
    }
  } else if constexpr (Q > 0) {
    using Block = Eigen::Array<double, 3 * (Q + 1), 1>;
    // One order at a time, so that its sums stay in registers.
    for (int k = 0; k <= Order; ++k) {
      Block acc = Block::Zero();
      for (int r = 0; r <= p; ++r) {
        const Eigen::Map<const Block> line(net[static_cast<std::ptrdiff_t>(r) * count_v].data());
        acc += nu[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)] * line;
      }
      Eigen::Map<Block> out(&row[k][0][0]);
      out = acc;
    }
  } else {
    // One pass over the control points for all orders, a row of the net at
    // a time (each sum still adds in r order).
    for (int k = 0; k <= Order; ++k) {
      for (int s = 0; s <= q; ++s) row[k][s][0] = row[k][s][1] = row[k][s][2] = 0.0;
    }
    for (int r = 0; r <= p; ++r) {
      const subdiv::Vec3* line = net + static_cast<std::ptrdiff_t>(r) * count_v;
      for (int k = 0; k <= Order; ++k) {
        const double b = nu[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
        for (int s = 0; s <= q; ++s) {
          const subdiv::Vec3& c = line[s];
          row[k][s][0] += b * c[0];
          row[k][s][1] += b * c[1];
          row[k][s][2] += b * c[2];
        }
      }
    }
  }
}

// skl holds (Order + 1)^2 entries, index k (Order + 1) + l; only k + l <=
// Order are written. The sums over s run in s order; for each basis value
// nv[l][s] all orders k take their term at once. Without Position the
// sum of S itself (k = l = 0, what a curvature does not need) is left out
// and skl[0] is not written; the other sums are the same.
template <int Order, int Q, bool Position = true>
inline void v_sums(const RowTable& row, int q_runtime, const KnotVector::LowOrderBasis& nv,
                   subdiv::Vec3* skl) {
  const int q = degree_of<Q>(q_runtime);
  constexpr std::size_t size = Order + 1;
  double acc[Order + 1][Order + 1][3];  // [l][k]
  for (int l = 0; l <= Order; ++l) {
    for (int k = 0; k + l <= Order; ++k) acc[l][k][0] = acc[l][k][1] = acc[l][k][2] = 0.0;
  }
  if constexpr (Position) {
    for (int l = 0; l <= Order; ++l) {
      for (int s = 0; s <= q; ++s) {
        const double b = nv[static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
        for (int k = 0; k + l <= Order; ++k) {
          acc[l][k][0] += b * row[k][s][0];
          acc[l][k][1] += b * row[k][s][1];
          acc[l][k][2] += b * row[k][s][2];
        }
      }
    }
  } else {
    // The l = 0 pass on its own, from k = 1, so that each pass keeps a
    // fixed count of sums (each sum still adds in s order).
    for (int s = 0; s <= q; ++s) {
      const double b = nv[0][static_cast<std::size_t>(s)];
      for (int k = 1; k <= Order; ++k) {
        acc[0][k][0] += b * row[k][s][0];
        acc[0][k][1] += b * row[k][s][1];
        acc[0][k][2] += b * row[k][s][2];
      }
    }
    for (int l = 1; l <= Order; ++l) {
      for (int s = 0; s <= q; ++s) {
        const double b = nv[static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
        for (int k = 0; k + l <= Order; ++k) {
          acc[l][k][0] += b * row[k][s][0];
          acc[l][k][1] += b * row[k][s][1];
          acc[l][k][2] += b * row[k][s][2];
        }
      }
    }
  }
  for (int l = 0; l <= Order; ++l) {
    for (int k = Position || l > 0 ? 0 : 1; k + l <= Order; ++k) {
      skl[static_cast<std::size_t>(k) * size + static_cast<std::size_t>(l)] = {
          acc[l][k][0], acc[l][k][1], acc[l][k][2]};
    }
  }
}

// u_sums and v_sums of the Plain kernels with Q fixed, the rows kept by s
// ([s][k][coordinate]) instead of by k: the v sums of one basis value
// nv[l][s] then take one contiguous block of 3 (Order + 1 - l) values, which
// the compiler widens like the u sums. Every value is the same sum as in
// u_sums and v_sums (from 0, in r then s order, no fused operation), so the
// same bit for bit.
// The v sums of polynomial_sums_by_column for the derivative order L along
// v and up (one fixed-size block of 3 (Order + 1 - L) values each).
template <int Order, int Q, int L>
inline void column_v_sums(const double (&row)[Q + 1][3 * (Order + 1)],
                          const KnotVector::LowOrderBasis& nv, subdiv::Vec3* skl) {
  if constexpr (L <= Order) {
    constexpr int count = 3 * (Order + 1 - L);  // the orders k with k + L <= Order
    constexpr std::size_t size = Order + 1;
    double acc[count] = {};
    for (int s = 0; s <= Q; ++s) {
      const double b = nv[static_cast<std::size_t>(L)][static_cast<std::size_t>(s)];
      for (int i = 0; i < count; ++i) acc[i] += b * row[s][i];
    }
    for (int k = 0; k + L <= Order; ++k) {
      skl[static_cast<std::size_t>(k) * size + static_cast<std::size_t>(L)] = {
          acc[3 * k], acc[3 * k + 1], acc[3 * k + 2]};
    }
    column_v_sums<Order, Q, L + 1>(row, nv, skl);
  }
}

template <int Order, int P, int Q>
inline void polynomial_sums_by_column(const subdiv::Vec3* net, int count_v, int p_runtime,
                                      const KnotVector::LowOrderBasis& nu,
                                      const KnotVector::LowOrderBasis& nv, subdiv::Vec3* skl) {
  static_assert(Q > 0, "a fixed degree along v");
  static_assert(sizeof(subdiv::Vec3) == 3 * sizeof(double), "Vec3 holds three packed doubles");
  const int p = degree_of<P>(p_runtime);
  constexpr int width = 3 * (Q + 1);
  constexpr int block = 3 * (Order + 1);
  double row[Q + 1][block];
  for (int k = 0; k <= Order; ++k) {
    double acc[width] = {};
    plain_u_pass<width>(net, count_v, p, nu[static_cast<std::size_t>(k)], acc);
    for (int s = 0; s <= Q; ++s) {
      for (int c = 0; c < 3; ++c) row[s][3 * k + c] = acc[3 * s + c];
    }
  }
  column_v_sums<Order, Q, 0>(row, nv, skl);
}

template <int Order, int P, int Q, bool Plain = false>
inline void polynomial_sums(const subdiv::Vec3* net, int count_v, int p, int q,
                            const KnotVector::LowOrderBasis& nu,
                            const KnotVector::LowOrderBasis& nv, subdiv::Vec3* skl) {
  if constexpr (Q > 0 && Plain) {
    polynomial_sums_by_column<Order, P, Q>(net, count_v, p, nu, nv, skl);
  } else {
    RowTable row;
    u_sums<Order, P, Q, Plain>(net, count_v, p, q, nu, row);
    v_sums<Order, Q>(row, q, nv, skl);
  }
}

}  // namespace linea::bspline::detail
