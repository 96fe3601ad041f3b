// Exact number parsing (std::from_chars) and shortest round-trip printing (std::to_chars).
#include "core/io/number_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "core/io/io_errors.h"

namespace linea::io::detail {

namespace {

// from_chars rejects a leading '+', which some exporters write.
std::string_view drop_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  return token;
}

// A well-formed number too large (or too small) for double, e.g. 1e999.
bool is_out_of_range(std::string_view token) {
  token = drop_plus(token);
  double value = 0.0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc::result_out_of_range && ptr == end;
}

}  // namespace

std::optional<double> parse_double(std::string_view token) {
  token = drop_plus(token);
  double value = 0.0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  token = drop_plus(token);
  std::int64_t value = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

double parse_finite(std::string_view token, const std::string& name, std::size_t line,
                    std::string_view what) {
  const std::optional<double> value = parse_double(token);
  if (!value) {
    throw_parse_error(
        name, line,
        std::string(what) + " " + quote(token) +
            (is_out_of_range(token) ? " is out of the range of double" : " is not a number"));
  }
  if (!std::isfinite(*value)) {
    throw_parse_error(name, line,
                      std::string(what) + " " + quote(token) + " is not a finite number");
  }
  return *value;
}

std::int64_t parse_integer_or_throw(std::string_view token, const std::string& name,
                                    std::size_t line, std::string_view what) {
  const std::optional<std::int64_t> value = parse_integer(token);
  if (!value) {
    throw_parse_error(name, line, std::string(what) + " " + quote(token) + " is not an integer");
  }
  return *value;
}

void append_double(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_integer(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace linea::io::detail
