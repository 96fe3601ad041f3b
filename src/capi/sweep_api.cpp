// C entry points for sweep-like features: parameters, checks, insertion and its diagnostics.
#include <linea/linea.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "capi/handles.h"
#include "capi/sweep_params.h"
#include "core/error_text.h"
#include "core/sweep/checks.h"
#include "core/sweep/insertion.h"
#include "core/sweep/generated_pattern.h"
#include "core/sweep/pattern.h"

using linea::Error;
using linea::Status;
using linea::capi::diagnostics_of;
using linea::capi::guarded;
using linea::capi::HandleKind;
using linea::capi::PendingHandle;
using linea::capi::require;
using linea::capi::surface_of;
namespace sweep = linea::sweep;

namespace {

void publish_diagnostics(std::vector<sweep::Diagnostic> items, linea_diagnostics* out) {
  auto list = std::make_unique<linea_diagnostics_t>();
  list->items = std::move(items);
  linea::capi::publish(std::move(list), HandleKind::diagnostics, out);
}

// The edit handle of one insertion, made from the prepared insertion before
// the surface changes: the edit as it will be, with the positions and loops
// of what it adds. The commit only sets the time.
int32_t directrix_embedding(sweep::DirectrixEmbedding embedding) {
  switch (embedding) {
    case sweep::DirectrixEmbedding::snapped: return LINEA_DIRECTRIX_SNAPPED;
    case sweep::DirectrixEmbedding::cut: return LINEA_DIRECTRIX_CUT;
    case sweep::DirectrixEmbedding::refined: return LINEA_DIRECTRIX_REFINED;
    case sweep::DirectrixEmbedding::vertex_path: break;
  }
  return LINEA_DIRECTRIX_VERTEX_PATH;
}

std::unique_ptr<linea_edit_t> make_edit(const sweep::InsertionResult& result, sweep::AddedGeometry added) {
  auto edit = std::make_unique<linea_edit_t>();
  edit->edit = result.edit;
  edit->added_positions = std::move(added.positions);
  edit->added_loops = std::move(added.loops);
  edit->influence_faces = result.influence_faces;
  edit->insert_ms = result.insert_ms;
  edit->insertion_level = result.insertion_level;
  edit->directrix_embedding = directrix_embedding(result.embedding);
  return edit;
}

// The call's message when checks fail: how many, and the first in full.
std::string failure_message(const std::vector<sweep::Diagnostic>& items) {
  const sweep::Diagnostic& first = items.front();
  std::string message = first.parameter + ": " + first.message + " [" + sweep::code_name(first.code) + "]";
  if (items.size() > 1) message += " (and " + std::to_string(items.size() - 1) + " more; see the diagnostics)";
  return message;
}

// Inserts a pattern; publishes one edit per member, or every failure. Every
// handle is made and registered before the surface changes, and the commit
// after which nothing may fail is the one edit of the control mesh.
void insert_and_publish_pattern(linea_surface_t& handle, const sweep::FeatureParams& feature,
                                const std::vector<sweep::DirectrixParams>& selections, linea_edit* edits,
                                linea_diagnostics* diagnostics) {
  linea::subdiv::Surface& s = handle.surface;
  // The history entries are made on the surface before the pattern.
  linea::model::FeatureModel::PreparedPattern entries = handle.model.prepare_pattern(s, feature, selections);
  sweep::PreparedPattern prepared = sweep::prepare_pattern_insertion(s, feature, selections);
  std::vector<sweep::InsertionResult>& insertions = prepared.result.insertions;
  if (!prepared.result.diagnostics.empty()) {
    const std::string message = failure_message(prepared.result.diagnostics);
    if (diagnostics) publish_diagnostics(std::move(prepared.result.diagnostics), diagnostics);
    throw Error(Status::invalid_argument, message);
  }
  std::vector<PendingHandle<linea_edit_t>> edit_handles(edits ? selections.size() : 0);
  for (std::size_t k = 0; k < edit_handles.size(); ++k)
    edit_handles[k] = PendingHandle<linea_edit_t>(make_edit(insertions[k], std::move(prepared.added[k])), HandleKind::edit);
  PendingHandle<linea_diagnostics_t> list(diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr,
                                          HandleKind::diagnostics);
  sweep::commit_pattern_insertion(s, prepared);  // throws only before the surface changes
  handle.model.commit_pattern(std::move(entries), insertions);  // one entry per member, with its edit
  for (std::size_t k = 0; k < edit_handles.size(); ++k) edit_handles[k].publish(&edits[k]);
  list.publish(diagnostics);
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_sweep_params_init(linea_sweep_params* params) {
  return guarded([&] {
    require(params, "params");
    std::memset(params, 0, sizeof(*params));
    params->struct_size = sizeof(*params);
    params->feature_class = LINEA_FEATURE_RIB;
    params->section_kind = LINEA_SECTION_POLYLINE;
    params->behaviour = LINEA_BEHAVIOUR_CONSTANT;
    params->k = params->k0 = params->k1 = 1.0;
    params->alpha = 1.0;
    params->scale_width = params->scale_height = 1;
    params->insertion_level = -1;
  });
}

LINEA_API linea_status linea_surface_check_sweep(linea_surface surface,
                                                 const linea_sweep_params* params,
                                                 linea_diagnostics* diagnostics) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(diagnostics, "diagnostics");
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    // The insertion's own preparation, which changes nothing: beyond the
    // parameter checks it snaps or cuts a directrix curve, builds level k,
    // and finds whether the section fits the 1-ring, the 2-ring or neither,
    // so the check refuses exactly what the insertion would.
    publish_diagnostics(std::move(sweep::prepare_insertion(s, feature).result.diagnostics), diagnostics);
  });
}

