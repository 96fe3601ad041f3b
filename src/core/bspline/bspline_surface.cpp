// Validation, evaluation (A3.6, A4.4 of The NURBS Book) and differential geometry of
// BSplineSurface.
#include "core/bspline/bspline_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include <Eigen/Dense>

#include "core/bspline/avx_dispatch.h"
#include "core/bspline/evaluation_kernels.h"
#include "core/bspline/messages.h"
#include "core/error.h"

namespace linea::bspline {

using detail::format_number;
using detail::throw_invalid;

namespace {

// Degree errors name the degree, not the knot vector that would carry it.
KnotVector make_knots(int degree, std::vector<double> knots, const std::string& degree_name,
                      const std::string& knots_name) {
  if (degree < 1 || degree > max_degree) {
    throw_invalid(degree_name,
                  std::to_string(degree) + " is not in 1.." + std::to_string(max_degree));
  }
  return KnotVector(degree, std::move(knots), knots_name);
}

KnotVector make_uniform_knots(int degree, int count, const std::string& degree_name,
                              const std::string& count_name, const std::string& knots_name) {
  if (degree < 1 || degree > max_degree) {
    throw_invalid(degree_name,
                  std::to_string(degree) + " is not in 1.." + std::to_string(max_degree));
  }
  if (count < degree + 1) {
    throw_invalid(count_name, std::to_string(count) + " control points are too few for degree " +
                                  std::to_string(degree) + " (at least " +
                                  std::to_string(degree + 1) + " are needed)");
  }
  return KnotVector::clamped_uniform(degree, count, 0.0, 1.0, knots_name);
}

std::string net_position(std::size_t k, int count_v) {
  const auto nv = static_cast<std::size_t>(count_v);
  return std::to_string(k) + " (i = " + std::to_string(k / nv) + ", j = " + std::to_string(k % nv) +
         ")";
}

void validate_net(const KnotVector& u, const KnotVector& v, const std::vector<Vec3>& points,
                  const std::vector<double>& weights) {
  const std::size_t nu = static_cast<std::size_t>(u.control_count());
  const std::size_t nv = static_cast<std::size_t>(v.control_count());
  if (points.size() != nu * nv) {
    throw_invalid("control_points", "the knot vectors and degrees make a " + std::to_string(nu) +
                                        " x " + std::to_string(nv) + " net of " +
                                        std::to_string(nu * nv) + " points, but " +
                                        std::to_string(points.size()) + " were given");
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (double c : points[k]) {
      if (!std::isfinite(c)) {
        throw_invalid("control_points", "point " + net_position(k, v.control_count()) +
                                            " has a non-finite coordinate (" + format_number(c) +
                                            ")");
      }
    }
  }
  if (weights.empty()) return;
  if (weights.size() != points.size()) {
    throw_invalid("weights", std::to_string(weights.size()) +
                                 " weights given; a rational surface needs one per control "
                                 "point (" +
                                 std::to_string(points.size()) + "), a polynomial one none");
  }
  for (std::size_t k = 0; k < weights.size(); ++k) {
    if (!std::isfinite(weights[k]) || !(weights[k] > 0.0)) {
      throw_invalid("weights", "weight " + net_position(k, v.control_count()) + " is " +
                                   format_number(weights[k]) + "; weights must be finite and > 0");
    }
  }
}

Eigen::Vector3d to_eigen(const Vec3& a) {
  return Eigen::Vector3d(a[0], a[1], a[2]);
}
Vec3 to_vec3(const Eigen::Vector3d& a) {
  return {a.x(), a.y(), a.z()};
}

double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// |Pu x Pv| against |Pu|^2 + |Pv|^2: scale-free, and it catches a vanishing
// Pu or Pv (a pole, a collapsed edge) even when rounding leaves a tiny,
// arbitrarily directed remainder there (rational surfaces do).
bool degenerate(const Eigen::Vector3d& pu, const Eigen::Vector3d& pv, double cross_length) {
  return !(cross_length > 1e-12 * (pu.squaredNorm() + pv.squaredNorm()));
}

std::string at_parameters(double u, double v) {
  return "(u, v) = (" + format_number(u) + ", " + format_number(v) + ")";
}

// The point and derivatives of a table in derivatives_into's order
// (index 3 k + l holds S_{u^k v^l}).
SurfacePoint from_table(const std::array<Vec3, 9>& d) {
  SurfacePoint s;
  s.position = d[0];
  s.du = d[3];
  s.dv = d[1];
  s.duu = d[6];
  s.duv = d[4];
  s.dvv = d[2];
  return s;
}

}  // namespace

BSplineSurface::BSplineSurface(KnotVector knots_u, KnotVector knots_v,
                               std::vector<Vec3> control_points, std::vector<double> weights)
    : knots_u_(std::move(knots_u)),
      knots_v_(std::move(knots_v)),
      points_(std::move(control_points)),
      weights_(std::move(weights)) {
  validate_net(knots_u_, knots_v_, points_, weights_);
}

BSplineSurface::BSplineSurface(int degree_u, int degree_v, std::vector<double> knots_u,
                               std::vector<double> knots_v, std::vector<Vec3> control_points,
                               std::vector<double> weights)
    : BSplineSurface(make_knots(degree_u, std::move(knots_u), "degree_u", "knots_u"),
                     make_knots(degree_v, std::move(knots_v), "degree_v", "knots_v"),
                     std::move(control_points), std::move(weights)) {}

BSplineSurface BSplineSurface::uniform(int degree_u, int degree_v, int count_u, int count_v,
                                       std::vector<Vec3> control_points,
                                       std::vector<double> weights) {
  return BSplineSurface(make_uniform_knots(degree_u, count_u, "degree_u", "count_u", "knots_u"),
                        make_uniform_knots(degree_v, count_v, "degree_v", "count_v", "knots_v"),
                        std::move(control_points), std::move(weights));
}

BSplineSurface BSplineSurface::with_control_points(std::vector<Vec3> control_points) const {
  BSplineSurface result(knots_u_, knots_v_, std::move(control_points), weights_);
  result.scratch_ = scratch_;
  return result;
}

void BSplineSurface::keep_scratch() {
  scratch_ = std::make_shared<ScratchSlot>();
}

Vec3 BSplineSurface::point(double u, double v) const {
  Vec3 p;
  derivatives_into(u, v, 0, &p);
  return p;
}

SurfacePoint BSplineSurface::evaluate(double u, double v) const {
  std::array<Vec3, 9> d;
  derivatives_into(u, v, 2, d.data());
  return from_table(d);
}

std::vector<std::vector<Vec3>> BSplineSurface::derivatives(double u, double v, int order) const {
  if (order < 0) throw_invalid("order", std::to_string(order) + " is negative");
  const auto size = static_cast<std::size_t>(order + 1);
  std::vector<Vec3> flat(size * size);
  derivatives_into(u, v, order, flat.data());
  std::vector<std::vector<Vec3>> skl(size, std::vector<Vec3>(size));
  for (std::size_t k = 0; k < size; ++k)
    for (std::size_t l = 0; l < size; ++l) skl[k][l] = flat[k * size + l];
  return skl;
}

namespace {

// Up to order 2 in fixed storage, above it on the heap (nothing asks for that
// but the general derivatives()).
template <class T>
class Table {
 public:
  explicit Table(int order) : size_(static_cast<std::size_t>(order + 1)) {
    if (size_ * size_ > fixed_.size()) heap_.resize(size_ * size_);
    std::fill(data(), data() + size_ * size_, T::Zero());
  }
  T& operator()(int k, int l) { return data()[static_cast<std::size_t>(k) * size_ + static_cast<std::size_t>(l)]; }

