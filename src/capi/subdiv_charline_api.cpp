// C entry point for character lines on Catmull-Clark surfaces (the core's subdiv_charline).
#include <linea/linea.h>

#include <string>
#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/subdiv/refined_levels.h"
#include "core/subdiv_charline/subdiv_character_line.h"

using linea::Error;
using linea::Status;

namespace {

// The core names the feature's parts ("limiting.line: ...", "targets[1].target: ...");
// the caller knows them as fields of params.
[[noreturn]] void rethrow_as_params(const Error& error) {
  static const std::pair<const char*, const char*> names[] = {
      {"limiting.line", "params.limiting"},
      {"limiting.count", "params.limiting_points"},
  };
  const std::string what = linea::capi::charline_host_message(error.what());
  for (const auto& [core, field] : names) {
    const std::string prefix = std::string(core) + ":";
    if (what.rfind(prefix, 0) == 0) throw Error(error.status(), field + what.substr(std::string(core).size()));
  }
  throw Error(error.status(), what);
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_surface_apply_character_line(linea_surface surface,
                                                          const linea_charline_params* params,
                                                          linea_charline_report* report) {
  return linea::capi::guarded([&] {
    linea_surface_t& handle = linea::capi::surface_of(surface);
    const linea::capi::ReportLines lines = linea::capi::check_charline_report(report);
    const linea::capi::CharlineRequest request = linea::capi::charline_request_of(params);
    linea::capi::require_line_capacity(lines, request.feature.targets.size() + 1 +
                                                  request.feature.extra_limiting.size());
    // The B-spline variant's sliding points, tangent-plane law and
    // accuracy-driven counts are not built on limit surfaces yet: refused by
    // name rather than ignored.
    const linea::charline::TargetLine& settings = request.feature.targets.front();
    if (settings.sliding)
      throw Error(Status::unsupported, "params.sliding: sliding points are not supported on a subdivision surface");
    if (settings.twist_start != 0.0 || settings.twist_end != 0.0)
      throw Error(Status::unsupported,
                  "params.twist_start: the tangent-plane law is not supported on a subdivision surface");
    if (settings.accuracy > 0.0)
      throw Error(Status::unsupported,
                  "params.target_accuracy: an accuracy-driven count is not supported on a subdivision "
                  "surface (give target_points)");
    const linea::subdiv::Surface& current = handle.surface;
    if (current.options().scheme != linea::mesh::Scheme::catmull_clark)
      throw Error(Status::unsupported,
                  "surface: character lines need a Catmull-Clark surface (this one uses another scheme)");

    const linea::mesh::MeshData data = current.control_mesh().to_mesh_data();
    linea::subdiv_charline::SubdivCharacterLineResult result;
    try {
      result = linea::subdiv_charline::apply_subdiv_character_line(data, current.options(),
                                                                   request.feature, request.options);
    } catch (const Error& error) {
      rethrow_as_params(error);
    }

    // Built aside, swapped in: the moved vertices keep their indices.
    std::vector<int32_t> moved;
    std::vector<linea::mesh::Point3> positions;
    for (std::size_t v = 0; v < data.vertex_count(); ++v) {
      const linea::mesh::Point3 p{result.positions[3 * v], result.positions[3 * v + 1],
                                  result.positions[3 * v + 2]};
      if (p != current.control_mesh().position(static_cast<int32_t>(v))) {
        moved.push_back(static_cast<int32_t>(v));
        positions.push_back(p);
      }
    }
    linea::subdiv::Surface deformed(current);
    linea::model::FeatureModel model = handle.model;
    // One update of the refined levels for every moved vertex, not one per move.
    // A character line is an edit like a sweep: the history records it (the
    // first one starts the recording), as a control-point move per vertex.
    auto levels = deformed.release_refined_levels();
    for (std::size_t k = 0; k < moved.size(); ++k) model.move_vertex(deformed, moved[k], positions[k]);
    deformed.restore_refined_levels(std::move(levels), moved);
    deformed.refine(current.refined_level());  // when the update ran out of memory
    std::vector<linea_charline_line_report> per_line;
    const linea_charline_report filled = linea::capi::charline_report_of(result.report, lines, per_line);

    // Nothing below can throw.
    handle.surface = std::move(deformed);
    handle.model = std::move(model);
    linea::capi::copy_charline_report(report, filled, per_line);
  });
}

}  // extern "C"
