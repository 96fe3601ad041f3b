// Checking linea_charline_params into the core's feature, and filling linea_charline_report.
#include "capi/charline_request.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>

#include "capi/handles.h"
#include "core/error.h"

namespace linea::capi {

namespace {

// `count` points of 3 finite coordinates as an open polyline.
curves::Polyline polyline_of(const double* points, std::size_t count, const std::string& name) {
  curves::Polyline line;
  line.points.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double x = points[3 * k + c];
      if (!std::isfinite(x))
        throw Error(Status::invalid_argument,
                    name + "[" + std::to_string(3 * k + c) + "]: must be a finite number");
      line.points[k][c] = x;
    }
  }
  return line;
}

charline::DistributionLaw law_of(int32_t law) {
  switch (law) {
    case LINEA_CHARLINE_LAW_UNIFORM: return charline::DistributionLaw::parameter;
    case LINEA_CHARLINE_LAW_ARC_LENGTH: return charline::DistributionLaw::arc_length;
    case LINEA_CHARLINE_LAW_CURVATURE: return charline::DistributionLaw::curvature;
    default: break;
  }
  throw Error(Status::invalid_argument,
              "params.law: " + std::to_string(law) + " is not a linea_charline_law");
}

}  // namespace

CharlineRequest charline_request_of(const linea_charline_params* params) {
  require(params, "params");
  if (params->struct_size < sizeof(linea_charline_params) ||
      params->struct_size > (std::size_t{1} << 16)) {
    throw Error(Status::invalid_argument,
                "params.struct_size: set it with linea_charline_params_init()");
  }
  const linea_charline_params& p = *params;
  require(p.target, "params.target");
  require(p.limiting, "params.limiting");
  if (p.target_count < 2)
    throw Error(Status::invalid_argument, "params.target_count: a target line needs at least 2 points");
  if (p.limiting_count < 4)
    throw Error(Status::invalid_argument,
                "params.limiting_count: a closed limiting line needs at least 3 points and the "
                "repeated first point");
  if (p.initial == nullptr && p.initial_count != 0)
    throw Error(Status::invalid_argument, "params.initial_count: must be 0 when initial is NULL");
  const int32_t law = linea::capi::enum_value(p.law);
  const int32_t tangency = linea::capi::enum_value(p.tangency);
  if (tangency < LINEA_CHARLINE_TANGENCY_NONE || tangency > LINEA_CHARLINE_TANGENCY_BOTH)
    throw Error(Status::invalid_argument,
                "params.tangency: " + std::to_string(tangency) + " is not a linea_charline_tangency");
  if (!std::isfinite(p.relaxation) || p.relaxation < 0.0 || p.relaxation >= 0.5)
    throw Error(Status::invalid_argument, "params.relaxation: must be in [0, 0.5)");
  if (!std::isfinite(p.adaptive_epsilon) || p.adaptive_epsilon < 0.0)
    throw Error(Status::invalid_argument, "params.adaptive_epsilon: must be a finite number >= 0");
  if (p.max_steps < 0 || p.max_steps > 1000)
    throw Error(Status::invalid_argument, "params.max_steps: must be in 0..1000");
  if (p.target_points < 2 || p.target_points > 100000)
    throw Error(Status::invalid_argument, "params.target_points: must be in 2..100000");
  if (p.limiting_points < 3 || p.limiting_points > 100000)
    throw Error(Status::invalid_argument, "params.limiting_points: must be in 3..100000");

  CharlineRequest r;
  charline::TargetLine target;
  target.target = polyline_of(p.target, p.target_count, "params.target");
  if (p.initial != nullptr) {
    if (p.initial_count < 2)
      throw Error(Status::invalid_argument,
                  "params.initial_count: an initial line needs at least 2 points");
    target.initial = polyline_of(p.initial, p.initial_count, "params.initial");
  }
  target.law = law_of(law);
  target.count = p.target_points;
  target.condition = (tangency == LINEA_CHARLINE_TANGENCY_TARGET ||
                      tangency == LINEA_CHARLINE_TANGENCY_BOTH)
                         ? charline::Condition::position_tangency
                         : charline::Condition::position;
  target.relaxation = p.relaxation;
  r.feature.targets.push_back(std::move(target));
  r.feature.limiting.line = polyline_of(p.limiting, p.limiting_count, "params.limiting");
  r.feature.limiting.law = law_of(law);
  r.feature.limiting.count = p.limiting_points;
  r.feature.limiting.tangency =
      tangency == LINEA_CHARLINE_TANGENCY_LIMITING || tangency == LINEA_CHARLINE_TANGENCY_BOTH;
  if (p.adaptive_epsilon > 0.0) {
    r.options.epsilon_max = p.adaptive_epsilon;
    r.options.max_steps = p.max_steps;
  } else {
    r.options.max_steps = 0;
  }
  r.max_refinements = p.knots_auto != 0 ? 2 : 0;
  return r;
}

namespace {

int32_t stop_code(charline::StopReason reason) {
  switch (reason) {
    case charline::StopReason::success: return LINEA_CHARLINE_STOP_SUCCESS;
    case charline::StopReason::no_progress: return LINEA_CHARLINE_STOP_NO_PROGRESS;
    case charline::StopReason::max_steps: return LINEA_CHARLINE_STOP_MAX_STEPS;
  }
  return LINEA_CHARLINE_STOP_NO_PROGRESS;
}


}  // namespace

linea_charline_report charline_report_of(const charline::FeatureReport& r) {
  linea_charline_report filled;
  std::memset(static_cast<void*>(&filled), 0, sizeof(filled));
  filled.struct_size = sizeof(filled);
  for (const charline::LineReport& line : r.lines) {
    const int32_t constraints = line.position_constraints + line.tangency_constraints;
    if (line.limiting) {
      filled.limiting_relative_deviation =
          std::max(filled.limiting_relative_deviation, line.relative_deviation);
      filled.limiting_constraints += constraints;
    } else {
      filled.target_relative_deviation =
          std::max(filled.target_relative_deviation, line.relative_deviation);
      filled.target_constraints += constraints;
    }
  }
  filled.iterations = r.solve_iterations;
  filled.knots_added = r.knots_added;
  filled.free_nodes = r.free_nodes;
  filled.gaussian_min = r.gaussian_min;
  filled.gaussian_max = r.gaussian_max;
  filled.solve_ms = r.seconds * 1000.0;
  filled.stop_reason = stop_code(r.stop);
  return filled;
}

void check_charline_report(const linea_charline_report* report) {
  if (report != nullptr && (report->struct_size < sizeof(size_t) ||
                            report->struct_size > (std::size_t{1} << 16)))
    throw Error(Status::invalid_argument,
                "report.struct_size: set it to sizeof(linea_charline_report)");
}

}  // namespace linea::capi
