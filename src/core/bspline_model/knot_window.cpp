// Finding a control point by its knot window, the name that survives knot insertion.
#include "core/bspline_model/knot_window.h"

#include <algorithm>

namespace linea::bspline_model {

std::vector<double> knot_window(const bspline::KnotVector& knots, int i) {
  const auto first = knots.knots().begin() + i + 1;
  return std::vector<double>(first, first + knots.degree());
}

int point_with_window(const bspline::KnotVector& knots, const std::vector<double>& window) {
  const int p = knots.degree();
  if (window.size() != static_cast<std::size_t>(p)) return -1;
  const auto window_of = [&](int i) { return knots.knots().begin() + i + 1; };
  // The knots never decrease and no two windows are equal, so the windows
  // increase strictly (lexicographically) with i: a binary search finds it.
  int lo = 0, hi = knots.control_count();
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (std::lexicographical_compare(window_of(mid), window_of(mid) + p, window.begin(), window.end()))
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < knots.control_count() && std::equal(window.begin(), window.end(), window_of(lo))) return lo;
  return -1;
}

}  // namespace linea::bspline_model
