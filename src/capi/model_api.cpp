// C entry points of the feature model: the history of a surface, its edits, undo/redo and model files.
#include <linea/linea.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "capi/charline_request.h"
#include "capi/handles.h"
#include "capi/model_calls.h"
#include "capi/sweep_params.h"
#include "core/model/model_file.h"

using linea::Error;
using linea::Status;
using linea::capi::guarded;
using linea::capi::HandleKind;
using linea::capi::require;
using linea::capi::surface_of;
namespace model = linea::model;
namespace model_calls = linea::capi::model_calls;
namespace sweep = linea::sweep;

namespace {

void publish_diagnostics(std::vector<sweep::Diagnostic> items, linea_diagnostics* out) {
  auto list = std::make_unique<linea_diagnostics_t>();
  list->items = std::move(items);
  linea::capi::publish(std::move(list), HandleKind::diagnostics, out);
}

// The history entry `index` of the surface; Error(out_of_range) naming `index`.
const model::Entry& entry_of(const linea_surface_t& handle, std::size_t index) {
  return handle.model.entry(index);
}

void require_sweep(const model::Entry& entry, std::size_t index) {
  if (entry.kind != model::EntryKind::sweep)
    throw Error(Status::invalid_argument,
                "index: entry " + std::to_string(index) + " is not a sweep feature (see linea_feature_info.kind)");
}

// Fills the caller's params from a stored entry, its arrays in the handle's storage.
void fill_params(linea_surface_t& handle, const model::Entry& entry, const model::Applied& applied,
                 linea_sweep_params* out) {
  linea_params_storage& store = handle.params_storage;
  const sweep::FeatureParams& p = entry.params;
  store = linea_params_storage{};
  for (const auto& point : p.section.points) store.section_points.insert(store.section_points.end(), point.begin(), point.end());
  for (const auto& point : p.directrix.snap_curve)
    store.directrix_curve.insert(store.directrix_curve.end(), point.begin(), point.end());
  store.directrix = applied.vertices;
  for (const auto& q : p.scaling.portions)
    store.portions.push_back({q.start, q.law == sweep::PortionLaw::constant ? LINEA_PORTION_CONSTANT : LINEA_PORTION_MONOTONE,
                              q.k0, q.k1});
  linea_sweep_params c;
  std::memset(&c, 0, sizeof(c));
  c.struct_size = sizeof(c);
  c.feature_class = static_cast<linea_feature_class>(p.feature_class);
  c.section_points = store.section_points.empty() ? nullptr : store.section_points.data();
  c.section_point_count = p.section.points.size();
  c.section_kind = p.section.kind == sweep::SectionKind::polyline ? LINEA_SECTION_POLYLINE : LINEA_SECTION_CUBIC_BSPLINE;
  c.section_closed = p.section.closed ? 1 : 0;
  c.directrix = store.directrix.empty() ? nullptr : store.directrix.data();
  c.directrix_count = store.directrix.size();
  c.directrix_closed = p.directrix.closed ? 1 : 0;
  c.behaviour = static_cast<linea_behaviour>(p.scaling.behaviour);
  c.k = p.scaling.k;
  c.k0 = p.scaling.k0;
  c.k1 = p.scaling.k1;
  c.portions = store.portions.empty() ? nullptr : store.portions.data();
  c.portion_count = store.portions.size();
  c.alpha = p.scaling.alpha;
  c.scale_width = p.scaling.scale_width ? 1 : 0;
  c.scale_height = p.scaling.scale_height ? 1 : 0;
  c.insertion_level = p.insertion_level;
  c.crease_sharpness = p.crease_sharpness;
  c.directrix_curve = store.directrix_curve.empty() ? nullptr : store.directrix_curve.data();
  c.directrix_curve_count = p.directrix.snap_curve.size();
  c.snap_tolerance = p.directrix.snap_tolerance;
  *out = c;
}

// The call's message when the edited feature does not fit: how many, and the first in full.
std::string failure_message(const std::vector<sweep::Diagnostic>& items) {
  const sweep::Diagnostic& first = items.front();
  std::string message = first.parameter + ": " + first.message + " [" + sweep::code_name(first.code) + "]";
  if (items.size() > 1) message += " (and " + std::to_string(items.size() - 1) + " more; see the diagnostics)";
  return message;
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_surface_feature_count(linea_surface surface, size_t* count) {
  return model_calls::feature_count(surface, count);
}

LINEA_API linea_status linea_surface_feature_info(linea_surface surface, size_t index, linea_feature_info* info) {
  return guarded([&] {
    const auto& handle = surface_of(surface);
    const model::Entry& entry = entry_of(handle, index);
    const model::Applied& applied = handle.model.applied(index);
    model_calls::require_feature_info(info);
    linea_feature_info out;
    std::memset(&out, 0, sizeof(out));
    out.id = entry.id;
    out.kind = static_cast<linea_history_kind>(entry.kind);
    out.feature_class = entry.kind == model::EntryKind::sweep ? static_cast<linea_feature_class>(entry.params.feature_class)
                                                              : LINEA_FEATURE_RIB;
    out.state = static_cast<linea_entry_state>(applied.state);
    out.diagnostic_count = applied.diagnostics.size();
    out.vertex_count = entry.vertices.size();
    out.added_vertex_count = applied.edit.added_vertices.size();
    out.removed_vertex_count = applied.edit.removed_vertices.size();
    out.added_face_count = applied.edit.added_faces.size();
    out.removed_face_count = applied.edit.removed_faces.size();
    for (int c = 0; c < 3; ++c) out.position[c] = entry.position[c];
    out.sharpness = entry.sharpness;
    linea::capi::copy_out(info, out);
  });
}

LINEA_API linea_status linea_surface_feature_vertices(linea_surface surface, size_t index, int32_t* vertices,
                                                      size_t capacity) {
  return guarded([&] {
    const auto& handle = surface_of(surface);
    entry_of(handle, index);
    const std::vector<int32_t>& indices = handle.model.applied(index).vertices;
    require(vertices, "vertices");
    linea::capi::require_capacity(capacity, indices.size(), "capacity", "vertices");
    std::copy(indices.begin(), indices.end(), vertices);
  });
}

LINEA_API linea_status linea_surface_feature_params(linea_surface surface, size_t index, linea_sweep_params* params) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    const model::Entry& entry = entry_of(handle, index);
    require_sweep(entry, index);
    require(params, "params");
    fill_params(handle, entry, handle.model.applied(index), params);
  });
}

