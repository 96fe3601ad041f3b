// What `linea edit` does alike for both model kinds: its options, key=value values, suppress and delete.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "surface_handle.h"

namespace linea_cli {

// The options of `linea edit`, whatever the model file holds.
struct ModelEdit {
  std::string model, output;
  std::size_t feature = 0;
  std::vector<std::string> sets;  // "key=value", the keys of the command that made the entry
  bool suppress = false, unsuppress = false, remove = false;
};

// A --set key as the option names spell it: '_' may stand for '-'.
std::string canonical_key(std::string key);

// true/1/yes or false/0/no; std::invalid_argument naming @p key otherwise.
bool parse_bool(const std::string& key, const std::string& value);

// The whole value as a number; std::invalid_argument naming @p key otherwise.
double parse_number(const std::string& key, const std::string& value);

// The value of one of @p names; std::invalid_argument naming @p key and listing them otherwise.
template <typename Value>
Value parse_name(const std::string& key, const std::string& value, const std::map<std::string, Value>& names) {
  const auto it = names.find(value);
  if (it != names.end()) return it->second;
  std::string list;
  for (const auto& [name, v] : names) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument(key + ": '" + value + "' is not one of " + list);
}

// "feature 2: 3 settings changed".
void print_settings_changed(std::ostream& out, const ModelEdit& edit);

// --suppress/--unsuppress and --delete through the model's own C calls
// (linea_surface_feature_* or linea_bspline_feature_*), each step printed.
template <typename Handle>
void apply_history_flags(Handle surface, const ModelEdit& edit, linea_status (*suppress)(Handle, size_t, int32_t),
                         linea_status (*remove)(Handle, size_t)) {
  if (edit.suppress || edit.unsuppress) {
    check(suppress(surface, edit.feature, edit.suppress ? 1 : 0), "--feature");
    std::cout << "feature " << edit.feature << (edit.suppress ? ": suppressed\n" : ": restored\n");
  }
  if (edit.remove) {
    check(remove(surface, edit.feature), "--feature");
    std::cout << "feature " << edit.feature << ": deleted\n";
  }
}

}  // namespace linea_cli
