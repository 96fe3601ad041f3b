// A flat grid and cheap character lines on it made through the C API, for the surface history tests.
#pragma once

#include <linea/linea.h>

#include <cmath>
#include <vector>

namespace linea::test {

// A slanted line lifted by `lift` (its far end twice as high) inside a
// closed circle of radius `radius` about (cx, cy, z) on a 12 x 12 grid of
// unit squares; the arrays live in the struct, `params` points into them.
struct SubdivRidge {
  std::vector<double> target, limiting;
  linea_charline_params params;
  explicit SubdivRidge(double lift, double cx = 6.0, double cy = 6.0, double radius = 4.0, double z = 0.0) {
    target = {cx - 2.0, cy - 1.0, z + lift, cx + 2.0, cy + 1.0, z + 2.0 * lift};
    constexpr int n = 48;
    for (int k = 0; k <= n; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * (k % n) / n;
      limiting.insert(limiting.end(), {cx + radius * std::cos(a), cy + radius * std::sin(a), z});
    }
    linea_charline_params_init(&params);
    params.target = target.data();
    params.target_count = 2;
    params.limiting = limiting.data();
    params.limiting_count = limiting.size() / 3;
    params.max_steps = 0;  // one solve
  }
  SubdivRidge(const SubdivRidge&) = delete;
  SubdivRidge& operator=(const SubdivRidge&) = delete;
};

}  // namespace linea::test
