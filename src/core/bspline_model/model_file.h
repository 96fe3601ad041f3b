// The B-spline model file: the base surface and the character-line history as JSON with a version field.
#pragma once

#include <memory>
#include <string>

#include "core/bspline/bspline_surface.h"
#include "core/bspline_model/bspline_model.h"

namespace linea::bspline_model {

constexpr const char* model_file_format = "linea-bspline-model";
constexpr int model_file_version = 1;

// The text of the model file of `model`, or of `current` with an empty
// history when the model has not started recording. The same model always
// gives the same bytes (shortest round-trip numbers, fixed key order), so
// save -> load -> save is byte-identical.
std::string model_to_text(const BSplineModel& model, const bspline::BSplineSurface& current);
void save_model(const BSplineModel& model, const bspline::BSplineSurface& current, const std::string& path);

struct LoadedModel {
  BSplineModel model;
  std::unique_ptr<bspline::BSplineSurface> surface;  // the regenerated surface
};

// Throws Error(parse_error) naming the field ("features[2].relaxation: ..."),
// Error(unsupported) for another version, Error(io_error) for an unreadable
// file; the base surface is validated like any B-spline ("base: ...").
LoadedModel parse_model(const std::string& text, const std::string& source);
LoadedModel load_model(const std::string& path);

}  // namespace linea::bspline_model
