// C entry points for the character-line entries of a surface's history: reading and editing their parameters.
#include <linea/linea.h>

#include <memory>
#include <string>
#include <vector>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "core/model/feature_model.h"

using linea::Error;
using linea::Status;
using linea::capi::guarded;
using linea::capi::HandleKind;
using linea::capi::require;
using linea::capi::surface_of;
namespace model = linea::model;
namespace sweep = linea::sweep;

namespace {

void require_charline(const model::Entry& entry, std::size_t index) {
  if (entry.kind != model::EntryKind::character_line)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) +
                                              " is not a character line (see linea_feature_info.kind)");
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_surface_feature_charline_params(linea_surface surface, size_t index,
                                                             linea_charline_params* params) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    const model::Entry& entry = handle.model.entry(index);
    require_charline(entry, index);
    require(params, "params");
    *params = linea::capi::charline_params_of(entry.charline, handle.charline_storage);
  });
}

LINEA_API linea_status linea_surface_feature_set_charline_params(linea_surface surface, size_t index,
                                                                 const linea_charline_params* params,
                                                                 linea_charline_report* report,
                                                                 linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    require_charline(handle.model.entry(index), index);
    const linea::capi::ReportLines lines = linea::capi::check_charline_report(report);
    const linea::capi::CharlineRequest request = linea::capi::charline_request_of(params);
    linea::capi::require_subdiv_charline_settings(request);
    const std::size_t line_count = request.feature.targets.size() + 1 + request.feature.extra_limiting.size();
    linea::capi::require_line_capacity(lines, line_count);
    // Made (and registered) before the edit, so that nothing allocates once the surface has changed.
    std::vector<linea_charline_line_report> per_line;
    per_line.reserve(line_count);
    linea::capi::PendingHandle<linea_diagnostics_t> list(
        diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr, HandleKind::diagnostics);
    std::vector<sweep::Diagnostic> found = handle.model.set_charline_params(handle.surface, index, request.params);
    if (!found.empty()) {
      for (auto& d : found) d = linea::capi::charline_host_diagnostic(std::move(d));
      const std::string message = linea::capi::charline_failure_message(found);
      if (list.get()) list.get()->items = std::move(found);
      list.publish(diagnostics);
      throw Error(Status::invalid_argument, message);
    }
    const linea_charline_report filled =
        linea::capi::charline_report_of(handle.model.applied(index).report, lines, per_line);
    linea::capi::copy_charline_report(report, filled, per_line);
    list.publish(diagnostics);
  });
}

}  // extern "C"
