// Error sentences of the bspline module.
#include "core/bspline/messages.h"

#include <charconv>
#include <cmath>

#include "core/error.h"

namespace linea::bspline::detail {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void throw_invalid(const std::string& name, const std::string& what) {
  throw Error(Status::invalid_argument, name + ": " + what);
}

void check_parameter(const std::string& name, double value, double lo, double hi) {
  if (!std::isfinite(value)) throw_invalid(name, format_number(value) + " is not a finite number");
  if (value < lo || value > hi) {
    throw Error(Status::out_of_range, name + ": " + format_number(value) +
                                          " is outside the parameter range [" + format_number(lo) +
                                          ", " + format_number(hi) + "]");
  }
}

}  // namespace linea::bspline::detail
