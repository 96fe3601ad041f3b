// The edit of a character-line history entry, shared by surfaces and B-spline surfaces.
#pragma once

#include <linea/linea.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/charline/report.h"
#include "core/sweep/diagnostic.h"

namespace linea::capi {

// The body of linea_surface_feature_set_charline_params and
// linea_bspline_feature_set_params once the entry is known to be a character
// line: `edit(params)` regenerates the history and returns the edited line's
// failures (none: it went in), `solved()` is then the line's report. The
// report lines and the diagnostics handle are made before the edit, so that
// nothing allocates once the surface has changed.
template <typename Edit, typename Solved>
void set_charline_params(const linea_charline_params* params, linea_charline_report* report,
                         linea_diagnostics* diagnostics, bool subdivision, Edit edit, Solved solved) {
  const ReportLines lines = check_charline_report(report);
  const CharlineRequest request = charline_request_of(params);
  if (subdivision) require_subdiv_charline_settings(request);
  const std::size_t line_count = request.feature.targets.size() + 1 + request.feature.extra_limiting.size();
  require_line_capacity(lines, line_count);
  std::vector<linea_charline_line_report> per_line;
  per_line.reserve(line_count);
  PendingHandle<linea_diagnostics_t> list(diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr,
                                          HandleKind::diagnostics);
  std::vector<sweep::Diagnostic> found = edit(request.params);
  if (!found.empty()) {
    for (auto& d : found) d = charline_host_diagnostic(std::move(d));
    const std::string message = charline_failure_message(found);
    if (list.get()) list.get()->items = std::move(found);
    list.publish(diagnostics);
    throw Error(Status::invalid_argument, message);
  }
  const linea_charline_report filled = charline_report_of(solved(), lines, per_line);
  copy_charline_report(report, filled, per_line);
  list.publish(diagnostics);
}

}  // namespace linea::capi
