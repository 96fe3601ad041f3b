// Checking linea_charline_params into the core's feature, and filling linea_charline_report:
// shared by the B-spline and the subdivision-surface character lines.
#include "capi/charline_request.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "capi/handles.h"
#include "core/error.h"

namespace linea::capi {

namespace {


constexpr std::size_t max_points = std::size_t{1} << 26;  // per polyline
constexpr std::size_t max_extra_targets = 1000;
constexpr std::size_t max_extra_limiting = 1000;
constexpr std::size_t max_struct_size = std::size_t{1} << 16;
// The first linea_charline_params ended with knots_auto.
constexpr std::size_t first_params_size =
    offsetof(linea_charline_params, knots_auto) + sizeof(int32_t);
// The first linea_charline_report ended with stop_reason; lines and
// line_capacity are read only from a struct that has them.
constexpr std::size_t first_report_size =
    offsetof(linea_charline_report, stop_reason) + sizeof(int32_t);
constexpr std::size_t report_size_with_lines =
    offsetof(linea_charline_report, line_capacity) + sizeof(size_t);

[[noreturn]] void bad(const std::string& parameter, const std::string& what) {
  throw Error(Status::invalid_argument, parameter + ": " + what);
}

// `count` points of 3 finite coordinates as an open polyline; `points` and
// `count` are checked first, named `name` and `count_name`.
curves::Polyline polyline_of(const double* points, std::size_t count, const std::string& name,
                             const std::string& count_name, std::size_t min_count,
                             const std::string& what) {
  if (points == nullptr) bad(name, "must not be NULL");
  if (count > max_points) bad(count_name, std::to_string(count) + " points is too many");
  if (count < min_count) bad(count_name, what);
  curves::Polyline line;
  line.points.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double x = points[3 * k + c];
      if (!std::isfinite(x)) bad(name + "[" + std::to_string(3 * k + c) + "]", "must be a finite number");
      line.points[k][c] = x;
    }
  }
  return line;
}

// An optional initial line: NULL with a zero count, or at least 2 points.
std::optional<curves::Polyline> initial_of(const double* points, std::size_t count,
                                           const std::string& name,
                                           const std::string& count_name) {
  if (points == nullptr) {
    if (count != 0) bad(count_name, "must be 0 when " + name + " is NULL");
    return std::nullopt;
  }
  return polyline_of(points, count, name, count_name, 2, "an initial line needs at least 2 points");
}

charline::DistributionLaw law_of(int32_t law) {
  switch (law) {
    case LINEA_CHARLINE_LAW_UNIFORM: return charline::DistributionLaw::parameter;
    case LINEA_CHARLINE_LAW_ARC_LENGTH: return charline::DistributionLaw::arc_length;
    case LINEA_CHARLINE_LAW_CURVATURE: return charline::DistributionLaw::curvature;
    default: break;
  }
  bad("params.law", std::to_string(law) + " is not a linea_charline_law");
}

void check_twist(double degrees, const char* parameter, bool tangency) {
  if (!std::isfinite(degrees) || degrees <= -90.0 || degrees >= 90.0)
    bad(parameter, "must be a finite angle in (-90, 90) degrees");
  if (degrees != 0.0 && !tangency)
    bad(parameter,
        "turning the tangent plane needs tangency on the target (LINEA_CHARLINE_TANGENCY_TARGET "
        "or LINEA_CHARLINE_TANGENCY_BOTH)");
}


// The caller's struct over the defaults: an older header's smaller struct
// keeps the defaults of the members it lacks.
linea_charline_params copy_in(const linea_charline_params* params) {
  require(params, "params");
  const std::size_t size = params->struct_size;
  if (size < first_params_size || size > max_struct_size)
    bad("params.struct_size", "set it with linea_charline_params_init()");
  linea_charline_params p = charline_defaults();
  std::memcpy(static_cast<void*>(&p), params, std::min(size, sizeof(p)));
  p.struct_size = sizeof(p);
  return p;
}

}  // namespace

