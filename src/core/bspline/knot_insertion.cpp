// Boehm's knot insertion (The NURBS Book A5.1) on every row or column of a surface's control net.
#include "core/bspline/knot_insertion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "core/bspline/messages.h"
#include "core/error.h"

namespace linea::bspline {

using detail::format_number;
using detail::throw_invalid;

namespace {

using Homogeneous = std::vector<Eigen::Vector4d>;

// Checks that `knot` may be inserted `times` times: finite, strictly inside
// the domain, final multiplicity at most the degree.
void check_insertion(const KnotVector& knots, double knot, int times, const std::string& name) {
  detail::check_parameter(name, knot, knots.start(), knots.end());
  if (knot == knots.start() || knot == knots.end()) {
    throw Error(Status::out_of_range,
                name + ": " + format_number(knot) +
                    " is an end of the domain, which is already clamped; only knots strictly "
                    "inside (" +
                    format_number(knots.start()) + ", " + format_number(knots.end()) +
                    ") can be inserted");
  }
  const int existing = knots.multiplicity(knot);
  if (existing + times > knots.degree()) {
    throw_invalid(name, format_number(knot) + " already has multiplicity " +
                            std::to_string(existing) + "; inserting it " + std::to_string(times) +
                            " more time" + (times == 1 ? "" : "s") + " would exceed the degree " +
                            std::to_string(knots.degree()));
  }
}

// One curve of the net: `points` (n + 1 homogeneous points) over `knots`;
// returns the n + 1 + times points after inserting `knot` `times` times.
Homogeneous insert_into_curve(const KnotVector& knots, const Homogeneous& points, double knot,
                              int times) {
  const int p = knots.degree();
  const int n = static_cast<int>(points.size()) - 1;
  const int k = knots.find_span(knot, "knot");
  const int s = knots.multiplicity(knot);
  const int r = times;
  Homogeneous q(points.size() + static_cast<std::size_t>(r));
  for (int i = 0; i <= k - p; ++i) q[i] = points[i];
  for (int i = k - s; i <= n; ++i) q[i + r] = points[i];
  Homogeneous work(static_cast<std::size_t>(p - s + 1));
  for (int i = 0; i <= p - s; ++i) work[i] = points[k - p + i];
  int l = 0;
  for (int j = 1; j <= r; ++j) {
    l = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (knot - knots[l + i]) / (knots[i + k + 1] - knots[l + i]);
      work[i] = alpha * work[i + 1] + (1.0 - alpha) * work[i];
    }
    q[l] = work[0];
    q[k + r - j - s] = work[p - j - s];
  }
  for (int i = l + 1; i < k - s; ++i) q[i] = work[i - l];
  return q;
}

std::vector<double> inserted_knots(const KnotVector& knots, double knot, int times) {
  std::vector<double> result = knots.knots();
  const auto at = std::upper_bound(result.begin(), result.end(), knot);
  result.insert(at, static_cast<std::size_t>(times), knot);
  return result;
}

BSplineSurface insert_unchecked(const BSplineSurface& surface, Direction direction, double knot,
                                int times) {
  const bool along_u = direction == Direction::u;
  const KnotVector& knots = along_u ? surface.knots_u() : surface.knots_v();
  const int nu = surface.count_u();
  const int nv = surface.count_v();
  const int curves = along_u ? nv : nu;
  const int length = along_u ? nu : nv;
  const int new_nu = along_u ? nu + times : nu;
  const int new_nv = along_u ? nv : nv + times;
  const bool rational = surface.is_rational();

  std::vector<Vec3> points(static_cast<std::size_t>(new_nu) * static_cast<std::size_t>(new_nv));
  std::vector<double> weights(rational ? points.size() : 0);
  Homogeneous curve(static_cast<std::size_t>(length));
  for (int c = 0; c < curves; ++c) {
    for (int t = 0; t < length; ++t) {
      const int i = along_u ? t : c;
      const int j = along_u ? c : t;
      const Vec3& x = surface.control_point(i, j);
      const double w = surface.weight(i, j);
      // Polynomial nets skip the weight entirely (it would stay 1 only up to rounding).
      curve[t] = rational ? Eigen::Vector4d(w * x[0], w * x[1], w * x[2], w)
                          : Eigen::Vector4d(x[0], x[1], x[2], 1.0);
    }
    const Homogeneous refined = insert_into_curve(knots, curve, knot, times);
    for (int t = 0; t < static_cast<int>(refined.size()); ++t) {
      const int i = along_u ? t : c;
      const int j = along_u ? c : t;
      const std::size_t at = static_cast<std::size_t>(i) * static_cast<std::size_t>(new_nv) +
                             static_cast<std::size_t>(j);
      const Eigen::Vector4d& h = refined[t];
      if (rational) {
        points[at] = {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
        weights[at] = h[3];
      } else {
        points[at] = {h[0], h[1], h[2]};
      }
    }
  }
  KnotVector new_knots(knots.degree(), inserted_knots(knots, knot, times),
                       along_u ? "knots_u" : "knots_v");
  if (along_u) {
    return BSplineSurface(std::move(new_knots), surface.knots_v(), std::move(points),
                          std::move(weights));
  }
  return BSplineSurface(surface.knots_u(), std::move(new_knots), std::move(points),
                        std::move(weights));
}

}  // namespace

BSplineSurface insert_knot(const BSplineSurface& surface, Direction direction, double knot,
                           int times) {
  if (times < 1) throw_invalid("times", std::to_string(times) + " is not >= 1");
  const KnotVector& knots = direction == Direction::u ? surface.knots_u() : surface.knots_v();
  check_insertion(knots, knot, times, "knot");
  return insert_unchecked(surface, direction, knot, times);
}

BSplineSurface refine_knots(const BSplineSurface& surface, Direction direction,
                            std::vector<double> knots) {
  const KnotVector& existing = direction == Direction::u ? surface.knots_u() : surface.knots_v();
  // Check every entry, with the multiplicity the whole list will give it,
  // before changing anything.
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const int times = static_cast<int>(std::count(knots.begin(), knots.end(), knots[i]));
    check_insertion(existing, knots[i], times, "knots[" + std::to_string(i) + "]");
  }
  std::sort(knots.begin(), knots.end());
  BSplineSurface result = surface;
  for (std::size_t i = 0; i < knots.size();) {
    std::size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    result = insert_unchecked(result, direction, knots[i], static_cast<int>(j - i));
    i = j;
  }
  return result;
}

}  // namespace linea::bspline
