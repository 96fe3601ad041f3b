// What `linea edit` does alike for both model kinds: its options, key=value values, suppress and delete.
#include "edit_settings.h"

#include <algorithm>

namespace linea_cli {

std::string canonical_key(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

bool parse_bool(const std::string& key, const std::string& value) {
  if (value == "true" || value == "1" || value == "yes") return true;
  if (value == "false" || value == "0" || value == "no") return false;
  throw std::invalid_argument(key + ": write true or false, not '" + value + "'");
}

double parse_number(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) throw std::invalid_argument(key + ": '" + value + "' is not a number");
  return x;
}

void print_settings_changed(std::ostream& out, const ModelEdit& edit) {
  out << "feature " << edit.feature << ": " << edit.sets.size() << (edit.sets.size() == 1 ? " setting" : " settings")
      << " changed\n";
}

}  // namespace linea_cli
