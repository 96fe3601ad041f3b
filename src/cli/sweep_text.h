// The text of the sweep options: point lists, vertex paths and portions, parsed or refused with a
// reason.
#pragma once

#include <linea/linea.h>

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace linea_cli {

// "x,y,z;x,y,z;..." into 3 doubles per point (spaces allowed, one trailing ';'
// tolerated). Throws std::invalid_argument saying what is wrong, and where.
std::vector<double> parse_points(const std::string& text, std::size_t minimum_points);

// "I,J,K,..." into vertex indices (0-based). Signs are kept: an index the mesh
// does not have is the library's to report, with the parameter it concerns.
std::vector<int32_t> parse_indices(const std::string& text);

// "START:constant:K" or "START:monotone:A:B" (START a position on the directrix).
linea_portion parse_portion(const std::string& text);

// Validators running the parsers above: CLI11 then names the option in its
// usage error ("--section: point 2 ...").
CLI::Validator points_text(std::size_t minimum_points);
CLI::Validator indices_text();
CLI::Validator portion_text();

}  // namespace linea_cli
