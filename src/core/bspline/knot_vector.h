// Clamped knot vectors: validation, span search and B-spline basis functions with their
// derivatives.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace linea::bspline {

// Degrees above this are rejected: the basis is numerically fine up to much
// higher, but nothing in styling needs it and the limit keeps inputs sane.
inline constexpr int max_degree = 9;

// A clamped (open) knot vector U = {u_0, ..., u_m} of degree p for
// n + 1 = m - p control points: non-decreasing, finite, the first and the last
// p + 1 knots equal (so the curve interpolates its end control points) and
// interior knots repeated at most p times (so the spline stays C^0). The
// parameter domain is [u_p, u_{n+1}] = [u_0, u_m]. Algorithms follow Piegl and
// Tiller, The NURBS Book, A2.1 to A2.3, except that their divisions by knot
// differences are multiplications by reciprocals kept for every span.
class KnotVector {
 public:
  // Validates `knots`; errors are Error(Status::invalid_argument) with
  // messages "NAME: ..." that name the offending knot by its index.
  KnotVector(int degree, std::vector<double> knots, const std::string& name = "knots");

  // Clamped uniform knots on [start, end] for `control_count` >= degree + 1
  // control points (interior knots equally spaced).
  static KnotVector clamped_uniform(int degree, int control_count, double start = 0.0,
                                    double end = 1.0, const std::string& name = "knots");

  int degree() const { return degree_; }
  const std::vector<double>& knots() const { return knots_; }
  std::size_t size() const { return knots_.size(); }
  double operator[](std::size_t i) const { return knots_[i]; }
  // n + 1 = m - p: the number of basis functions (control points).
  int control_count() const { return static_cast<int>(knots_.size()) - degree_ - 1; }
  double start() const { return knots_.front(); }
  double end() const { return knots_.back(); }
  // How many knots equal `t` exactly.
  int multiplicity(double t) const;

  // The span s with u_s <= t < u_{s+1} and p <= s <= n; at t = end the last
  // non-empty span (so the end is evaluated from the left). Throws
  // Error(invalid_argument) for a non-finite t and Error(out_of_range) outside
  // [start, end], naming the parameter as `parameter`.
  int find_span(double t, const std::string& parameter) const;
  // The same; the name is only made into a string for the error (surface
  // evaluation finds two spans per sample).
  int find_span(double t, const char* parameter = "t") const;
  // The same, trying span `hint` first (e.g. the span of a nearby t found
  // before): one comparison pair instead of a search when t is still in it.
  int find_span(double t, int hint, const char* parameter) const;

  // N_{s-p,p}(t), ..., N_{s,p}(t): the p + 1 basis functions that can be
  // non-zero on span s (A2.2). They are >= 0 and sum to 1.
  std::vector<double> basis_functions(int span, double t) const;

  // Row k (0..order) holds the k-th derivatives of N_{s-p,p}, ..., N_{s,p}
  // at t (A2.3); rows beyond the degree are zero.
  Eigen::MatrixXd basis_function_derivatives(int span, double t, int order) const;

  // The same without touching the heap (surface evaluation runs it for every
  // sample): rows 0..min(order, degree), p + 1 columns; derivatives of a
  // higher order are zero and not stored.
  using BasisTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   max_degree + 1, max_degree + 1>;
  void basis_function_derivatives(int span, double t, int order, BasisTable& ders) const;

  // Rows 0..2 of that table (the functions, their first and second
  // derivatives), p + 1 columns used; rows min(order, degree) + 1 .. order
  // are zero, rows above order are not touched.
  using LowOrderBasis = std::array<std::array<double, max_degree + 1>, 3>;
  // What surface evaluation needs (P, its first and second derivatives)
  // without A2.3's general loops: the triangle of A2.2 and, for orders 1 and
  // 2, A2.3's formulas written out, the same arithmetic in the same order, so
  // the same values bit for bit. `order` is 0, 1 or 2.
  void low_order_derivatives(int span, double t, int order, LowOrderBasis& ders) const;

  // The knot-difference reciprocals of `span` (p <= span <= n) that the
  // basis algorithms multiply by (detail::level_offset gives each level's).
  const double* reciprocals(int span) const;

 private:
  int degree_;
  std::vector<double> knots_;
  std::vector<double> reciprocals_;  // level_offset(p + 1) per span p..n
};

}  // namespace linea::bspline
