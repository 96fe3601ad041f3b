// CLI11 validators whose failure messages read as plain sentences.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace linea_cli {

// Accepts a whole number ≥ 0 ("-1" and "abc" are refused, naming the value).
CLI::Validator non_negative_integer();

// Accepts one of @p names, case-insensitively, and rewrites the value to its canonical spelling.
CLI::Validator one_of(const std::vector<std::string>& names);

}  // namespace linea_cli