LINEA_API linea_status linea_surface_insert_sweep(linea_surface surface,
                                                  const linea_sweep_params* params,
                                                  linea_edit* edit, linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    auto& s = handle.surface;
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    linea::model::FeatureModel::PreparedSweep prepared = handle.model.prepare_sweep(s, feature);
    sweep::InsertionResult& result = prepared.insertion.result;
    if (!result.diagnostics.empty()) {
      const std::string message = failure_message(result.diagnostics);
      if (diagnostics) publish_diagnostics(std::move(result.diagnostics), diagnostics);
      throw Error(Status::invalid_argument, message);
    }
    // The outputs are made and registered before the surface changes; after
    // the commit nothing allocates.
    PendingHandle<linea_edit_t> edit_handle(
        edit ? make_edit(result, sweep::added_geometry(prepared.insertion)) : nullptr, HandleKind::edit);
    PendingHandle<linea_diagnostics_t> list(diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr,
                                            HandleKind::diagnostics);
    handle.model.commit_sweep(s, prepared);  // recorded in the history; throws only before any change
    if (edit_handle.get()) edit_handle.get()->insert_ms = prepared.insertion.result.insert_ms;
    edit_handle.publish(edit);
    list.publish(diagnostics);
  });
}

LINEA_API linea_status linea_surface_insert_sweep_pattern(
    linea_surface surface, const linea_sweep_params* params, const int32_t* directrices,
    const size_t* directrix_counts, const int32_t* directrix_closed, size_t selection_count,
    linea_edit* edits, linea_diagnostics* diagnostics) {
  return guarded([&] {
    surface_of(surface);
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    if (selection_count == 0 || selection_count > (std::size_t{1} << 20))
      throw Error(Status::invalid_argument, "selection_count: must be between 1 and 1048576");
    require(directrix_counts, "directrix_counts");
    require(directrices, "directrices");
    std::vector<sweep::DirectrixParams> selections(selection_count);
    std::size_t offset = 0;
    for (std::size_t k = 0; k < selection_count; ++k) {
      if (directrix_counts[k] > (std::size_t{1} << 26))
        throw Error(Status::invalid_argument, "directrix_counts[" + std::to_string(k) + "]: too large");
      selections[k].vertices.assign(directrices + offset, directrices + offset + directrix_counts[k]);
      selections[k].closed = directrix_closed != nullptr && directrix_closed[k] != 0;
      offset += directrix_counts[k];
    }
    insert_and_publish_pattern(surface_of(surface), feature, selections, edits, diagnostics);
  });
}

