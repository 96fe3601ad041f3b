// Colours for scalar fields: a symmetric blue-green-red map centred on zero, and isophote stripes.
#include "core/render/colour_map.h"

#include <algorithm>
#include <cmath>

namespace linea::render {

Colour diverging_colour(double value, double range) {
  const double t = std::clamp(value / range, -1.0, 1.0);
  if (t < 0.0) return {0.0, 1.0 + t, -t};
  return {t, 1.0 - t, 0.0};
}

double symmetric_range(const std::vector<double>& field) {
  double range = 0.0;
  for (double v : field) range = std::max(range, std::abs(v));
  return range > 0.0 ? range : 1.0;
}

Colour stripe_colour(double value, double period) {
  const double band = std::floor(value / period);
  const bool even = std::fmod(std::abs(band), 2.0) == 0.0;
  return even ? Colour{1.0, 1.0, 1.0} : Colour{0.0, 0.0, 0.0};
}

}  // namespace linea::render
