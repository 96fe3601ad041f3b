// `linea charline` on an OBJ control mesh: the subdivision-surface variant of the character line.
#pragma once

#include <linea/linea.h>

#include <string>

#include <nlohmann/json.hpp>

namespace linea_cli {

// True when `path` names a control mesh (.obj) rather than a B-spline file.
bool is_control_mesh_file(const std::string& path);

// Where the subdivision variant writes: the deformed control mesh (.obj),
// and optionally its uniform refinement at `levels` levels.
struct SubdivCharlineOutput {
  std::string output;
  std::string obj;
  int32_t levels = 0;
  std::string iges;  // refused: IGES entity 128 is a B-spline export
  // The surface model file of the result: only from a surface model input,
  // whose history records the character line as one entry with its settings.
  std::string model_out;
};

// Loads the mesh (or surface model file), applies linea_surface_apply_character_line() with `params`,
// fills the report's keys (the same as the B-spline variant's) and writes
// the files. Throws LineaError (nothing written) on any refusal.
void apply_subdiv_charline(const std::string& input, const linea_charline_params& params,
                           const SubdivCharlineOutput& out, nlohmann::ordered_json& report);

}  // namespace linea_cli
