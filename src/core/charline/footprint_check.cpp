// Checking a recorded character-line solve's footprint against another B-spline surface.
#include "core/charline/footprint_check.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/curves/vec3_ops.h"

namespace linea::charline {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_bits(const bspline::Vec3& a, const bspline::Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof a) == 0;
}

bool same_frame(const bspline::BSplineSurface& a, const bspline::BSplineSurface& b) {
  return a.degree_u() == b.degree_u() && a.degree_v() == b.degree_v() &&
         a.count_u() == b.count_u() && a.count_v() == b.count_v() &&
         same_bits(a.knots_u().knots(), b.knots_u().knots()) &&
         same_bits(a.knots_v().knots(), b.knots_v().knots()) && same_bits(a.weights(), b.weights());
}

// The per-axis least and greatest coordinates: every diagonal the solve
// takes is a function of these values (a signed zero cancels in the
// difference), so equal values give the same diagonal bit for bit.
void bounds(const std::vector<bspline::Vec3>& points, bspline::Vec3& low, bspline::Vec3& high) {
  low = high = points.front();
  for (const bspline::Vec3& p : points) {
    for (int c = 0; c < 3; ++c) {
      low[c] = std::min(low[c], p[c]);
      high[c] = std::max(high[c], p[c]);
    }
  }
}

// Whether control point (i, j) can influence the cell of any noted span:
// span_u in i..i + p and span_v in j..j + q.
bool touches_cell(const SolveFootprint& f, int i, int j) {
  for (int su = std::max(i, f.degree_u); su <= std::min(i + f.degree_u, f.count_u - 1); ++su)
    for (int sv = std::max(j, f.degree_v); sv <= std::min(j + f.degree_v, f.count_v - 1); ++sv)
      if (f.cell(su, sv)) return true;
  return false;
}

// Whether (u, v) lies in the closed basis support of control point (i, j).
bool in_support(const bspline::BSplineSurface& s, int i, int j, double u, double v) {
  const auto& ku = s.knots_u();
  const auto& kv = s.knots_v();
  return ku[static_cast<std::size_t>(i)] <= u &&
         u <= ku[static_cast<std::size_t>(i + s.degree_u() + 1)] &&
         kv[static_cast<std::size_t>(j)] <= v &&
         v <= kv[static_cast<std::size_t>(j + s.degree_v() + 1)];
}

// As ProjectionSeeds::project measures it.
double squared_distance(const bspline::Vec3& a, const bspline::Vec3& b) {
  const bspline::Vec3 r = curves::sub(a, b);
  return curves::dot(r, r);
}

}  // namespace

bool footprint_holds(const SolveFootprint& footprint, const bspline::BSplineSurface& before,
                     const bspline::BSplineSurface& now) {
  if (!same_frame(before, now)) return false;
  const std::vector<bspline::Vec3>& old_points = before.control_points();
  const std::vector<bspline::Vec3>& new_points = now.control_points();
  std::vector<int> dirty;
  for (std::size_t k = 0; k < old_points.size(); ++k)
    if (!same_bits(old_points[k], new_points[k])) dirty.push_back(static_cast<int>(k));
  if (dirty.empty()) return true;
  if (!footprint.complete || footprint.count_u != now.count_u() ||
      footprint.count_v != now.count_v())
    return false;
  bspline::Vec3 old_low{}, old_high{}, new_low{}, new_high{};
  bounds(old_points, old_low, old_high);
  bounds(new_points, new_low, new_high);
  if (!(old_low == new_low && old_high == new_high)) return false;
  const int count_v = now.count_v();
  for (int k : dirty) {
    if (footprint.reads_node(k)) return false;
    if (touches_cell(footprint, k / count_v, k % count_v)) return false;
  }
  // The seeds whose point may have changed: those in a dirty point's support.
  for (const std::array<double, 2>& seed : footprint.seeds) {
    const bool reached = std::any_of(dirty.begin(), dirty.end(), [&](int k) {
      return in_support(now, k / count_v, k % count_v, seed[0], seed[1]);
    });
    if (!reached) continue;
    const bspline::Vec3 was = before.point(seed[0], seed[1]);
    const bspline::Vec3 is = now.point(seed[0], seed[1]);
    if (same_bits(was, is)) continue;
    for (const SeedSearch& search : footprint.searches) {
      // The search kept the first seed at its least distance: a changed
      // seed that was it, or that comes as near, could change the answer.
      if (search.u == seed[0] && search.v == seed[1]) return false;
      if (!(squared_distance(is, search.query) > search.best)) return false;
    }
  }
  return true;
}

}  // namespace linea::charline
