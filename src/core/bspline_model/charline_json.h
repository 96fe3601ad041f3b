// A recorded character line's fields in a model file, shared by the B-spline and the surface model files.
#pragma once

#include <string>

#include "core/bspline_model/charline_params.h"
#include "core/io/json_fields.h"

namespace linea::bspline_model {

// Appends the line's fields to an entry object, in their fixed order:
// targets, limiting, law, target_points, limiting_points, tangency,
// relaxation, adaptive_epsilon, max_steps, knots_auto, sliding,
// target_accuracy, twist_start, twist_end (docs/feature-model.md).
void add_charline_fields(io::Json& entry, const CharlineParams& params);

// Reads them back from the entry at `path` ("features[2]"), then checks
// them (check_params): Error(parse_error) naming the field, e.g.
// "SOURCE: features[2].relaxation: must be in [0, 0.5)".
CharlineParams read_charline_fields(const io::JsonFields& r, const io::Json& entry, const std::string& path);

}  // namespace linea::bspline_model