LINEA_API linea_status linea_pattern_transform_init(linea_pattern_transform* transform) {
  return guarded([&] {
    require(transform, "transform");
    std::memset(transform, 0, sizeof(*transform));
    transform->struct_size = sizeof(*transform);
    transform->kind = LINEA_PATTERN_TRANSLATION;
    transform->axis_direction[2] = 1.0;
  });
}

LINEA_API linea_status linea_surface_insert_sweep_generated_pattern(
    linea_surface surface, const linea_sweep_params* params, int32_t count,
    const linea_pattern_transform* transform, linea_edit* edits, linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& s = surface_of(surface).surface;
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    require(transform, "transform");
    if (transform->struct_size < sizeof(linea_pattern_transform) || transform->struct_size > (std::size_t{1} << 16))
      throw Error(Status::invalid_argument, "transform.struct_size: set it with linea_pattern_transform_init()");
    const int32_t kind = linea::capi::enum_value(transform->kind);
    if (kind != LINEA_PATTERN_TRANSLATION && kind != LINEA_PATTERN_ROTATION)
      throw Error(Status::invalid_argument, "transform.kind: not a linea_pattern_kind");
    sweep::PatternTransform t;
    t.kind = kind == LINEA_PATTERN_ROTATION ? sweep::PatternTransform::Kind::rotation
                                            : sweep::PatternTransform::Kind::translation;
    for (int c = 0; c < 3; ++c) {
      t.step[c] = transform->step[c];
      t.axis_point[c] = transform->axis_point[c];
      t.axis_direction[c] = transform->axis_direction[c];
    }
    t.angle = transform->angle;
    for (double value : {t.step[0], t.step[1], t.step[2], t.axis_point[0], t.axis_point[1], t.axis_point[2],
                         t.axis_direction[0], t.axis_direction[1], t.axis_direction[2], t.angle})
      if (!std::isfinite(value)) throw Error(Status::invalid_argument, "transform: every value must be finite");
    if (t.kind == sweep::PatternTransform::Kind::rotation &&
        t.axis_direction[0] == 0 && t.axis_direction[1] == 0 && t.axis_direction[2] == 0)
      throw Error(Status::invalid_argument, "transform.axis_direction: must not be zero");
    if (count < 1) throw Error(Status::invalid_argument, "count: must be at least 1");
    std::vector<sweep::DirectrixParams> selections;
    try {
      selections = sweep::generate_pattern_selections(s.control_mesh(), feature.directrix, count, t);
    } catch (const Error& error) {
      const std::string text = error.what();
      std::vector<sweep::Diagnostic> found{{sweep::DiagnosticCode::feature_not_buildable,
                                            linea::message_parameter(text, "pattern"), linea::message_sentence(text)}};
      const std::string message = failure_message(found);
      if (diagnostics) publish_diagnostics(std::move(found), diagnostics);
      throw Error(Status::invalid_argument, message);
    }
    insert_and_publish_pattern(surface_of(surface), feature, selections, edits, diagnostics);
  });
}

LINEA_API linea_status linea_diagnostics_count(linea_diagnostics diagnostics, size_t* count) {
  return guarded([&] {
    const auto& list = diagnostics_of(diagnostics);
    require(count, "count");
    *count = list.items.size();
  });
}

LINEA_API linea_status linea_diagnostics_get(linea_diagnostics diagnostics, size_t index,
                                             int32_t* code, const char** parameter,
                                             const char** message) {
  return guarded([&] {
    const auto& list = diagnostics_of(diagnostics);
    if (index >= list.items.size()) {
      throw Error(Status::out_of_range, "index: " + std::to_string(index) + " is past the " +
                                            std::to_string(list.items.size()) + " diagnostics");
    }
    const sweep::Diagnostic& d = list.items[index];
    if (code) *code = static_cast<int32_t>(d.code);
    if (parameter) *parameter = d.parameter.c_str();
    if (message) *message = d.message.c_str();
  });
}

LINEA_API const char* linea_diagnostic_code_name(int32_t code) {
  return sweep::code_name(static_cast<sweep::DiagnosticCode>(code));
}

LINEA_API void linea_diagnostics_release(linea_diagnostics diagnostics) {
  if (diagnostics == nullptr) return;
  guarded([&] {
    diagnostics_of(diagnostics);
    linea::capi::unregister_handle(diagnostics);
    delete diagnostics;
  });
}

}  // extern "C"
