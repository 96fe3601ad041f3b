// Knot vector validation and the basis-function algorithms of The NURBS Book (A2.1-A2.3).
#include "core/bspline/knot_vector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/bspline/evaluation_kernels.h"
#include "core/bspline/messages.h"
#include "core/error.h"

namespace linea::bspline {

using detail::format_number;
using detail::throw_invalid;

namespace {

void validate(int degree, const std::vector<double>& knots, const std::string& name) {
  if (degree < 1 || degree > max_degree) {
    throw_invalid(
        name, "degree " + std::to_string(degree) + " is not in 1.." + std::to_string(max_degree));
  }
  const std::size_t order = static_cast<std::size_t>(degree) + 1;
  if (knots.size() < 2 * order) {
    throw_invalid(name, std::to_string(knots.size()) +
                            " knots cannot make a clamped knot vector of degree " +
                            std::to_string(degree) + " (it needs at least " +
                            std::to_string(2 * order) + ")");
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      throw_invalid(name, "knot " + std::to_string(i) + " is " + format_number(knots[i]) +
                              ", not a finite number");
    }
    if (i > 0 && knots[i] < knots[i - 1]) {
      throw_invalid(name, "knot " + std::to_string(i) + " (" + format_number(knots[i]) +
                              ") is smaller than knot " + std::to_string(i - 1) + " (" +
                              format_number(knots[i - 1]) + "); knots must be non-decreasing");
    }
  }
  // Walk the runs of equal knots: the first and last must be exactly p + 1
  // long (clamped), interior ones at most p (a longer run would split the
  // surface into disconnected pieces).
  std::size_t run_start = 0;
  while (run_start < knots.size()) {
    std::size_t run_end = run_start;
    while (run_end + 1 < knots.size() && knots[run_end + 1] == knots[run_start]) ++run_end;
    const std::size_t run = run_end - run_start + 1;
    const bool first = run_start == 0;
    const bool last = run_end + 1 == knots.size();
    const std::string where = "knot " + std::to_string(run_start) + " (" +
                              format_number(knots[run_start]) + ") is repeated " +
                              std::to_string(run) + " time" + (run == 1 ? "" : "s");
    if (first && last) {
      throw_invalid(name, "all knots are equal (" + format_number(knots[0]) +
                              "): the parameter domain is empty");
    }
    if ((first || last) && run != order) {
      throw_invalid(name, where + "; a clamped knot vector repeats its " +
                              (first ? "first" : "last") +
                              " knot exactly degree + 1 = " + std::to_string(order) + " times");
    }
    if (!first && !last && run > order - 1) {
      throw_invalid(name, where + "; interior knots may repeat at most degree = " +
                              std::to_string(degree) + " times");
    }
    run_start = run_end + 1;
  }
}

}  // namespace

KnotVector::KnotVector(int degree, std::vector<double> knots, const std::string& name)
    : degree_(degree), knots_(std::move(knots)) {
  validate(degree_, knots_, name);
  // Every span's reciprocals, level by level (detail::level_offset). An
  // empty span (a repeated knot) is never evaluated; its entries may be
  // infinite.
  const int p = degree_;
  const std::size_t per_span = static_cast<std::size_t>(detail::level_offset(p + 1));
  reciprocals_.resize(static_cast<std::size_t>(control_count() - p) * per_span);
  for (int span = p; span < control_count(); ++span) {
    double* out = reciprocals_.data() + static_cast<std::size_t>(span - p) * per_span;
    for (int j = 1; j <= p; ++j) {
      for (int r = 0; r < j; ++r) {
        const auto high = static_cast<std::size_t>(span + r + 1);
        const auto low = static_cast<std::size_t>(span + 1 - j + r);
        out[detail::level_offset(j) + r] = 1.0 / (knots_[high] - knots_[low]);
      }
    }
  }
}

const double* KnotVector::reciprocals(int span) const {
  return reciprocals_.data() +
         static_cast<std::size_t>(span - degree_) * static_cast<std::size_t>(detail::level_offset(degree_ + 1));
}

