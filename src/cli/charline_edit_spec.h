// A character line's params with arrays of its own, and the `linea edit` keys that change them.
#pragma once

#include <linea/linea.h>

#include <string>
#include <vector>

namespace linea_cli {

// A character line's parameters with arrays the spec owns (copied out of
// the library's, which are valid only until its next call).
struct CharlineSpec {
  linea_charline_params scalars{};
  std::vector<std::vector<double>> targets, initials, limiting;
  std::vector<linea_charline_target> extra_targets;
  std::vector<linea_charline_limiting> extra_limiting;

  // The params pointing into this spec (valid while it lives and is unchanged).
  linea_charline_params params();
};

// A copy of a history entry's params (linea_bspline_feature_params or
// linea_surface_feature_charline_params).
CharlineSpec charline_spec_of(const linea_charline_params& params);

// The keys: the `linea charline` option names without dashes ('_' may stand for '-').
const std::vector<std::string>& charline_edit_keys();

// Applies every "key=value" in order; target, initial and limiting repeat
// (the first one replaces the stored lines). Throws std::invalid_argument
// naming the key.
void apply_charline_settings(CharlineSpec& spec, const std::vector<std::string>& sets);

}  // namespace linea_cli
