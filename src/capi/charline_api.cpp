// C entry points for character lines on B-spline surfaces (the Force Density Method of the core).
#include <linea/linea.h>

#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"

using linea::Error;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::require;

extern "C" {

LINEA_API linea_status linea_charline_params_init(linea_charline_params* params) {
  return guarded([&] {
    require(params, "params");
    *params = linea::capi::charline_defaults();
  });
}

LINEA_API linea_status linea_bspline_apply_character_line(linea_bspline surface,
                                                          const linea_charline_params* params,
                                                          linea_charline_report* report) {
  return guarded([&] {
    linea_bspline_t& handle = bspline_of(surface);
    const linea::capi::ReportLines lines = linea::capi::check_charline_report(report);
    const linea::capi::CharlineRequest request = linea::capi::charline_request_of(params);
    const std::size_t line_count = request.feature.targets.size() + 1 + request.feature.extra_limiting.size();
    linea::capi::require_line_capacity(lines, line_count);
    // Reserved now so that nothing allocates once the surface has changed.
    std::vector<linea_charline_line_report> per_line;
    per_line.reserve(line_count);
    try {
      // Recorded in the surface's history (the first change starts it).
      handle.model.apply_charline(handle.surface, request.params);
    } catch (const Error& error) {
      throw Error(error.status(), linea::capi::charline_host_message(error.what()));
    }
    const linea_charline_report filled =
        linea::capi::charline_report_of(handle.model.applied(handle.model.size() - 1).report, lines, per_line);
    linea::capi::copy_charline_report(report, filled, per_line);
  });
}

}  // extern "C"