KnotVector KnotVector::clamped_uniform(int degree, int control_count, double start, double end,
                                       const std::string& name) {
  if (degree < 1 || degree > max_degree) {
    throw_invalid(
        name, "degree " + std::to_string(degree) + " is not in 1.." + std::to_string(max_degree));
  }
  if (control_count < degree + 1) {
    throw_invalid(name, std::to_string(control_count) + " control points are too few for degree " +
                            std::to_string(degree) + " (it needs at least " +
                            std::to_string(degree + 1) + ")");
  }
  if (!std::isfinite(start) || !std::isfinite(end) || !(start < end)) {
    throw_invalid(name, "the domain [" + format_number(start) + ", " + format_number(end) +
                            "] is not a finite, non-empty interval");
  }
  const int spans = control_count - degree;
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(control_count + degree + 1));
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), start);
  for (int i = 1; i < spans; ++i) {
    // Computed from the index (not accumulated) so the knots are as exact as can be.
    knots.push_back(start + (end - start) * (static_cast<double>(i) / spans));
  }
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), end);
  return KnotVector(degree, std::move(knots), name);
}

int KnotVector::multiplicity(double t) const {
  const auto range = std::equal_range(knots_.begin(), knots_.end(), t);
  return static_cast<int>(range.second - range.first);
}

int KnotVector::find_span(double t, const std::string& parameter) const {
  detail::check_parameter(parameter, t, start(), end());
  return find_span(t, "t");
}

int KnotVector::find_span(double t, const char* parameter) const {
  if (!(std::isfinite(t) && t >= start() && t <= end()))
    detail::check_parameter(parameter, t, start(), end());  // throws
  const int n = control_count() - 1;
  if (t >= knots_[static_cast<std::size_t>(n + 1)]) return n;
  // The last index s in [p, n] with u_s <= t (upper_bound finds the first knot > t).
  const auto first = knots_.begin() + degree_;
  const auto last = knots_.begin() + n + 1;
  return static_cast<int>(std::upper_bound(first, last, t) - knots_.begin()) - 1;
}

int KnotVector::find_span(double t, int hint, const char* parameter) const {
  // u_hint <= t < u_{hint+1} names one non-empty span, the one the search
  // returns (t at the end, or NaN, fails the test and takes the search).
  if (hint >= degree_ && hint < control_count()) {
    const auto s = static_cast<std::size_t>(hint);
    if (knots_[s] <= t && t < knots_[s + 1]) return hint;
  }
  return find_span(t, parameter);
}

std::vector<double> KnotVector::basis_functions(int span, double t) const {
  const int p = degree_;
  std::vector<double> n(static_cast<std::size_t>(p + 1), 0.0);
  detail::basis_functions_in_place<0>(knots_.data(), reciprocals(span), span, p, t, n.data());
  return n;
}

Eigen::MatrixXd KnotVector::basis_function_derivatives(int span, double t, int order) const {
  BasisTable table;
  basis_function_derivatives(span, t, order, table);
  Eigen::MatrixXd ders = Eigen::MatrixXd::Zero(order + 1, degree_ + 1);
  ders.topRows(table.rows()) = table;
  return ders;
}

void KnotVector::basis_function_derivatives(int span, double t, int order, BasisTable& ders) const {
  const int p = degree_;
  const int top = std::min(order, p);
  ders.setZero(top + 1, p + 1);
  if (top == 0) {
    // The functions alone (A2.2, in place): the same arithmetic as the
    // triangle below, without the table the derivatives need.
    std::array<double, max_degree + 1> n{};
    detail::basis_functions_in_place<0>(knots_.data(), reciprocals(span), span, p, t, n.data());
    for (int j = 0; j <= p; ++j) ders(0, j) = n[j];
    return;
  }
  constexpr int size = max_degree + 1;
  double ndu[size][size];
  const double* rec = reciprocals(span);
  detail::basis_triangle<0>(knots_.data(), rec, span, p, t, ndu);
  for (int j = 0; j <= p; ++j) ders(0, j) = ndu[j][p];

  double a[2][size];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= top; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] * rec[detail::level_offset(pk + 1) + rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) * rec[detail::level_offset(pk + 1) + rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] * rec[detail::level_offset(pk + 1) + r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= top; ++k) {
    ders.row(k) *= factor;
    factor *= p - k;
  }
}

void KnotVector::low_order_derivatives(int span, double t, int order, LowOrderBasis& ders) const {
  // The common degrees through kernels with the degree fixed (unrolled),
  // the others through the same code with the degree a variable: the same
  // values either way.
  detail::with_degree(degree_, [&](auto fixed) {
    detail::low_order_basis<decltype(fixed)::value>(knots_.data(), reciprocals(span), span, degree_,
                                                    t, order, ders);
  });
}

}  // namespace linea::bspline
