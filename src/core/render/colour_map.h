// Colours for scalar fields: a symmetric blue-green-red map centred on zero, and isophote stripes.
#pragma once

#include <array>
#include <vector>

namespace linea::render {

using Colour = std::array<double, 3>;  // linear RGB in [0, 1]

// Blue at -range, green at 0, red at +range (clamped beyond), linear between.
Colour diverging_colour(double value, double range);
// The symmetric range max |value| of a field (1 for an all-zero field).
double symmetric_range(const std::vector<double>& field);
// Periodic bands: white where floor(value / period) is even, black where odd.
Colour stripe_colour(double value, double period);

}  // namespace linea::render
