// CLI11 validators whose failure messages read as plain sentences.
#include "option_checks.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace linea_cli {

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string join(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

}  // namespace

CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        long long number = 0;
        const char* end = value.data() + value.size();
        const auto [ptr, error] = std::from_chars(value.data(), end, number);
        if (error != std::errc() || ptr != end || number < 0)
          return "expected a whole number >= 0, got '" + value + "'";
        return {};
      },
      "INT>=0");
}

CLI::Validator one_of(const std::vector<std::string>& names) {
  return CLI::Validator(
      [names](std::string& value) -> std::string {
        for (const std::string& name : names) {
          if (lower(value) == lower(name)) {
            value = name;
            return {};
          }
        }
        return "'" + value + "' is not one of " + join(names);
      },
      "{" + join(names) + "}");
}

}  // namespace linea_cli