CharlineRequest charline_request_of(const linea_charline_params* params) {
  const linea_charline_params p = copy_in(params);
  const int32_t law = linea::capi::enum_value(p.law);
  const int32_t tangency = linea::capi::enum_value(p.tangency);
  if (tangency < LINEA_CHARLINE_TANGENCY_NONE || tangency > LINEA_CHARLINE_TANGENCY_BOTH)
    bad("params.tangency", std::to_string(tangency) + " is not a linea_charline_tangency");
  if (!std::isfinite(p.relaxation) || p.relaxation < 0.0 || p.relaxation >= 0.5)
    bad("params.relaxation", "must be in [0, 0.5)");
  if (!std::isfinite(p.adaptive_epsilon) || p.adaptive_epsilon < 0.0)
    bad("params.adaptive_epsilon", "must be a finite number >= 0");
  if (p.max_steps < 0 || p.max_steps > 1000) bad("params.max_steps", "must be in 0..1000");
  if (p.target_points < 2 || p.target_points > 100000)
    bad("params.target_points", "must be in 2..100000");
  if (p.limiting_points < 3 || p.limiting_points > 100000)
    bad("params.limiting_points", "must be in 3..100000");
  if (!std::isfinite(p.target_accuracy) || p.target_accuracy < 0.0)
    bad("params.target_accuracy", "must be a finite number >= 0 (0: use target_points)");
  const bool target_tangency =
      tangency == LINEA_CHARLINE_TANGENCY_TARGET || tangency == LINEA_CHARLINE_TANGENCY_BOTH;
  check_twist(p.twist_start, "params.twist_start", target_tangency);
  check_twist(p.twist_end, "params.twist_end", target_tangency);
  if (p.extra_target_count > max_extra_targets)
    bad("params.extra_target_count",
        std::to_string(p.extra_target_count) + " lines is too many (at most 1000)");
  if (p.extra_targets == nullptr && p.extra_target_count != 0)
    bad("params.extra_targets", "NULL with a non-zero extra_target_count");
  if (p.extra_limiting_count > max_extra_limiting)
    bad("params.extra_limiting_count",
        std::to_string(p.extra_limiting_count) + " lines is too many (at most 1000)");
  if (p.extra_limiting == nullptr && p.extra_limiting_count != 0)
    bad("params.extra_limiting", "NULL with a non-zero extra_limiting_count");

  // The checked values as the caller gave them; the core's feature follows
  // from them the same way here as in every regeneration of a history.
  CharlineRequest r;
  bspline_model::CharlineParams& q = r.params;
  q.law = law_of(law);
  bspline_model::TargetSpec first;
  first.points = polyline_of(p.target, p.target_count, "params.target", "params.target_count", 2,
                             "a target line needs at least 2 points").points;
  if (auto initial = initial_of(p.initial, p.initial_count, "params.initial", "params.initial_count"))
    first.initial = std::move(initial->points);
  q.targets.push_back(std::move(first));
  for (std::size_t k = 0; k < p.extra_target_count; ++k) {
    const linea_charline_target& t = p.extra_targets[k];
    const std::string name = "params.extra_targets[" + std::to_string(k) + "]";
    bspline_model::TargetSpec line;
    line.points = polyline_of(t.points, t.count, name + ".points", name + ".count", 2,
                              "a target line needs at least 2 points").points;
    if (auto initial = initial_of(t.initial, t.initial_count, name + ".initial", name + ".initial_count"))
      line.initial = std::move(initial->points);
    q.targets.push_back(std::move(line));
  }
  q.limiting.push_back(
      polyline_of(p.limiting, p.limiting_count, "params.limiting", "params.limiting_count", 4,
                  "a closed limiting line needs at least 3 points and the repeated first point")
          .points);
  for (std::size_t k = 0; k < p.extra_limiting_count; ++k) {
    const linea_charline_limiting& l = p.extra_limiting[k];
    const std::string name = "params.extra_limiting[" + std::to_string(k) + "]";
    q.limiting.push_back(polyline_of(l.points, l.count, name + ".points", name + ".count", 4,
                                     "a closed limiting line needs at least 3 points and the "
                                     "repeated first point")
                             .points);
  }
  q.target_points = p.target_points;
  q.limiting_points = p.limiting_points;
  q.tangency = static_cast<bspline_model::Tangency>(tangency);
  q.relaxation = p.relaxation;
  q.adaptive_epsilon = p.adaptive_epsilon;
  q.max_steps = p.max_steps;
  q.knots_auto = p.knots_auto != 0;
  q.sliding = p.sliding != 0;
  q.target_accuracy = p.target_accuracy;
  q.twist_start = p.twist_start;
  q.twist_end = p.twist_end;
  bspline_model::CharlineSolve solve = bspline_model::solve_of(q);
  r.feature = std::move(solve.feature);
  r.options = solve.options;
  r.max_refinements = solve.max_refinements;
  return r;
}

