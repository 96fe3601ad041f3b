// The command-line spellings of linea_scheme and linea_boundary, shared by parsing and reports.
#pragma once

#include <linea/linea.h>

#include <map>
#include <string>
#include <vector>

namespace linea_cli {

// Names follow OpenSubdiv's (catmark, loop, bilinear) so that users of other
// OpenSubdiv tools recognise them.
const std::map<std::string, linea_scheme>& scheme_names();
const std::map<std::string, linea_boundary>& boundary_names();

// The names alone, in the maps' order, for validators and help texts.
std::vector<std::string> scheme_choices();
std::vector<std::string> boundary_choices();

std::string scheme_name(linea_scheme scheme);
std::string boundary_name(linea_boundary boundary);

}  // namespace linea_cli
