// C entry points for sweep-like features: parameters, checks, insertion and its diagnostics.
#include <linea/linea.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "capi/handles.h"
#include "capi/sweep_params.h"
#include "core/sweep/checks.h"
#include "core/sweep/insertion.h"
#include "core/sweep/generated_pattern.h"
#include "core/sweep/pattern.h"

using linea::Error;
using linea::Status;
using linea::capi::diagnostics_of;
using linea::capi::guarded;
using linea::capi::HandleKind;
using linea::capi::require;
using linea::capi::surface_of;
namespace sweep = linea::sweep;

namespace {

void publish_diagnostics(std::vector<sweep::Diagnostic> items, linea_diagnostics* out) {
  auto list = std::make_unique<linea_diagnostics_t>();
  list->items = std::move(items);
  linea::capi::publish(std::move(list), HandleKind::diagnostics, out);
}

// The edit handle of one insertion, with the added positions and loops read off the surface.
std::unique_ptr<linea_edit_t> make_edit(const linea::subdiv::Surface& s, sweep::InsertionResult result) {
  auto edit = std::make_unique<linea_edit_t>();
  const auto& mesh = s.control_mesh();
  for (int32_t v : result.edit.added_vertices) edit->added_positions.push_back(mesh.position(v));
  for (int32_t f : result.edit.added_faces) edit->added_loops.push_back(mesh.face(f));
  edit->edit = std::move(result.edit);
  edit->influence_faces = result.influence_faces;
  edit->insert_ms = result.insert_ms;
  return edit;
}

// The call's message when checks fail: how many, and the first in full.
std::string failure_message(const std::vector<sweep::Diagnostic>& items) {
  const sweep::Diagnostic& first = items.front();
  std::string message = first.parameter + ": " + first.message + " [" + sweep::code_name(first.code) + "]";
  if (items.size() > 1) message += " (and " + std::to_string(items.size() - 1) + " more; see the diagnostics)";
  return message;
}

// Inserts a pattern; publishes one edit per member, or every failure.
void insert_and_publish_pattern(linea_surface_t& handle, const sweep::FeatureParams& feature,
                                const std::vector<sweep::DirectrixParams>& selections, linea_edit* edits,
                                linea_diagnostics* diagnostics) {
  linea::subdiv::Surface& s = handle.surface;
  // The history entries are made on the surface before the pattern.
  linea::model::FeatureModel::PreparedPattern prepared = handle.model.prepare_pattern(s, feature, selections);
  sweep::PatternResult result = sweep::insert_pattern(s, feature, selections);
  if (!result.diagnostics.empty()) {
    const std::string message = failure_message(result.diagnostics);
    if (diagnostics) publish_diagnostics(std::move(result.diagnostics), diagnostics);
    throw Error(Status::invalid_argument, message);
  }
  handle.model.commit_pattern(std::move(prepared), result.insertions);  // one entry per member, with its edit
  if (edits) {
    const std::size_t first = handle.model.size() - selections.size();
    for (std::size_t k = 0; k < selections.size(); ++k) result.insertions[k].edit = handle.model.applied(first + k).edit;
    for (std::size_t k = 0; k < selections.size(); ++k)
      linea::capi::publish(make_edit(s, std::move(result.insertions[k])), HandleKind::edit, &edits[k]);
  }
  if (diagnostics) publish_diagnostics({}, diagnostics);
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
    if (feature.insertion_level > 0) {
      // A level-k directrix refers to level k, which exists only once built:
      // a trial insertion on a copy checks it (level-k insertion replaces the
      // whole control mesh anyway, so the copy costs no more than the insertion).
      linea::subdiv::Surface trial(s);
      publish_diagnostics(sweep::insert_feature(trial, feature).diagnostics, diagnostics);
      return;
    }
    publish_diagnostics(sweep::check_feature(feature, s.control_mesh()), diagnostics);
  });
}

LINEA_API linea_status linea_surface_insert_sweep(linea_surface surface,
                                                  const linea_sweep_params* params,
                                                  linea_edit* edit, linea_diagnostics* diagnostics) {
  return guarded([&] {
    auto& handle = surface_of(surface);
    auto& s = handle.surface;
    const sweep::FeatureParams feature = linea::capi::to_feature_params(params);
    auto result_list = diagnostics ? std::make_unique<linea_diagnostics_t>() : nullptr;
    sweep::InsertionResult result = handle.model.insert_sweep(s, feature);  // recorded in the history
    if (!result.diagnostics.empty()) {
      const std::string message = failure_message(result.diagnostics);
      if (result_list) {
        result_list->items = std::move(result.diagnostics);
        linea::capi::publish(std::move(result_list), HandleKind::diagnostics, diagnostics);
      }
      throw Error(Status::invalid_argument, message);
    }
    if (edit) {
      result.edit = handle.model.applied(handle.model.size() - 1).edit;  // the history keeps the edit
      linea::capi::publish(make_edit(s, std::move(result)), HandleKind::edit, edit);
    }
    if (result_list) linea::capi::publish(std::move(result_list), HandleKind::diagnostics, diagnostics);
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
      const auto colon = text.find(": ");
      std::vector<sweep::Diagnostic> found{{sweep::DiagnosticCode::feature_not_buildable, text.substr(0, colon),
                                            colon == std::string::npos ? text : text.substr(colon + 2)}};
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
