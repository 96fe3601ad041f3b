// A small B-spline plate and cheap character lines made through the C API, for the B-spline feature-model tests.
#pragma once

#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace linea::test {

constexpr int32_t model_net = 10;

// A flat cubic plate over [0, 1]^2 whose control points sit at the Greville
// abscissae, so that S(u, v) = (u, v, 0).
inline linea_bspline model_plate() {
  std::vector<double> knots(static_cast<std::size_t>(model_net + 4));
  for (int k = 0; k < model_net + 4; ++k)
    knots[static_cast<std::size_t>(k)] = std::min(1.0, std::max(0.0, (k - 3) / double(model_net - 3)));
  std::vector<double> greville(static_cast<std::size_t>(model_net)), points;
  for (int i = 0; i < model_net; ++i)
    greville[static_cast<std::size_t>(i)] =
        (knots[static_cast<std::size_t>(i + 1)] + knots[static_cast<std::size_t>(i + 2)] +
         knots[static_cast<std::size_t>(i + 3)]) / 3.0;
  for (int i = 0; i < model_net; ++i)
    for (int j = 0; j < model_net; ++j)
      points.insert(points.end(), {greville[static_cast<std::size_t>(i)], greville[static_cast<std::size_t>(j)], 0.0});
  linea_bspline s = nullptr;
  EXPECT_EQ(linea_bspline_create(3, 3, model_net, model_net, nullptr, 0, nullptr, 0, points.data(), nullptr, &s),
            LINEA_OK)
      << linea_last_error_message();
  return s;
}

// A short lifted line inside a circle of radius `radius` about (cx, cy):
// the arrays live in the struct, `params` points into them.
struct Ridge {
  std::vector<double> target, limiting;
  linea_charline_params params;
  explicit Ridge(double lift, double cx = 0.5, double cy = 0.5, double radius = 0.3, double half = 0.1) {
    target = {cx - half, cy, lift, cx + half, cy, lift};
    for (int k = 0; k <= 16; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * (k % 16) / 16.0;
      limiting.insert(limiting.end(), {cx + radius * std::cos(a), cy + radius * std::sin(a), 0.0});
    }
    linea_charline_params_init(&params);
    params.target = target.data();
    params.target_count = 2;
    params.limiting = limiting.data();
    params.limiting_count = limiting.size() / 3;
    params.target_points = 4;
    params.limiting_points = 12;
    params.adaptive_epsilon = 0.0;
    params.knots_auto = 0;
  }
  Ridge(const Ridge&) = delete;
  Ridge& operator=(const Ridge&) = delete;
};

// The control net as exact doubles, counts first.
inline std::vector<double> net_of(linea_bspline s) {
  int32_t du = 0, dv = 0, nu = 0, nv = 0;
  EXPECT_EQ(linea_bspline_get_counts(s, &du, &dv, &nu, &nv), LINEA_OK);
  std::vector<double> out(3 * static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv));
  EXPECT_EQ(linea_bspline_control_points(s, out.data(), out.size() / 3), LINEA_OK);
  out.insert(out.begin(), {double(nu), double(nv)});
  return out;
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace linea::test
