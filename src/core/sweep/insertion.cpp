// Inserting a sweep-like feature into a surface: checks, construction, local edit, report.
#include "core/sweep/insertion.h"

#include <chrono>
#include <string>

#include "core/error.h"
#include "core/sweep/checks.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"
#include "core/sweep/region_sweep.h"

namespace linea::sweep {

InsertionResult insert_feature(subdiv::Surface& surface, const FeatureParams& given) {
  InsertionResult result;
  const auto start = std::chrono::steady_clock::now();
  FeatureParams params = given;
  if (!sweeps_region(params.feature_class) && params.directrix.vertices.empty() &&
      !params.directrix.snap_curve.empty()) {
    try {
      const SnappedPath snapped = snap_curve_to_edges(
          surface.control_mesh(), {params.directrix.snap_curve, params.directrix.closed},
          params.directrix.snap_tolerance);
      params.directrix.vertices = snapped.vertices;
      params.directrix.closed = snapped.closed;
    } catch (const Error& error) {
      const std::string text = error.what();
      result.diagnostics.push_back({DiagnosticCode::feature_not_buildable, "directrix_curve",
                                    text.substr(text.find(": ") + 2)});
      return result;
    }
  }
  result.diagnostics = check_feature(params, surface.control_mesh());
  if (params.insertion_level > 0) {
    result.diagnostics.push_back({DiagnosticCode::feature_not_buildable, "insertion_level",
                                  "features are inserted into the control mesh (level 0) for now; level " +
                                      std::to_string(params.insertion_level) + " is not supported yet"});
  }
  if (!result.diagnostics.empty()) return result;
  try {
    FeatureEdit feature;
    if (sweeps_region(params.feature_class)) {
      SectionRegion region;
      feature = build_region_sweep_edit(surface.control_mesh(), params, region);
      result.section_loop = region.loop;
    } else {
      const DirectrixPath path = normalise_directrix(params.directrix);
      feature = build_feature_edit(surface.control_mesh(), params, surface.vertex_limit_normals(path.vertices));
      result.directrix = path.vertices;
    }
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
