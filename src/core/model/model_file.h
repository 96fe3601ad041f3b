// The model file: the base mesh and the feature history as JSON with a version field (docs/feature-model.md).
#pragma once

#include <memory>
#include <string>

#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"

namespace linea::model {

constexpr int model_file_version = 1;

// The text of the model file of `model`, or of `current` with an empty
// history when the model has not started recording. The same model always
// gives the same bytes (shortest round-trip numbers, fixed key order), so
// save -> load -> save is byte-identical.
std::string model_to_text(const FeatureModel& model, const subdiv::Surface& current);
void save_model(const FeatureModel& model, const subdiv::Surface& current, const std::string& path);

struct LoadedModel {
  FeatureModel model;
  std::unique_ptr<subdiv::Surface> surface;  // the regenerated surface
};

// Throws Error(parse_error) naming the field ("features[2].scaling.k: ..."),
// Error(unsupported) for another version, Error(io_error) for an unreadable
// file; the base mesh is validated like any mesh (its errors say "base: ...").
LoadedModel parse_model(const std::string& text, const std::string& source);
LoadedModel load_model(const std::string& path);

}  // namespace linea::model