// The core names a target line's settings "targets[K].field"; the host
// knows them as params fields (line 0 is params.target, line K the extra
// target K - 1). The limiting lines likewise: "limiting.line" is
// params.limiting, "extra_limiting[K].line" params.extra_limiting[K].points.
std::string charline_host_message(const std::string& message) {
  if (message.rfind("limiting.line: ", 0) == 0) return "params.limiting" + message.substr(13);
  if (message.rfind("limiting.count: ", 0) == 0)
    return "params.limiting_points" + message.substr(14);
  if (message.rfind("extra_limiting[", 0) == 0) {
    const std::size_t close = message.find("].");
    if (close != std::string::npos) {
      const std::string head = "params." + message.substr(0, close + 2);
      if (message.compare(close + 2, 6, "line: ") == 0)
        return head + "points" + message.substr(close + 6);
      if (message.compare(close + 2, 7, "count: ") == 0)
        return "params.limiting_points" + message.substr(close + 7);
    }
    return message;
  }
  if (message.rfind("targets[", 0) != 0) return message;
  const std::size_t close = message.find("].");
  const std::size_t colon = message.find(": ");
  if (close == std::string::npos || colon == std::string::npos || colon < close) return message;
  const std::string index_text = message.substr(8, close - 8);
  if (index_text.empty() || index_text.find_first_not_of("0123456789") != std::string::npos)
    return message;
  const std::size_t index = std::stoul(index_text);
  const std::string field = message.substr(close + 2, colon - close - 2);
  const std::string rest = message.substr(colon);
  const std::string line = index == 0 ? "" : "params.extra_targets[" + std::to_string(index - 1) + "]";
  if (field == "target") return (index == 0 ? "params.target" : line + ".points") + rest;
  if (field == "initial") return (index == 0 ? "params.initial" : line + ".initial") + rest;
  if (field == "count") return "params.target_points" + rest;
  if (field == "accuracy") return "params.target_accuracy" + rest;
  if (field == "relaxation" || field == "twist_start" || field == "twist_end")
    return "params." + field + rest;
  return message;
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

namespace {

std::vector<double> flat(const std::vector<bspline_model::Vec3>& points) {
  std::vector<double> out;
  out.reserve(3 * points.size());
  for (const auto& p : points) out.insert(out.end(), p.begin(), p.end());
  return out;
}

int32_t law_code(charline::DistributionLaw law) {
  switch (law) {
    case charline::DistributionLaw::parameter: return LINEA_CHARLINE_LAW_UNIFORM;
    case charline::DistributionLaw::arc_length: return LINEA_CHARLINE_LAW_ARC_LENGTH;
    case charline::DistributionLaw::curvature: return LINEA_CHARLINE_LAW_CURVATURE;
  }
  return LINEA_CHARLINE_LAW_ARC_LENGTH;
}

}  // namespace

linea_charline_params charline_params_of(const bspline_model::CharlineParams& q,
                                         linea_charline_storage& storage) {
  linea_charline_storage store;
  for (const auto& t : q.targets) {
    store.target_points.push_back(flat(t.points));
    store.initial_points.push_back(flat(t.initial));
  }
  for (const auto& line : q.limiting) store.limiting_points.push_back(flat(line));
  for (std::size_t k = 1; k < q.targets.size(); ++k) {
    const auto& initial = store.initial_points[k];
    store.extra_targets.push_back({store.target_points[k].data(), q.targets[k].points.size(),
                                   initial.empty() ? nullptr : initial.data(),
                                   q.targets[k].initial.size()});
  }
  for (std::size_t k = 1; k < q.limiting.size(); ++k)
    store.extra_limiting.push_back({store.limiting_points[k].data(), q.limiting[k].size()});
  linea_charline_params p = charline_defaults();
  p.target = store.target_points.front().data();
  p.target_count = q.targets.front().points.size();
  p.initial = store.initial_points.front().empty() ? nullptr : store.initial_points.front().data();
  p.initial_count = q.targets.front().initial.size();
  p.limiting = store.limiting_points.front().data();
  p.limiting_count = q.limiting.front().size();
  p.law = static_cast<linea_charline_law>(law_code(q.law));
  p.target_points = q.target_points;
  p.limiting_points = q.limiting_points;
  p.tangency = static_cast<linea_charline_tangency>(q.tangency);
  p.relaxation = q.relaxation;
  p.adaptive_epsilon = q.adaptive_epsilon;
  p.max_steps = q.max_steps;
  p.knots_auto = q.knots_auto ? 1 : 0;
  p.extra_targets = store.extra_targets.empty() ? nullptr : store.extra_targets.data();
  p.extra_target_count = store.extra_targets.size();
  p.sliding = q.sliding ? 1 : 0;
  p.target_accuracy = q.target_accuracy;
  p.twist_start = q.twist_start;
  p.twist_end = q.twist_end;
  p.extra_limiting = store.extra_limiting.empty() ? nullptr : store.extra_limiting.data();
  p.extra_limiting_count = store.extra_limiting.size();
  // Moving the vectors keeps their buffers, so the pointers above stay valid.
  storage = std::move(store);
  return p;
}

linea_charline_params charline_defaults() {
  linea_charline_params params;
  std::memset(static_cast<void*>(&params), 0, sizeof(params));
  const charline::TargetLine target;
  const charline::LimitingLine limiting;
  const charline::AdaptiveOptions options;
  params.struct_size = sizeof(params);
  params.law = LINEA_CHARLINE_LAW_ARC_LENGTH;
  params.target_points = target.count;
  params.limiting_points = limiting.count;
  params.tangency = LINEA_CHARLINE_TANGENCY_NONE;
  params.relaxation = target.relaxation;
  params.adaptive_epsilon = options.epsilon_max;
  params.max_steps = options.max_steps;
  params.knots_auto = 1;
  params.sliding = target.sliding ? 1 : 0;
  params.target_accuracy = target.accuracy;
  return params;
}


ReportLines check_charline_report(const linea_charline_report* report) {
  ReportLines out;
  if (report == nullptr) return out;
  if (report->struct_size < first_report_size || report->struct_size > max_struct_size)
    bad("report.struct_size", "set it to sizeof(linea_charline_report)");
  if (report->struct_size >= report_size_with_lines) {
    out.lines = report->lines;
    out.capacity = report->line_capacity;
    if (out.lines == nullptr && out.capacity != 0)
      bad("report.lines", "NULL with a non-zero line_capacity");
  }
  return out;
}

void require_line_capacity(const ReportLines& lines, std::size_t line_count) {
  if (lines.lines != nullptr)
    require_capacity(lines.capacity, line_count, "report.line_capacity", "lines");
}

linea_charline_report charline_report_of(const charline::FeatureReport& r, const ReportLines& lines,
                                         std::vector<linea_charline_line_report>& per_line) {
  linea_charline_report filled;
  std::memset(static_cast<void*>(&filled), 0, sizeof(filled));
  filled.struct_size = sizeof(filled);
  per_line.clear();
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
    per_line.push_back({line.relative_deviation, line.position_constraints,
                        line.tangency_constraints});
  }
  filled.iterations = r.solve_iterations;
  filled.knots_added = r.knots_added;
  filled.free_nodes = r.free_nodes;
  filled.gaussian_min = r.gaussian_min;
  filled.gaussian_max = r.gaussian_max;
  filled.solve_ms = r.seconds * 1000.0;
  filled.stop_reason = stop_code(r.stop);
  filled.line_count = static_cast<int32_t>(per_line.size());
  filled.lines = lines.lines;
  filled.line_capacity = lines.capacity;
  return filled;
}