 private:
  T* data() { return heap_.empty() ? fixed_.data() : heap_.data(); }
  std::size_t size_;
  std::array<T, 9> fixed_;
  std::vector<T> heap_;
};

}  // namespace

void BSplineSurface::derivatives_into(double u, double v, int order, Vec3* skl) const {
  const int span_u = knots_u_.find_span(u, "u");
  const int span_v = knots_v_.find_span(v, "v");
  if (order <= 2) {
    KnotVector::LowOrderBasis nu;
    KnotVector::LowOrderBasis nv;
    knots_u_.low_order_derivatives(span_u, u, order, nu);
    knots_v_.low_order_derivatives(span_v, v, order, nv);
    sum_low_order(span_u, nu, span_v, nv, order, skl);
    return;
  }
  KnotVector::BasisTable nu;
  KnotVector::BasisTable nv;
  knots_u_.basis_function_derivatives(span_u, u, order, nu);
  knots_v_.basis_function_derivatives(span_v, v, order, nv);
  sum_derivatives(span_u, nu, span_v, nv, order, skl);
}

namespace {

// The kernels of evaluation_kernels.h for the degrees (p, q) of one
// surface: fixed (unrolled) for degrees 1 to 5, variable above. The same
// values either way.
template <int Order, bool Plain>
inline __attribute__((always_inline)) void polynomial_sums_of(
    const Vec3* net, int count_v, int p, int q, const KnotVector::LowOrderBasis& nu,
    const KnotVector::LowOrderBasis& nv, Vec3* skl) {
  detail::with_degree(p, [&](auto fixed_p) {
    detail::with_degree(q, [&](auto fixed_q) {
      constexpr int P = decltype(fixed_p)::value, Q = decltype(fixed_q)::value;
      // A fixed degree in one direction only falls back to both variable.
      if constexpr ((P == 0) == (Q == 0)) {
        detail::polynomial_sums<Order, P, Q, Plain>(net, count_v, p, q, nu, nv, skl);
      } else {
        detail::polynomial_sums<Order, 0, 0, Plain>(net, count_v, p, q, nu, nv, skl);
      }
    });
  });
}

#if LINEA_AVX
// The sums compiled for AVX (the plain loops widen to four lanes).
template <int Order>
LINEA_TARGET_AVX void polynomial_sums_avx(const Vec3* net, int count_v, int p, int q,
                                          const KnotVector::LowOrderBasis& nu,
                                          const KnotVector::LowOrderBasis& nv, Vec3* skl) {
  polynomial_sums_of<Order, true>(net, count_v, p, q, nu, nv, skl);
}
#endif

template <int Order>
void polynomial_sums(const Vec3* net, int count_v, int p, int q,
                     const KnotVector::LowOrderBasis& nu, const KnotVector::LowOrderBasis& nv,
                     Vec3* skl) {
#if LINEA_AVX
  if (avx_available()) {
    polynomial_sums_avx<Order>(net, count_v, p, q, nu, nv, skl);
    return;
  }
#endif
  polynomial_sums_of<Order, false>(net, count_v, p, q, nu, nv, skl);
}

template <bool Plain>
inline __attribute__((always_inline)) void u_sums_2_of(const Vec3* net, int count_v, int p, int q,
                                                       const KnotVector::LowOrderBasis& nu,
                                                       detail::RowTable& row) {
  detail::with_degree(p, [&](auto fixed_p) {
    detail::with_degree(q, [&](auto fixed_q) {
      constexpr int P = decltype(fixed_p)::value, Q = decltype(fixed_q)::value;
      if constexpr ((P == 0) == (Q == 0)) {
        detail::u_sums<2, P, Q, Plain>(net, count_v, p, q, nu, row);
      } else {
        detail::u_sums<2, 0, 0, Plain>(net, count_v, p, q, nu, row);
      }
    });
  });
}

#if LINEA_AVX
LINEA_TARGET_AVX void u_sums_2_avx(const Vec3* net, int count_v, int p, int q,
                                   const KnotVector::LowOrderBasis& nu, detail::RowTable& row) {
  u_sums_2_of<true>(net, count_v, p, q, nu, row);
}
#endif

void u_sums_2(const Vec3* net, int count_v, int p, int q, const KnotVector::LowOrderBasis& nu,
              detail::RowTable& row) {
#if LINEA_AVX
  if (avx_available()) {
    u_sums_2_avx(net, count_v, p, q, nu, row);
    return;
  }
#endif
  u_sums_2_of<false>(net, count_v, p, q, nu, row);
}

void v_sums_2(const detail::RowTable& row, int q, const KnotVector::LowOrderBasis& nv, Vec3* skl) {
  detail::with_degree(q, [&](auto fixed_q) {
    detail::v_sums<2, decltype(fixed_q)::value>(row, q, nv, skl);
  });
}

// v_sums_2 without the sum of S itself (skl[0] is left as it is).
void v_sums_2_derivatives(const detail::RowTable& row, int q, const KnotVector::LowOrderBasis& nv,
                          Vec3* skl) {
  detail::with_degree(q, [&](auto fixed_q) {
    detail::v_sums<2, decltype(fixed_q)::value, false>(row, q, nv, skl);
  });
}

// The rows of the general table that basis_function_derivatives would fill.
KnotVector::BasisTable to_table(const KnotVector::LowOrderBasis& n, int degree, int order) {
  const int rows = std::min(order, degree) + 1;
  KnotVector::BasisTable table(rows, degree + 1);
  for (int k = 0; k < rows; ++k) {
    for (int r = 0; r <= degree; ++r)
      table(k, r) = n[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
  }
  return table;
}

}  // namespace

void BSplineSurface::sum_low_order(int span_u, const KnotVector::LowOrderBasis& nu, int span_v,
                                   const KnotVector::LowOrderBasis& nv, int order,
                                   Vec3* skl) const {
  const int p = degree_u();
  const int q = degree_v();
  if (is_rational()) {
    sum_derivatives(span_u, to_table(nu, p, order), span_v, to_table(nv, q, order), order, skl);
    return;
  }
  const auto size = static_cast<std::size_t>(order + 1);
  std::fill(skl, skl + size * size, Vec3{0.0, 0.0, 0.0});
  const Vec3* net = points_.data() + index(span_u - p, span_v - q);
  switch (order) {
    case 0:
      polynomial_sums<0>(net, count_v(), p, q, nu, nv, skl);
      return;
    case 1:
      polynomial_sums<1>(net, count_v(), p, q, nu, nv, skl);
      return;
    default:
      polynomial_sums<2>(net, count_v(), p, q, nu, nv, skl);
      return;
  }
}

void BSplineSurface::sum_derivatives(int span_u, const KnotVector::BasisTable& nu, int span_v,
                                     const KnotVector::BasisTable& nv, int order,
                                     Vec3* skl) const {
  const int p = degree_u();
  const int q = degree_v();
  const bool rational = is_rational();
  const auto size = static_cast<std::size_t>(order + 1);
  std::fill(skl, skl + size * size, Vec3{0.0, 0.0, 0.0});

  if (!rational) {
    // The same sums as below in the same order, on three coordinates
    // instead of four (the weights are 1): what point() and evaluate() cost
    // on a polynomial surface, which is every sample of a projection.
    const int rows_u = static_cast<int>(nu.rows());
    const int rows_v = static_cast<int>(nv.rows());
    std::array<std::array<double, 3>, max_degree + 1> row;
    for (int k = 0; k <= order && k < rows_u; ++k) {
      for (int s = 0; s <= q; ++s) {
        double x = 0.0, y = 0.0, z = 0.0;
        const int j = span_v - q + s;
        for (int r = 0; r <= p; ++r) {
          const Vec3& c = points_[static_cast<std::size_t>(index(span_u - p + r, j))];
          const double b = nu(k, r);
          x += b * c[0];
          y += b * c[1];
          z += b * c[2];
        }
        row[static_cast<std::size_t>(s)] = {x, y, z};
      }
      for (int l = 0; k + l <= order && l < rows_v; ++l) {
        double x = 0.0, y = 0.0, z = 0.0;
        for (int s = 0; s <= q; ++s) {
          const double b = nv(l, s);
          const auto& c = row[static_cast<std::size_t>(s)];
          x += b * c[0];
          y += b * c[1];
          z += b * c[2];
        }
        skl[static_cast<std::size_t>(k) * size + static_cast<std::size_t>(l)] = {x, y, z};
      }
    }
    return;
  }

  // Derivatives of the homogeneous surface (w x, w y, w z, w), A3.6; for a
  // polynomial surface the fourth coordinate is unused. Basis derivatives
  // above the degree are zero (not stored in nu, nv).
  Table<Eigen::Vector4d> a(order);
  std::array<Eigen::Vector4d, max_degree + 1> row;
  for (int k = 0; k <= order; ++k) {
    for (int s = 0; s <= q; ++s) {
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      const int j = span_v - q + s;
      for (int r = 0; r <= p; ++r) {
        const int i = span_u - p + r;
        const Vec3& c = points_[static_cast<std::size_t>(index(i, j))];
        const double w = rational ? weights_[static_cast<std::size_t>(index(i, j))] : 1.0;
        const double b = k < nu.rows() ? nu(k, r) : 0.0;
        sum += b * Eigen::Vector4d(w * c[0], w * c[1], w * c[2], w);
      }
      row[static_cast<std::size_t>(s)] = sum;
    }
    for (int l = 0; k + l <= order; ++l) {
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      for (int s = 0; s <= q; ++s) sum += (l < nv.rows() ? nv(l, s) : 0.0) * row[static_cast<std::size_t>(s)];
      a(k, l) = sum;
    }
  }

  if (!rational) {
    // Weights are all 1 and their derivatives exactly 0: skip the quotient
    // rule, whose rounding would spoil exact polynomial results.
    for (int k = 0; k <= order; ++k) {
      for (int l = 0; k + l <= order; ++l)
        skl[static_cast<std::size_t>(k) * size + static_cast<std::size_t>(l)] = to_vec3(a(k, l).head<3>());
    }
    return;
  }
  // Quotient rule for S = A / w (A4.4).
  Table<Eigen::Vector3d> s(order);
  const double w00 = a(0, 0)[3];
  for (int k = 0; k <= order; ++k) {
    for (int l = 0; k + l <= order; ++l) {
      Eigen::Vector3d v3 = a(k, l).head<3>();
      for (int j = 1; j <= l; ++j) v3 -= binomial(l, j) * a(0, j)[3] * s(k, l - j);
      for (int i = 1; i <= k; ++i) {
        v3 -= binomial(k, i) * a(i, 0)[3] * s(k - i, l);
        Eigen::Vector3d v2 = Eigen::Vector3d::Zero();
        for (int j = 1; j <= l; ++j) v2 += binomial(l, j) * a(i, j)[3] * s(k - i, l - j);
        v3 -= binomial(k, i) * v2;
      }
      s(k, l) = v3 / w00;
      skl[static_cast<std::size_t>(k) * size + static_cast<std::size_t>(l)] = to_vec3(s(k, l));
    }
  }
}

std::optional<Vec3> BSplineSurface::try_normal(double u, double v) const {
  std::array<Vec3, 4> d;
  derivatives_into(u, v, 1, d.data());
  const Eigen::Vector3d pu = to_eigen(d[2]);
  const Eigen::Vector3d pv = to_eigen(d[1]);
  const Eigen::Vector3d n = pu.cross(pv);
  const double length = n.norm();
  if (degenerate(pu, pv, length)) return std::nullopt;
  return to_vec3(n / length);
}

Vec3 BSplineSurface::normal(double u, double v) const {
  const std::optional<Vec3> n = try_normal(u, v);
  if (!n) {
    throw Error(Status::invalid_argument,
                at_parameters(u, v) +
                    ": the tangent plane is degenerate (Pu and Pv are parallel or zero), so "
                    "the normal is undefined there");
  }
  return *n;
}

Curvature BSplineSurface::curvature(double u, double v) const {
  const SurfacePoint s = evaluate(u, v);
  const Eigen::Vector3d pu = to_eigen(s.du);
  const Eigen::Vector3d pv = to_eigen(s.dv);
  const Eigen::Vector3d cross = pu.cross(pv);
  const double length = cross.norm();
  if (degenerate(pu, pv, length)) {
    throw Error(Status::invalid_argument,
                at_parameters(u, v) +
                    ": the tangent plane is degenerate (Pu and Pv are parallel or zero), so "
                    "the curvature is undefined there");
  }
  const Eigen::Vector3d n = cross / length;
  const double e = pu.dot(pu);
  const double f = pu.dot(pv);
  const double g = pv.dot(pv);
  const double l = to_eigen(s.duu).dot(n);
  const double m = to_eigen(s.duv).dot(n);
  const double nn = to_eigen(s.dvv).dot(n);
  // EG - F^2 = |Pu x Pv|^2, the cancellation-free form.
  const double det = length * length;

  Curvature c;
  c.normal = to_vec3(n);
  c.gaussian = (l * nn - m * m) / det;
  c.mean = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  const double discriminant = std::sqrt(std::max(0.0, c.mean * c.mean - c.gaussian));
  c.k1 = c.mean + discriminant;
  c.k2 = c.mean - discriminant;

  // Principal directions: II w = k I w in (du, dv); the solver's eigenvectors
  // are I-orthonormal, so w0 Pu + w1 Pv is already a unit tangent. At an
  // umbilic any orthonormal pair is right.
  Eigen::Matrix2d first;
  first << e, f, f, g;
  Eigen::Matrix2d second;
  second << l, m, m, nn;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second, first);
  const Eigen::Vector2d w = solver.eigenvectors().col(1);  // eigenvalues ascend: k1 is last
  const Eigen::Vector3d d1 = (w(0) * pu + w(1) * pv).normalized();
  c.direction1 = to_vec3(d1);
  c.direction2 = to_vec3(n.cross(d1));
  return c;
}

namespace {

// The Gaussian curvature from one evaluation, nullopt on a degenerate tangent plane.
std::optional<double> gaussian_of(const SurfacePoint& s) {
  const Eigen::Vector3d pu = to_eigen(s.du);
  const Eigen::Vector3d pv = to_eigen(s.dv);
  const Eigen::Vector3d cross = pu.cross(pv);
  const double squared = cross.squaredNorm();
  // degenerate()'s test on the squares (both sides are >= 0).
  const double floor = 1e-12 * (pu.squaredNorm() + pv.squaredNorm());
  if (!(squared > floor * floor)) return std::nullopt;
  // curvature()'s K = (L N - M^2) / |Pu x Pv|^2 with the second
  // fundamental form taken on the unnormalised normal Pu x Pv, whose
  // length then divides out twice: the same value to rounding without the
  // square root and the normal's divisions (the report samples the whole
  // deformation area, and these were most of a sample's cost).
  const double l = to_eigen(s.duu).dot(cross);
  const double m = to_eigen(s.duv).dot(cross);
  const double nn = to_eigen(s.dvv).dot(cross);
  return (l * nn - m * m) / (squared * squared);
}

}  // namespace

std::optional<double> BSplineSurface::try_gaussian(double u, double v) const {
  return gaussian_of(evaluate(u, v));
}

BSplineSurface::Basis BSplineSurface::basis_u(double u) const {
  Basis b;
  basis_u(u, b);
  return b;
}

BSplineSurface::Basis BSplineSurface::basis_v(double v) const {
  Basis b;
  basis_v(v, b);
  return b;
}

void BSplineSurface::basis_u(double u, Basis& b, int hint) const {
  b.span = knots_u_.find_span(u, hint, "u");
  b.parameter = u;
  knots_u_.low_order_derivatives(b.span, u, 2, b.n);
}

void BSplineSurface::basis_v(double v, Basis& b, int hint) const {
  b.span = knots_v_.find_span(v, hint, "v");
  b.parameter = v;
  knots_v_.low_order_derivatives(b.span, v, 2, b.n);
}

SurfacePoint BSplineSurface::evaluate(const Basis& bu, const Basis& bv) const {
  std::array<Vec3, 9> d;
  sum_low_order(bu.span, bu.n, bv.span, bv.n, 2, d.data());
  return from_table(d);
}

std::optional<double> BSplineSurface::try_gaussian(const Basis& bu, const Basis& bv) const {
  return gaussian_of(evaluate(bu, bv));
}

Vec3 BSplineSurface::position(const Basis& bu, const Basis& bv) const {
  Vec3 p;
  sum_low_order(bu.span, bu.n, bv.span, bv.n, 0, &p);
  return p;
}

BSplineSurface::RowSums BSplineSurface::row_sums(const Basis& bu, int span_v) const {
  if (is_rational()) {
    throw Error(Status::invalid_argument,
                "row_sums: a rational surface has no polynomial row sums; use evaluate(bu, bv)");
  }
  const int q = degree_v();
  if (span_v < q || span_v >= count_v()) {
    throw Error(Status::out_of_range, "span_v: " + std::to_string(span_v) + " is not a knot span");
  }
  RowSums sums;
  sums.span_v = span_v;
  u_sums_2(points_.data() + index(bu.span - degree_u(), span_v - q), count_v(), degree_u(), q,
            bu.n, sums.row);
  return sums;
}

namespace {

void check_row_span(const BSplineSurface::RowSums& sums, const BSplineSurface::Basis& bv) {
  if (bv.span != sums.span_v) {
    throw Error(Status::invalid_argument, "bv: its knot span " + std::to_string(bv.span) +
                                              " is not the row sums' " +
                                              std::to_string(sums.span_v));
  }
}

}  // namespace

SurfacePoint BSplineSurface::evaluate(const RowSums& sums, const Basis& bv) const {
  check_row_span(sums, bv);
  std::array<Vec3, 9> d;
  std::fill(d.begin(), d.end(), Vec3{0.0, 0.0, 0.0});
  v_sums_2(sums.row, degree_v(), bv.n, d.data());
  return from_table(d);
}

std::optional<double> BSplineSurface::try_gaussian(const RowSums& sums, const Basis& bv) const {
  check_row_span(sums, bv);
  // K needs the derivatives only: the position's sum is skipped (it stays 0
  // and gaussian_of does not read it); the derivative sums are evaluate's.
  std::array<Vec3, 9> d;
  std::fill(d.begin(), d.end(), Vec3{0.0, 0.0, 0.0});
  v_sums_2_derivatives(sums.row, degree_v(), bv.n, d.data());
  return gaussian_of(from_table(d));
}


BasisWeights BSplineSurface::basis_weights(double u, double v) const {
  const int span_u = knots_u_.find_span(u, "u");
  const int span_v = knots_v_.find_span(v, "v");
  const int p = degree_u();
  const int q = degree_v();
  KnotVector::LowOrderBasis nu;
  KnotVector::LowOrderBasis nv;
  knots_u_.low_order_derivatives(span_u, u, 1, nu);
  knots_v_.low_order_derivatives(span_v, v, 1, nv);

  BasisWeights b;
  const std::size_t count = static_cast<std::size_t>((p + 1) * (q + 1));
  b.indices.reserve(count);
  b.alpha.reserve(count);
  b.beta.reserve(count);
  b.gamma.reserve(count);
  for (int r = 0; r <= p; ++r) {
    for (int s = 0; s <= q; ++s) {
      b.indices.push_back(index(span_u - p + r, span_v - q + s));
      const auto ru = static_cast<std::size_t>(r), sv = static_cast<std::size_t>(s);
      b.alpha.push_back(nu[0][ru] * nv[0][sv]);
      b.beta.push_back(nu[1][ru] * nv[0][sv]);
      b.gamma.push_back(nu[0][ru] * nv[1][sv]);
    }
  }
  if (!is_rational()) return b;

  // R_k = N_k w_k / W,  dR_k = (dN_k w_k - R_k dW) / W.
  double w = 0.0;
  double wu = 0.0;
  double wv = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double wk = weights_[static_cast<std::size_t>(b.indices[k])];
    w += b.alpha[k] * wk;
    wu += b.beta[k] * wk;
    wv += b.gamma[k] * wk;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const double wk = weights_[static_cast<std::size_t>(b.indices[k])];
    const double r = b.alpha[k] * wk / w;
    b.beta[k] = (b.beta[k] * wk - r * wu) / w;
    b.gamma[k] = (b.gamma[k] * wk - r * wv) / w;
    b.alpha[k] = r;
  }
  return b;
}

}  // namespace linea::bspline
