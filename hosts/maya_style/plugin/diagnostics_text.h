// Linea's diagnostics as lines for the host's error display, each naming its parameter and the flag to change.
#pragma once

#include <linea/linea.h>

#include <string>
#include <vector>

namespace linea_maya {

// One line per diagnostic: "k (flag -k/-scale): <sentence> [negative_scale]".
// @p sectionName names the curve the section came from.
std::vector<std::string> diagnostic_lines(linea_diagnostics diagnostics, const std::string& sectionName);

// The flag or selection item a Linea parameter comes from ("k0" -> "flag -k0/-scaleStart").
std::string source_of_parameter(const std::string& parameter, const std::string& sectionName);

}  // namespace linea_maya
