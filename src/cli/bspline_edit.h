// `linea edit` on a B-spline model file: a character line's settings, suppress, delete.
#pragma once

#include <string>
#include <vector>

#include "edit_settings.h"

namespace linea_cli {

// Runs the edit and writes the model; returns the exit status (1 when the
// library refused the edited line, nothing written). Throws on other errors.
int run_bspline_edit(const ModelEdit& edit);

}  // namespace linea_cli
