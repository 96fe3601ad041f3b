// `linea edit` on a B-spline model file: a character line's settings, suppress, delete.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace linea_cli {

struct ModelEdit {
  std::string model, output;
  std::size_t feature = 0;
  std::vector<std::string> sets;  // "key=value" with the `linea charline` option names
  bool suppress = false, unsuppress = false, remove = false;
};

// The keys: the `linea charline` option names without dashes ('_' may stand for '-').
const std::vector<std::string>& bspline_edit_keys();

// Runs the edit and writes the model; returns the exit status (1 when the
// library refused the edited line, nothing written). Throws on other errors.
int run_bspline_edit(const ModelEdit& edit);

}  // namespace linea_cli
