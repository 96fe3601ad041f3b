// The command-line spellings of the sweep enums (feature class, behaviour, section kind).
#pragma once

#include <linea/linea.h>

#include <map>
#include <string>
#include <vector>

namespace linea_cli {

// The thesis' names: rib, groove, bump, cavity, boss, pocket.
const std::map<std::string, linea_feature_class>& feature_class_names();
// constant, monotone, mixed.
const std::map<std::string, linea_behaviour>& behaviour_names();
// polyline, bspline (the control polygon of a cubic B-spline).
const std::map<std::string, linea_section_kind>& section_kind_names();

// The names alone, in the order of the enums, for validators and help texts.
std::vector<std::string> feature_class_choices();
std::vector<std::string> behaviour_choices();
std::vector<std::string> section_kind_choices();

std::string feature_class_name(linea_feature_class feature_class);
std::string behaviour_name(linea_behaviour behaviour);

}  // namespace linea_cli
