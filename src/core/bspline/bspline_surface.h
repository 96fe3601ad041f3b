// BSplineSurface: a tensor-product (optionally rational) B-spline surface and its differential
// geometry.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/bspline/knot_vector.h"
#include "core/bspline/scratch_slot.h"
#include "core/subdiv/vec3.h"

namespace linea::bspline {

using Vec3 = subdiv::Vec3;

// P, its first and second partial derivatives at one (u, v).
struct SurfacePoint {
  Vec3 position{};
  Vec3 du{};   // Pu
  Vec3 dv{};   // Pv
  Vec3 duu{};  // Puu
  Vec3 duv{};  // Puv
  Vec3 dvv{};  // Pvv
};

// Curvature at one (u, v). Sign convention: normal curvatures are measured
// against the unit normal n = (Pu x Pv) / |Pu x Pv|, positive where the
// surface bends towards n. So a sphere whose parametrisation makes n point
// outwards has k1 = k2 = -1/R and H = -1/R; flipping u (or v) flips n and
// the sign of H and of k1, k2 (never of K).
struct Curvature {
  Vec3 normal{};          // n
  double gaussian = 0.0;  // K = k1 k2 = (LN - M^2) / (EG - F^2)
  double mean = 0.0;      // H = (k1 + k2) / 2
  double k1 = 0.0;        // the larger principal curvature
  double k2 = 0.0;        // the smaller principal curvature
  Vec3 direction1{};      // unit tangent direction of k1
  Vec3 direction2{};      // unit tangent direction of k2 (orthogonal to direction1)
};

// The control points that influence P(u, v) and how: for the
// (p + 1)(q + 1) basis functions that can be non-zero at (u, v) (some may be
// exactly 0 there, e.g. on a knot), the flat control-point index
// k = i * count_v + j and the coefficients with
//   P = sum alpha_k x_k,  Pu = sum beta_k x_k,  Pv = sum gamma_k x_k.
// The coefficients are R_k, dR_k/du, dR_k/dv with the rational basis
// R_k = N_i N_j w_k / sum(N N w): for a NURBS surface they are exact as long
// as the weights stay fixed, i.e. P is linear in the control points (what the
// Force Density Method needs); moving weights would need a relinearisation.
// sum alpha = 1 and sum beta = sum gamma = 0.
struct BasisWeights {
  std::vector<int> indices;
  std::vector<double> alpha;  // P
  std::vector<double> beta;   // Pu
  std::vector<double> gamma;  // Pv
};

// S(u, v) = sum_i sum_j R_ij(u, v) P_ij over clamped knot vectors U (degree
// p, count_u = |U| - p - 1 control points along u) and V (degree q). The
// control net is count_u x count_v points stored row-major: point (i, j),
// i along u, j along v, is control_points()[i * count_v + j]. Weights are
// optional: empty means polynomial (non-rational); otherwise one weight > 0
// per control point in the same order (NURBS). The parameter domain is
// [U.start, U.end] x [V.start, V.end].
class BSplineSurface {
 public:
  // Validates everything; errors are Error(Status::invalid_argument) naming
  // the parameter: "knots_u: ...", "knots_v: ...", "control_points: ...",
  // "weights: ...". Degrees are carried by the knot vectors (1..max_degree).
  BSplineSurface(KnotVector knots_u, KnotVector knots_v, std::vector<Vec3> control_points,
                 std::vector<double> weights = {});
  // The same from raw knots ("degree_u: ..." / "knots_u: ..." errors).
  BSplineSurface(int degree_u, int degree_v, std::vector<double> knots_u,
                 std::vector<double> knots_v, std::vector<Vec3> control_points,
                 std::vector<double> weights = {});
  // Clamped uniform knots on [0, 1] x [0, 1] for a count_u x count_v net.
  static BSplineSurface uniform(int degree_u, int degree_v, int count_u, int count_v,
                                std::vector<Vec3> control_points, std::vector<double> weights = {});

  int degree_u() const { return knots_u_.degree(); }
  int degree_v() const { return knots_v_.degree(); }
  const KnotVector& knots_u() const { return knots_u_; }
  const KnotVector& knots_v() const { return knots_v_; }
  int count_u() const { return knots_u_.control_count(); }
  int count_v() const { return knots_v_.control_count(); }
  int index(int i, int j) const { return i * count_v() + j; }
  const std::vector<Vec3>& control_points() const { return points_; }
  const Vec3& control_point(int i, int j) const { return points_[index(i, j)]; }
  bool is_rational() const { return !weights_.empty(); }
  // Empty for a polynomial surface.
  const std::vector<double>& weights() const { return weights_; }
  double weight(int i, int j) const { return weights_.empty() ? 1.0 : weights_[index(i, j)]; }
  double u_start() const { return knots_u_.start(); }
  double u_end() const { return knots_u_.end(); }
  double v_start() const { return knots_v_.start(); }
  double v_end() const { return knots_v_.end(); }

  // The same knots and weights with a new (validated) control net, e.g. the
  // result of a Force Density Method solve. It shares this surface's
  // scratch slot.
  BSplineSurface with_control_points(std::vector<Vec3> control_points) const;