void copy_charline_report(linea_charline_report* report, const linea_charline_report& filled,
                          const std::vector<linea_charline_line_report>& per_line) noexcept {
  if (report == nullptr) return;
  if (filled.lines != nullptr) std::copy(per_line.begin(), per_line.end(), filled.lines);
  copy_out(report, filled);
}

// Not built on limit surfaces yet: refused by name rather than ignored.
void require_subdiv_charline_settings(const CharlineRequest& request) {
  const bspline_model::CharlineParams& p = request.params;
  if (p.sliding)
    throw Error(Status::unsupported, "params.sliding: sliding points are not supported on a subdivision surface");
  if (p.twist_start != 0.0 || p.twist_end != 0.0)
    throw Error(Status::unsupported,
                "params.twist_start: the tangent-plane law is not supported on a subdivision surface");
  if (p.target_accuracy > 0.0)
    throw Error(Status::unsupported,
                "params.target_accuracy: an accuracy-driven count is not supported on a subdivision "
                "surface (give target_points)");
}

sweep::Diagnostic charline_host_diagnostic(sweep::Diagnostic d) {
  const std::string message = charline_host_message(d.parameter + ": " + d.message);
  const std::size_t colon = message.find(": ");
  if (colon != std::string::npos && !d.parameter.empty()) {
    d.parameter = message.substr(0, colon);
    d.message = message.substr(colon + 2);
  }
  return d;
}

std::string charline_failure_message(const std::vector<sweep::Diagnostic>& items) {
  const sweep::Diagnostic& first = items.front();
  return (first.parameter.empty() ? "" : first.parameter + ": ") + first.message;
}

}  // namespace linea::capi
