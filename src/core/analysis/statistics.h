// Summary statistics (min, max, mean, RMS) of a scalar field over samples.
#pragma once

#include <cstddef>
#include <vector>

namespace linea::analysis {

struct FieldStatistics {
  std::size_t count = 0;
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double rms = 0.0;  // sqrt(mean of squares)
};

// Throws Error(invalid_argument) naming "values" when empty or not finite.
FieldStatistics field_statistics(const std::vector<double>& values);

}  // namespace linea::analysis
