// C entry points for character lines on B-spline surfaces (the Force Density Method of the core).
#include <linea/linea.h>

#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/charline/sliding.h"

using linea::Error;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::require;
namespace charline = linea::charline;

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
    linea::capi::require_line_capacity(lines, request.feature.targets.size() + 1 +
                                                  request.feature.extra_limiting.size());
    charline::SlidingResult slid = [&] {
      try {
        return charline::apply_sliding_character_line(handle.surface, request.feature,
                                                      request.options, request.max_refinements);
      } catch (const Error& error) {
        throw Error(error.status(), linea::capi::charline_host_message(error.what()));
      }
    }();
    std::vector<linea_charline_line_report> per_line;
    const linea_charline_report filled =
        linea::capi::charline_report_of(slid.result.report, lines, per_line);

    // Nothing below can throw: the surface is swapped in, the report copied out.
    handle.surface = std::move(slid.result.surface);
    linea::capi::copy_charline_report(report, filled, per_line);
  });
}

}  // extern "C"
