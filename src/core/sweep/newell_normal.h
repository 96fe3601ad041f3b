// Newell's normal of a polygon: the sweep's test of whether a face keeps its orientation.
#pragma once

#include <cstddef>
#include <vector>

#include "core/curves/vec3_ops.h"

namespace linea::sweep {

// The area vector of the polygon whose k-th corner of `count` is `corner(k)`
// (twice its area long, along its normal for a counter-clockwise loop);
// exact for planar polygons, a best fit for bent ones.
template <typename Corner>
curves::Vec3 newell_normal(std::size_t count, const Corner& corner) {
  curves::Vec3 n{0, 0, 0};
  for (std::size_t k = 0; k < count; ++k) {
    const curves::Vec3& a = corner(k);
    const curves::Vec3& b = corner((k + 1) % count);
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

inline curves::Vec3 newell_normal(const std::vector<curves::Vec3>& points) {
  return newell_normal(points.size(), [&](std::size_t k) -> const curves::Vec3& { return points[k]; });
}

}  // namespace linea::sweep
