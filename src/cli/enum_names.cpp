// The command-line spellings of linea_scheme and linea_boundary, shared by parsing and reports.
#include "enum_names.h"

namespace linea_cli {

namespace {

template <typename Enum>
std::string name_of(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, candidate] : names)
    if (candidate == value) return name;
  return std::to_string(static_cast<int>(value));
}

template <typename Enum>
std::vector<std::string> keys_of(const std::map<std::string, Enum>& names) {
  std::vector<std::string> keys;
  for (const auto& entry : names) keys.push_back(entry.first);
  return keys;
}

}  // namespace

const std::map<std::string, linea_scheme>& scheme_names() {
  static const std::map<std::string, linea_scheme> names{{"catmark", LINEA_SCHEME_CATMULL_CLARK},
                                                         {"loop", LINEA_SCHEME_LOOP},
                                                         {"bilinear", LINEA_SCHEME_BILINEAR}};
  return names;
}

const std::map<std::string, linea_boundary>& boundary_names() {
  static const std::map<std::string, linea_boundary> names{
      {"edge-and-corner", LINEA_BOUNDARY_EDGE_AND_CORNER},
      {"edge-only", LINEA_BOUNDARY_EDGE_ONLY},
      {"none", LINEA_BOUNDARY_NONE}};
  return names;
}

std::vector<std::string> scheme_choices() {
  return keys_of(scheme_names());
}

std::vector<std::string> boundary_choices() {
  return keys_of(boundary_names());
}

std::string scheme_name(linea_scheme scheme) {
  return name_of(scheme_names(), scheme);
}

std::string boundary_name(linea_boundary boundary) {
  return name_of(boundary_names(), boundary);
}

}  // namespace linea_cli
