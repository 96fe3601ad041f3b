// Sentence pieces shared by the bspline module's errors: numbers in shortest form and named throws.
#pragma once

#include <string>

namespace linea::bspline::detail {

// The shortest text that reads back as exactly `value` ("0.5", "nan", "-inf").
std::string format_number(double value);

// Status::invalid_argument "NAME: what".
[[noreturn]] void throw_invalid(const std::string& name, const std::string& what);

// Checks that `value` is finite and within [lo, hi]; otherwise throws
// Status::invalid_argument "NAME: nan is not a finite number" or
// Status::out_of_range "NAME: 1.5 is outside the parameter range [0, 1]".
void check_parameter(const std::string& name, double value, double lo, double hi);

}  // namespace linea::bspline::detail
