// C entry points for character lines on B-spline surfaces (the Force Density Method of the core).
#include <linea/linea.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/charline/feature.h"

using linea::Error;
using linea::Status;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::require;
namespace charline = linea::charline;

extern "C" {

LINEA_API linea_status linea_charline_params_init(linea_charline_params* params) {
  return guarded([&] {
    require(params, "params");
    std::memset(static_cast<void*>(params), 0, sizeof(*params));
    const charline::TargetLine target;
    const charline::LimitingLine limiting;
    const charline::AdaptiveOptions options;
    params->struct_size = sizeof(*params);
    params->law = LINEA_CHARLINE_LAW_ARC_LENGTH;
    params->target_points = target.count;
    params->limiting_points = limiting.count;
    params->tangency = LINEA_CHARLINE_TANGENCY_NONE;
    params->relaxation = target.relaxation;
    params->adaptive_epsilon = options.epsilon_max;
    params->max_steps = options.max_steps;
    params->knots_auto = 1;
  });
}

LINEA_API linea_status linea_bspline_apply_character_line(linea_bspline surface,
                                                          const linea_charline_params* params,
                                                          linea_charline_report* report) {
  return guarded([&] {
    linea_bspline_t& handle = bspline_of(surface);
    linea::capi::check_charline_report(report);
    const linea::capi::CharlineRequest request = linea::capi::charline_request_of(params);
    charline::CharacterLineResult result = charline::apply_character_line(
        handle.surface, request.feature, request.options, request.max_refinements);

    linea_charline_report filled = linea::capi::charline_report_of(result.report);

    // Nothing below can throw: the surface is swapped in, the report copied out.
    handle.surface = std::move(result.surface);
    if (report != nullptr) linea::capi::copy_out(report, filled);
  });
}

}  // extern "C"
