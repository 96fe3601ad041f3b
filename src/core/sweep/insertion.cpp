// Inserting a sweep-like feature into a surface: checks, construction, local edit, report.
#include "core/sweep/insertion.h"

#include <chrono>
#include <string>

#include "core/sweep/checks.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"

namespace linea::sweep {

InsertionResult insert_feature(subdiv::Surface& surface, const FeatureParams& params) {
  InsertionResult result;
  const auto start = std::chrono::steady_clock::now();
  result.diagnostics = check_feature(params, surface.control_mesh());
  if (params.insertion_level > 0) {
    result.diagnostics.push_back({DiagnosticCode::feature_not_buildable, "insertion_level",
                                  "features are inserted into the control mesh (level 0) for now; level " +
                                      std::to_string(params.insertion_level) + " is not supported yet"});
  }
  if (!result.diagnostics.empty()) return result;
  try {
    const DirectrixPath path = normalise_directrix(params.directrix);
    const FeatureEdit feature =
        build_feature_edit(surface.control_mesh(), params, surface.vertex_limit_normals(path.vertices));
    result.edit = surface.replace_region(feature.edit);
    result.influence_faces = feature.influence_faces;
  } catch (const FeatureBuildError& error) {
    result.diagnostics.push_back(error.diagnostic());
  }
  result.insert_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace linea::sweep
