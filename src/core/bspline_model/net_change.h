// What one history entry changed in a B-spline surface, kept so that undoing it costs the size of the change.
#pragma once

#include <memory>
#include <vector>

#include "core/bspline/bspline_surface.h"

namespace linea::bspline_model {

// Either the control points an entry moved (their indices and old
// positions: O(points moved)), or, when the entry inserted knots and so grew
// the net, the whole surface before it (the old knots and net).
struct NetChange {
  std::vector<int> indices;             // flat control-point indices, ascending
  std::vector<bspline::Vec3> before;    // their positions before the entry
  std::shared_ptr<const bspline::BSplineSurface> before_net;  // set when the net was replaced

  bool empty() const { return indices.empty() && !before_net; }
  // The change that turns `before` into `after`.
  static NetChange between(const bspline::BSplineSurface& before, const bspline::BSplineSurface& after);
  // Turns the surface after the entry back into the one before it, bit for bit.
  void revert(bspline::BSplineSurface& surface) const;
};

}  // namespace linea::bspline_model
