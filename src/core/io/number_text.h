// Parsing and printing numbers in mesh files, locale-independent and exact.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace linea::io::detail {

// The whole token as a double (non-finite values such as "nan" included);
// nullopt if it is not a number or out of the range of double.
std::optional<double> parse_double(std::string_view token);

// The whole token as a decimal integer; nullopt otherwise.
std::optional<std::int64_t> parse_integer(std::string_view token);

// parse_double that insists on a finite value; otherwise throws a parse
// error "NAME:LINE: <what> 'TOKEN' is not a (finite) number".
double parse_finite(std::string_view token, const std::string& name, std::size_t line,
                    std::string_view what);

// parse_integer that throws "NAME:LINE: <what> 'TOKEN' is not an integer".
std::int64_t parse_integer_or_throw(std::string_view token, const std::string& name,
                                    std::size_t line, std::string_view what);

// Appends the shortest decimal text that reads back as exactly `value`.
void append_double(std::string& out, double value);
void append_integer(std::string& out, std::int64_t value);

}  // namespace linea::io::detail
