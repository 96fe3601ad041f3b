// Which kind of model a .json file holds: a subdivision surface's or a B-spline surface's.
#pragma once

#include <string>

namespace linea_cli {

enum class ModelKind {
  none,     // not a model file (no .json extension)
  surface,  // "format": "linea-model" (or unreadable: the surface reader says why)
  bspline,  // "format": "linea-bspline-model"
};

// Reads the file's "format" field.
ModelKind model_kind(const std::string& path);

}  // namespace linea_cli
