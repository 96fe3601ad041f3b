// The history calls that both model handles (subdivision and B-spline surface) answer the same way.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <memory>
#include <string>

#include "capi/handles.h"

// linea_surface_* and linea_bspline_* share these bodies: the handles keep
// `surface` and the `model` that made it, and both models take the same
// edit, undo/redo and save calls, so the C entry points stay one line each.
namespace linea::capi::model_calls {

// The checked handle behind either kind (Error(invalid_argument) naming "surface").
inline linea_surface_t& handle_of(linea_surface surface) { return surface_of(surface); }
inline linea_bspline_t& handle_of(linea_bspline surface) { return bspline_of(surface); }

// The caller's linea_feature_info: given, and sized as this Linea or a later one fills it.
inline void require_feature_info(const linea_feature_info* info) {
  require(info, "info");
  if (info->struct_size < offsetof(linea_feature_info, sharpness) + sizeof(double) ||
      info->struct_size > (std::size_t{1} << 16))
    throw Error(Status::invalid_argument, "info.struct_size: set it to sizeof(linea_feature_info) before the call");
}

template <typename Handle>
linea_status feature_count(Handle surface, size_t* count) {
  return guarded([&] {
    const auto& handle = handle_of(surface);
    require(count, "count");
    *count = handle.model.size();
  });
}

template <typename Handle>
linea_status feature_suppress(Handle surface, size_t index, int32_t suppressed) {
  return guarded([&] {
    auto& handle = handle_of(surface);
    handle.model.set_suppressed(handle.surface, index, suppressed != 0);
  });
}

template <typename Handle>
linea_status feature_delete(Handle surface, size_t index) {
  return guarded([&] {
    auto& handle = handle_of(surface);
    handle.model.remove(handle.surface, index);
  });
}

template <typename Handle>
linea_status feature_move(Handle surface, size_t from, size_t to) {
  return guarded([&] {
    auto& handle = handle_of(surface);
    handle.model.reorder(handle.surface, from, to);
  });
}

template <typename Handle>
linea_status undo(Handle surface) {
  return guarded([&] {
    auto& handle = handle_of(surface);
    handle.model.undo(handle.surface);
  });
}

template <typename Handle>
linea_status redo(Handle surface) {
  return guarded([&] {
    auto& handle = handle_of(surface);
    handle.model.redo(handle.surface);
  });
}

template <typename Handle>
linea_status undo_count(Handle surface, size_t* undo_count, size_t* redo_count) {
  return guarded([&] {
    const auto& handle = handle_of(surface);
    if (undo_count) *undo_count = handle.model.undo_count();
    if (redo_count) *redo_count = handle.model.redo_count();
  });
}

// `save` is the model's own writer (model::save_model or bspline_model::save_model).
template <typename Handle, typename Save>
linea_status save_model(Handle surface, const char* path, Save save) {
  return guarded([&] {
    const auto& handle = handle_of(surface);
    require(path, "path");
    save(handle.model, handle.surface, path);
  });
}

// `load` is the model's own reader; the new handle is registered as `kind`.
template <typename HandleStruct, typename Load>
linea_status create_from_model(const char* path, HandleStruct** out, Load load, HandleKind kind) {
  return guarded([&] {
    require(path, "path");
    require(out, "out");
    auto loaded = load(path);
    publish(std::unique_ptr<HandleStruct>(new HandleStruct{std::move(*loaded.surface), std::move(loaded.model), {}}),
            kind, out);
  });
}

}  // namespace linea::capi::model_calls
