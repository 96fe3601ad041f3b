// `linea charline --input MESH.obj`: the character line on a Catmull-Clark limit surface, through the C API.
#include "charline_subdiv.h"

#include <algorithm>
#include <cctype>
#include <iostream>

#include "charline_report.h"
#include "model_files.h"
#include "surface_handle.h"

namespace linea_cli {

bool is_control_mesh_file(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj";
}

void apply_subdiv_charline(const std::string& input, const linea_charline_params& params,
                           const SubdivCharlineOutput& out, nlohmann::ordered_json& report) {
  if (!is_control_mesh_file(out.output))
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT,
                     "--output: a control mesh is written as .obj ('" + out.output + "' is not)");
  if (!out.iges.empty())
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT,
                     "--iges: IGES export is for B-spline input; a control mesh has no B-spline form");
  constexpr int32_t max_levels = 6;  // 4^6 faces per control face is already more than a viewer wants
  if (!out.obj.empty() && (out.levels < 1 || out.levels > max_levels))
    throw LineaError(LINEA_ERROR_INVALID_ARGUMENT,
                     "--tessellate: for a control mesh it is the number of refinement levels, 1.." +
                         std::to_string(max_levels) + " (" + std::to_string(out.levels) + " given)");

  // The surface records the character line as one entry of its history:
  // --model-out starts a model from a plain mesh, or extends the model given as --input.
  SurfaceHandle s = open_surface(input);
  CharlineReport r(params);
  check(linea_surface_apply_character_line(s.get(), &params, r.get()));
  r.write_json(report);

  check(linea_surface_write_file(s.get(), out.output.c_str(), 0), out.output);
  std::cout << "wrote " << out.output << '\n';
  if (!out.obj.empty()) {
    check(linea_surface_refine(s.get(), out.levels), "--tessellate");
    check(linea_surface_write_file(s.get(), out.obj.c_str(), out.levels), out.obj);
    std::cout << "wrote " << out.obj << '\n';
  }
  if (!out.model_out.empty()) {
    save_model(s.get(), out.model_out);
    std::cout << "wrote " << out.model_out << '\n';
  }
  report["status"] = "ok";
  std::cout << "target deviation " << r->target_relative_deviation << " (relative), " << r->iterations
            << " iterations on the limit surface\n";
}

}  // namespace linea_cli
