// Recording and reverting the control points (or the net) one history entry changed.
#include "core/bspline_model/net_change.h"

#include <cstring>

namespace linea::bspline_model {
namespace {

bool same_bits(const bspline::Vec3& a, const bspline::Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof(a)) == 0;
}

bool same_frame(const bspline::BSplineSurface& a, const bspline::BSplineSurface& b) {
  return a.degree_u() == b.degree_u() && a.degree_v() == b.degree_v() &&
         a.knots_u().knots() == b.knots_u().knots() && a.knots_v().knots() == b.knots_v().knots() &&
         a.weights() == b.weights();
}

}  // namespace

NetChange NetChange::between(const bspline::BSplineSurface& before, const bspline::BSplineSurface& after) {
  NetChange change;
  if (!same_frame(before, after)) {
    change.before_net = std::make_shared<const bspline::BSplineSurface>(before);
    return change;
  }
  const auto& old_points = before.control_points();
  const auto& new_points = after.control_points();
  for (std::size_t k = 0; k < old_points.size(); ++k) {
    if (same_bits(old_points[k], new_points[k])) continue;
    change.indices.push_back(static_cast<int>(k));
    change.before.push_back(old_points[k]);
  }
  return change;
}

void NetChange::revert(bspline::BSplineSurface& surface) const {
  if (before_net) {
    surface = *before_net;
    return;
  }
  if (indices.empty()) return;
  std::vector<bspline::Vec3> points = surface.control_points();
  for (std::size_t k = 0; k < indices.size(); ++k) points[static_cast<std::size_t>(indices[k])] = before[k];
  surface = surface.with_control_points(std::move(points));
}

}  // namespace linea::bspline_model