LINEA_API linea_status linea_surface_feature_diagnostics(linea_surface surface, size_t index,
                                                         linea_diagnostics* diagnostics) {
  return guarded([&] {
    const auto& handle = surface_of(surface);
    entry_of(handle, index);
    require(diagnostics, "diagnostics");
    std::vector<sweep::Diagnostic> items = handle.model.applied(index).diagnostics;
    if (handle.model.entry(index).kind == model::EntryKind::character_line)
      for (auto& d : items) d = linea::capi::charline_host_diagnostic(std::move(d));  // params.limiting, ...
    publish_diagnostics(std::move(items), diagnostics);
  });
}

LINEA_API linea_status linea_surface_feature_set_params(linea_surface surface, size_t index,
                                                        const linea_sweep_params* params,
                                                        linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    require_sweep(entry_of(handle, index), index);
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    // The diagnostics handle is made and registered before the edit, so that
    // nothing allocates once the surface has changed.
    linea::capi::PendingHandle<linea_diagnostics_t> list(
        diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr, HandleKind::diagnostics);
    std::vector<sweep::Diagnostic> found = handle.model.set_params(handle.surface, index, feature);
    if (!found.empty()) {
      const std::string message = failure_message(found);
      if (list.get()) list.get()->items = std::move(found);
      list.publish(diagnostics);
      throw Error(Status::invalid_argument, message);
    }
    list.publish(diagnostics);
  });
}

LINEA_API linea_status linea_surface_feature_suppress(linea_surface surface, size_t index, int32_t suppressed) {
  return model_calls::feature_suppress(surface, index, suppressed);
}

LINEA_API linea_status linea_surface_feature_delete(linea_surface surface, size_t index) {
  return model_calls::feature_delete(surface, index);
}

LINEA_API linea_status linea_surface_feature_move(linea_surface surface, size_t from, size_t to) {
  return model_calls::feature_move(surface, from, to);
}

LINEA_API linea_status linea_surface_move_vertex(linea_surface surface, int32_t vertex, const double* position) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    require(position, "position");
    handle.model.move_vertex(handle.surface, vertex, {position[0], position[1], position[2]});
  });
}

LINEA_API linea_status linea_surface_undo(linea_surface surface) { return model_calls::undo(surface); }

LINEA_API linea_status linea_surface_redo(linea_surface surface) { return model_calls::redo(surface); }

LINEA_API linea_status linea_surface_undo_count(linea_surface surface, size_t* undo_count, size_t* redo_count) {
  return model_calls::undo_count(surface, undo_count, redo_count);
}

LINEA_API linea_status linea_surface_save_model(linea_surface surface, const char* path) {
  return model_calls::save_model(surface, path, model::save_model);
}

LINEA_API linea_status linea_surface_create_from_model(const char* path, linea_surface* out) {
  return model_calls::create_from_model(path, out, model::load_model, HandleKind::surface);
}

}  // extern "C"
