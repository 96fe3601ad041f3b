// C entry points for the character-line entries of a surface's history: reading and editing their parameters.
#include <linea/linea.h>

#include <memory>
#include <string>
#include <vector>

#include "capi/charline_edit.h"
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
    linea::capi::set_charline_params(
        params, report, diagnostics, /*subdivision=*/true,
        [&](const auto& given) { return handle.model.set_charline_params(handle.surface, index, given); },
        [&]() -> const auto& { return handle.model.applied(index).report; });
  });
}

}  // extern "C"
