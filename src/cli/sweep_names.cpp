// The command-line spellings of the sweep enums (feature class, behaviour, section kind).
#include "sweep_names.h"

#include <algorithm>
#include <utility>

namespace linea_cli {

namespace {

// The keys sorted by enum value, so that help texts follow the header's order.
template <typename Enum>
std::vector<std::string> keys_by_value(const std::map<std::string, Enum>& names) {
  std::vector<std::pair<Enum, std::string>> pairs;
  for (const auto& [name, value] : names) pairs.emplace_back(value, name);
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::string> keys;
  for (const auto& pair : pairs) keys.push_back(pair.second);
  return keys;
}

template <typename Enum>
std::string name_of(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, candidate] : names)
    if (candidate == value) return name;
  return std::to_string(static_cast<int>(value));
}

}  // namespace

const std::map<std::string, linea_feature_class>& feature_class_names() {
  static const std::map<std::string, linea_feature_class> names{
      {"rib", LINEA_FEATURE_RIB},   {"groove", LINEA_FEATURE_GROOVE},
      {"bump", LINEA_FEATURE_BUMP}, {"cavity", LINEA_FEATURE_CAVITY},
      {"boss", LINEA_FEATURE_BOSS}, {"pocket", LINEA_FEATURE_POCKET}};
  return names;
}

const std::map<std::string, linea_behaviour>& behaviour_names() {
  static const std::map<std::string, linea_behaviour> names{{"constant", LINEA_BEHAVIOUR_CONSTANT},
                                                            {"monotone", LINEA_BEHAVIOUR_MONOTONE},
                                                            {"mixed", LINEA_BEHAVIOUR_MIXED}};
  return names;
}

const std::map<std::string, linea_section_kind>& section_kind_names() {
  static const std::map<std::string, linea_section_kind> names{
      {"polyline", LINEA_SECTION_POLYLINE}, {"bspline", LINEA_SECTION_CUBIC_BSPLINE}};
  return names;
}

std::vector<std::string> feature_class_choices() {
  return keys_by_value(feature_class_names());
}

std::vector<std::string> behaviour_choices() {
  return keys_by_value(behaviour_names());
}

std::vector<std::string> section_kind_choices() {
  return keys_by_value(section_kind_names());
}

std::string feature_class_name(linea_feature_class feature_class) {
  return name_of(feature_class_names(), feature_class);
}

std::string behaviour_name(linea_behaviour behaviour) {
  return name_of(behaviour_names(), behaviour);
}

}  // namespace linea_cli
