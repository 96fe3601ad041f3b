// The checked linea_charline_params and the filled report, shared by the B-spline and subdivision variants.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <string>
#include <vector>

#include "capi/handles.h"
#include "core/bspline_model/charline_params.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/report.h"
#include "core/sweep/diagnostic.h"

namespace linea::capi {

// The caller's params, checked, as the core's feature and adaptive options.
struct CharlineRequest {
  bspline_model::CharlineParams params;  // as the caller gave them (what a history records)
  charline::CharacterLineFeature feature;
  charline::AdaptiveOptions options;
  int max_refinements = 2;
};

// The caller's struct of recorded params, its arrays in `storage` (see
// linea_bspline_feature_params()).
linea_charline_params charline_params_of(const bspline_model::CharlineParams& params,
                                         linea_charline_storage& storage);

// What linea_charline_params_init() writes.
linea_charline_params charline_defaults();

// Throws Error(invalid_argument) naming the params field at fault. A smaller
// struct of an older header keeps the defaults of the members it lacks.
CharlineRequest charline_request_of(const linea_charline_params* params);

// Throws Error(unsupported) naming the params field when `request` asks for
// what is built on B-spline surfaces only: sliding points, the tangent-plane
// law, accuracy-driven counts.
void require_subdiv_charline_settings(const CharlineRequest& request);

// The core names a target line's settings "targets[K].field"; the host knows
// them as params fields (line 0 is params.target, line K extra target K - 1);
// "limiting.line" / "extra_limiting[K].line" are params.limiting /
// params.extra_limiting[K].points, their counts params.limiting_points.
std::string charline_host_message(const std::string& message);

// A history entry's diagnostic under the host's names (charline_host_message).
sweep::Diagnostic charline_host_diagnostic(sweep::Diagnostic d);

// "parameter: message" of the first diagnostic of a refused edit.
std::string charline_failure_message(const std::vector<sweep::Diagnostic>& items);

// The caller's per-line array of the report (NULL when it has none).
struct ReportLines {
  linea_charline_line_report* lines = nullptr;
  std::size_t capacity = 0;
};

// Throws unless `report` is NULL or has a plausible struct_size and lines.
ReportLines check_charline_report(const linea_charline_report* report);
// Throws unless the caller's array holds `line_count` lines (or is NULL).
void require_line_capacity(const ReportLines& lines, std::size_t line_count);

// The report struct of a core report (struct_size set), its lines in `per_line`.
linea_charline_report charline_report_of(const charline::FeatureReport& report,
                                         const ReportLines& lines,
                                         std::vector<linea_charline_line_report>& per_line);
// Copies both out (nothing when `report` is NULL); cannot throw.
void copy_charline_report(linea_charline_report* report, const linea_charline_report& filled,
                          const std::vector<linea_charline_line_report>& per_line) noexcept;

}  // namespace linea::capi