  // Scratch memory for the solvers that deform this surface (the character
  // line's large buffers), kept between calls so that a repeated call
  // touches no fresh pages. keep_scratch() gives the surface a new empty
  // slot (a C API handle's surface has one); copies and with_control_points
  // share it, share_scratch_of() takes another surface's. No result depends
  // on the slot or its content. scratch_slot() is null without one.
  void keep_scratch();
  void share_scratch_of(const BSplineSurface& other) { scratch_ = other.scratch_; }
  ScratchSlot* scratch_slot() const { return scratch_.get(); }

  // Every evaluation checks (u, v): finite (else Error(invalid_argument)) and
  // inside the domain (else Error(out_of_range)), messages "u: ..."/"v: ...".
  // At an interior knot derivatives are taken from the right (at the domain
  // end from the left).
  Vec3 point(double u, double v) const;
  SurfacePoint evaluate(double u, double v) const;
  // skl[k][l] = d^(k+l) S / du^k dv^l for k + l <= order (entries with
  // k + l > order are zero); rational surfaces via the quotient rule (A4.4).
  std::vector<std::vector<Vec3>> derivatives(double u, double v, int order) const;

  // The unit normal (Pu x Pv) / |Pu x Pv|. Where the tangent plane is
  // degenerate (|Pu x Pv| <= 1e-12 (|Pu|^2 + |Pv|^2): a collapsed edge, a pole, a
  // cusp) normal() and curvature() throw Error(Status::invalid_argument)
  // "(u, v) = (..): the tangent plane is degenerate ..." rather than return
  // NaN or an arbitrary vector; try_normal() returns nullopt there instead.
  Vec3 normal(double u, double v) const;
  std::optional<Vec3> try_normal(double u, double v) const;
  // Gaussian, mean and principal curvatures and directions from the first
  // (E, F, G) and second (L, M, N) fundamental forms.
  Curvature curvature(double u, double v) const;
  // curvature(u, v).gaussian (to rounding) from one evaluation, or nullopt where
  // try_normal() is nullopt (a degenerate tangent plane): what a sampled
  // curvature range needs, without the principal directions.
  std::optional<double> try_gaussian(double u, double v) const;

  // The non-zero basis coefficients of P, Pu and Pv at (u, v) (see BasisWeights).
  BasisWeights basis_weights(double u, double v) const;

  // The basis functions and their first and second derivatives at one u (or
  // one v), for evaluations on a grid: the samples of a row share their u
  // basis, those of a column their v basis. Checks like evaluate().
  struct Basis {
    int span = 0;
    // The u (v) it was computed at: NaN in a Basis not computed yet.
    double parameter = std::numeric_limits<double>::quiet_NaN();
    KnotVector::LowOrderBasis n;
  };
  Basis basis_u(double u) const;
  Basis basis_v(double v) const;
  // The same into an existing Basis (no copy of the tables); `hint` is a
  // span to try first (KnotVector::find_span), e.g. that of a nearby point.
  void basis_u(double u, Basis& b, int hint = -1) const;
  void basis_v(double v, Basis& b, int hint = -1) const;
  // evaluate(u, v) and try_gaussian(u, v) from basis_u(u) and basis_v(v):
  // the same sums, so the same result bit for bit.
  SurfacePoint evaluate(const Basis& bu, const Basis& bv) const;
  std::optional<double> try_gaussian(const Basis& bu, const Basis& bv) const;
  // The position of evaluate(bu, bv) alone: the same sums, so the same bits
  // (and point(u, v)'s).
  Vec3 position(const Basis& bu, const Basis& bv) const;

  // On a polynomial surface the first half of evaluate(bu, bv): the sums
  // over u of the control columns of one v knot span, which every sample
  // of that u in that span shares (a grid row within a cell). evaluate(sums,
  // bv) with bv in span_v finishes them: the same sums as evaluate(bu, bv),
  // so the same result bit for bit. row_sums throws Error(invalid_argument)
  // on a rational surface, Error(out_of_range) "span_v: ..." for a span that
  // does not exist; evaluate throws Error(invalid_argument) "bv: ..." when
  // bv is in another span.
  struct RowSums {
    int span_v = -1;
    double row[3][max_degree + 1][3];
  };
  RowSums row_sums(const Basis& bu, int span_v) const;
  SurfacePoint evaluate(const RowSums& sums, const Basis& bv) const;
  std::optional<double> try_gaussian(const RowSums& sums, const Basis& bv) const;

 private:
  // derivatives() into skl[k * (order + 1) + l] (order + 1)^2 entries, the
  // intermediate tables on the stack up to order 2 (what point(), evaluate()
  // and normals need), so a sample costs no heap allocation.
  void derivatives_into(double u, double v, int order, Vec3* skl) const;
  // The sums of derivatives_into for order <= 2 from the low-order bases of
  // (u, v): on a polynomial surface one pass over the (p + 1)(q + 1) control
  // points for all orders at once.
  void sum_low_order(int span_u, const KnotVector::LowOrderBasis& nu, int span_v,
                     const KnotVector::LowOrderBasis& nv, int order, Vec3* skl) const;
  // The sums of derivatives_into from the general basis tables of (u, v):
  // any order, and the homogeneous sums and quotient rule of a rational
  // surface.
  void sum_derivatives(int span_u, const KnotVector::BasisTable& nu, int span_v,
                       const KnotVector::BasisTable& nv, int order, Vec3* skl) const;

  KnotVector knots_u_;
  KnotVector knots_v_;
  std::vector<Vec3> points_;
  std::vector<double> weights_;
  std::shared_ptr<ScratchSlot> scratch_;
};

}  // namespace linea::bspline
