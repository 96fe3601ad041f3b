// Telling a surface model file from a B-spline model file by its "format" field.
#include "model_kind.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "model_files.h"

namespace linea_cli {

ModelKind model_kind(const std::string& path) {
  if (!is_model_path(path)) return ModelKind::none;
  std::ifstream file(path, std::ios::binary);
  if (!file) return ModelKind::surface;
  // A file that does not parse goes to the surface reader, which reports where it breaks.
  const nlohmann::json doc = nlohmann::json::parse(file, nullptr, false);
  if (doc.is_object()) {
    const auto format = doc.find("format");
    if (format != doc.end() && format->is_string() && format->get<std::string>() == "linea-bspline-model")
      return ModelKind::bspline;
  }
  return ModelKind::surface;
}

}  // namespace linea_cli
