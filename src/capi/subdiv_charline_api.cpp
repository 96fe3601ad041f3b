// C entry point for character lines on Catmull-Clark surfaces (the core's subdiv_charline).
#include <linea/linea.h>

#include <string>
#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/model/feature_model.h"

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
    linea::capi::require_subdiv_charline_settings(request);
    const linea::subdiv::Surface& current = handle.surface;
    if (current.options().scheme != linea::mesh::Scheme::catmull_clark)
      throw Error(Status::unsupported,
                  "surface: character lines need a Catmull-Clark surface (this one uses another scheme)");

    // Built aside, swapped in. A character line is an edit like a sweep: the
    // history records it as one entry with its parameters (the first one
    // starts the recording), solved again at every regeneration. Its moved
    // vertices keep their indices, and the refined levels are updated only
    // where they depend on them.
    linea::subdiv::Surface deformed(current);
    linea::model::FeatureModel model = handle.model;
    linea::charline::FeatureReport solved;
    try {
      solved = model.apply_character_line(deformed, request.params);
    } catch (const Error& error) {
      rethrow_as_params(error);
    }
    deformed.refine(current.refined_level());  // when the update ran out of memory
    std::vector<linea_charline_line_report> per_line;
    const linea_charline_report filled = linea::capi::charline_report_of(solved, lines, per_line);

    // Nothing below can throw.
    handle.surface = std::move(deformed);
    handle.model = std::move(model);
    linea::capi::copy_charline_report(report, filled, per_line);
  });
}

}  // extern "C"
