// A short character line lifted over test::bumpy_height, inside a circular limiting line: the model tests' line.
#pragma once

#include <cmath>
#include <vector>

#include "core/bspline_model/charline_params.h"

namespace linea::test {

// test::bumpy_height at any (x, y), between the grid's vertices too.
inline double bumpy_height_at(double x, double y) {
  return 0.3 * std::sin(1.3 * x + 0.7 * y) + 0.1 * x * y / 7.0 - 0.05 * y;
}

// A line from (cx - 1, cy - 0.5) to (cx + 1, cy + 0.5), `lift` above the
// bumpy grid, inside a circle of radius 2.5 drawn on it; a plain solve.
inline bspline_model::CharlineParams lifted_line(double cx, double cy, double lift) {
  bspline_model::CharlineParams p;
  p.targets.push_back({{{cx - 1.0, cy - 0.5, bumpy_height_at(cx - 1.0, cy - 0.5) + lift},
                        {cx + 1.0, cy + 0.5, bumpy_height_at(cx + 1.0, cy + 0.5) + lift}},
                       {}});
  std::vector<bspline_model::Vec3> circle;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * M_PI * k / 24, x = cx + 2.5 * std::cos(a), y = cy + 2.5 * std::sin(a);
    circle.push_back({x, y, bumpy_height_at(x, y)});
  }
  circle.push_back(circle.front());
  p.limiting.push_back(circle);
  p.target_points = 4;
  p.limiting_points = 12;
  p.max_steps = 0;
  return p;
}

}  // namespace linea::test
