// Summary statistics (min, max, mean, RMS) of a scalar field over samples.
#include "core/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace linea::analysis {

FieldStatistics field_statistics(const std::vector<double>& values) {
  if (values.empty()) throw Error(Status::invalid_argument, "values: is empty");
  FieldStatistics s;
  s.count = values.size();
  s.min = values.front();
  s.max = values.front();
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = values[i];
    if (!std::isfinite(x)) {
      throw Error(Status::invalid_argument, "values: value " + std::to_string(i) + " is not finite");
    }
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    sum += x;
    sum_squares += x * x;
  }
  const auto n = static_cast<double>(values.size());
  s.mean = sum / n;
  s.rms = std::sqrt(sum_squares / n);
  return s;
}

}  // namespace linea::analysis
