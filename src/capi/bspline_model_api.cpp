// C entry points of the B-spline feature model: the character-line history, its edits, undo/redo and model files.
#include <linea/linea.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "capi/charline_edit.h"
#include "capi/charline_request.h"
#include "capi/handles.h"
#include "capi/model_calls.h"
#include "core/bspline_model/model_file.h"

using linea::Error;
using linea::Status;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::HandleKind;
using linea::capi::require;
namespace bspline_model = linea::bspline_model;
namespace model_calls = linea::capi::model_calls;
namespace sweep = linea::sweep;

namespace {

void require_charline(const bspline_model::Entry& entry, std::size_t index) {
  if (entry.kind != bspline_model::EntryKind::character_line)
    throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) +
                                              " is not a character line (see linea_feature_info.kind)");
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_bspline_feature_count(linea_bspline surface, size_t* count) {
  return model_calls::feature_count(surface, count);
}

LINEA_API linea_status linea_bspline_feature_info(linea_bspline surface, size_t index, linea_feature_info* info) {
  return guarded([&] {
    const auto& handle = bspline_of(surface);
    const bspline_model::Entry& entry = handle.model.entry(index);
    const bspline_model::Applied& applied = handle.model.applied(index);
    model_calls::require_feature_info(info);
    linea_feature_info out;
    std::memset(&out, 0, sizeof(out));
    out.id = entry.id;
    out.kind = entry.kind == bspline_model::EntryKind::character_line ? LINEA_HISTORY_CHARACTER_LINE
                                                                     : LINEA_HISTORY_VERTEX_MOVE;
    out.feature_class = LINEA_FEATURE_RIB;
    out.state = static_cast<linea_entry_state>(applied.state);
    out.diagnostic_count = applied.diagnostics.size();
    if (entry.kind == bspline_model::EntryKind::control_point_move) {
      out.vertex_count = 1;
      for (int c = 0; c < 3; ++c) out.position[c] = entry.position[c];
    } else if (applied.change.before_net) {
      const auto& before = *applied.change.before_net;
      const std::size_t old_count = static_cast<std::size_t>(before.count_u()) * before.count_v();
      // The net after the entry: the next entry's "before", or the surface itself.
      const std::size_t new_count = index + 1 < handle.model.size()
                                        ? static_cast<std::size_t>(handle.model.applied(index + 1).count_u) *
                                              handle.model.applied(index + 1).count_v
                                        : static_cast<std::size_t>(handle.surface.count_u()) * handle.surface.count_v();
      out.added_vertex_count = new_count > old_count ? new_count - old_count : 0;
    }
    linea::capi::copy_out(info, out);
  });
}

LINEA_API linea_status linea_bspline_feature_control_point(linea_bspline surface, size_t index, int32_t* i,
                                                           int32_t* j) {
  return guarded([&] {
    const auto& handle = bspline_of(surface);
    const bspline_model::Entry& entry = handle.model.entry(index);
    if (entry.kind != bspline_model::EntryKind::control_point_move)
      throw Error(Status::invalid_argument, "index: entry " + std::to_string(index) +
                                                " is not a control-point move (see linea_feature_info.kind)");
    require(i, "i");
    require(j, "j");
    *i = entry.i;
    *j = entry.j;
  });
}

LINEA_API linea_status linea_bspline_feature_params(linea_bspline surface, size_t index,
                                                    linea_charline_params* params) {
  return guarded([&] {
    auto& handle = bspline_of(surface);
    const bspline_model::Entry& entry = handle.model.entry(index);
    require_charline(entry, index);
    require(params, "params");
    *params = linea::capi::charline_params_of(entry.params, handle.params_storage);
  });
}

LINEA_API linea_status linea_bspline_feature_diagnostics(linea_bspline surface, size_t index,
                                                         linea_diagnostics* diagnostics) {
  return guarded([&] {
    const auto& handle = bspline_of(surface);
    const bspline_model::Applied& applied = handle.model.applied(index);
    require(diagnostics, "diagnostics");
    auto list = std::make_unique<linea_diagnostics_t>();
    for (const sweep::Diagnostic& d : applied.diagnostics) list->items.push_back(linea::capi::charline_host_diagnostic(d));
    linea::capi::publish(std::move(list), HandleKind::diagnostics, diagnostics);
  });
}

LINEA_API linea_status linea_bspline_feature_set_params(linea_bspline surface, size_t index,
                                                        const linea_charline_params* params,
                                                        linea_charline_report* report,
                                                        linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& handle = bspline_of(surface);
    require_charline(handle.model.entry(index), index);
    linea::capi::set_charline_params(
        params, report, diagnostics, /*subdivision=*/false,
        [&](const auto& given) { return handle.model.set_params(handle.surface, index, given); },
        [&]() -> const auto& { return handle.model.applied(index).report; });
  });
}

LINEA_API linea_status linea_bspline_feature_suppress(linea_bspline surface, size_t index, int32_t suppressed) {
  return model_calls::feature_suppress(surface, index, suppressed);
}

LINEA_API linea_status linea_bspline_feature_delete(linea_bspline surface, size_t index) {
  return model_calls::feature_delete(surface, index);
}

LINEA_API linea_status linea_bspline_feature_move(linea_bspline surface, size_t from, size_t to) {
  return model_calls::feature_move(surface, from, to);
}

LINEA_API linea_status linea_bspline_move_control_point(linea_bspline surface, int32_t i, int32_t j,
                                                        const double* position) {
  return guarded([&] {
    auto& handle = bspline_of(surface);
    require(position, "position");
    handle.model.move_control_point(handle.surface, i, j, {position[0], position[1], position[2]});
  });
}

LINEA_API linea_status linea_bspline_undo(linea_bspline surface) { return model_calls::undo(surface); }

LINEA_API linea_status linea_bspline_redo(linea_bspline surface) { return model_calls::redo(surface); }

LINEA_API linea_status linea_bspline_undo_count(linea_bspline surface, size_t* undo_count, size_t* redo_count) {
  return model_calls::undo_count(surface, undo_count, redo_count);
}

LINEA_API linea_status linea_bspline_save_model(linea_bspline surface, const char* path) {
  return model_calls::save_model(surface, path, bspline_model::save_model);
}

LINEA_API linea_status linea_bspline_create_from_model(const char* path, linea_bspline* out) {
  return model_calls::create_from_model(path, out, bspline_model::load_model, HandleKind::bspline);
}

}  // extern "C"
