// Shared checks and plumbing of the analysis entry points: options, field specs, polylines, pictures.
#pragma once

#include <linea/linea.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/field_values.h"
#include "core/analysis/light_lines.h"
#include "core/render/rasteriser.h"
#include "core/subdiv/surface.h"

namespace linea::capi {

void require_finite(double value, const std::string& parameter);
std::array<double, 3> finite_vector(const double (&v)[3], const std::string& parameter);

// Throws Error(out_of_range) naming `parameter` unless `level` is held by `s`.
void require_level(const subdiv::Surface& s, int32_t level, const std::string& parameter);
// -1 means the highest level held; anything else must be held.
int32_t held_level(const subdiv::Surface& s, int32_t level, const std::string& parameter);
// Throws Error(invalid_argument) naming `parameter` unless 2 <= samples <= 4096.
void require_samples(int32_t samples, const char* parameter);

// The caller's options, checked, with defaults for NULL and for the members
// an older, smaller struct lacks.
linea_render_options checked_render_options(const linea_render_options* options);
linea_field_options checked_field_options(const linea_field_options* options);

// The core description of a light-line or curvature field (not DEVIATION).
analysis::FieldSpec field_spec(int32_t field, const double (&light_point)[3],
                               const double (&light_direction)[3], const double (&eye)[3]);

// Deviation of the limit points of `level` of `s` to level `reference_level`
// (-1: highest) of `reference`; the parameter names go into messages.
std::vector<double> deviation_values(const subdiv::Surface& s, int32_t level,
                                     linea_surface reference, int32_t reference_level,
                                     const char* reference_name, const char* level_name);

// The field of linea_field_options on a level of a subdivision surface.
std::vector<double> surface_field(const subdiv::Surface& s, int32_t level,
                                  const linea_field_options& o);

// The two-call polyline output of the light-line calls: counts always (when
// the call succeeds), buffers when given; checks everything before writing.
void write_polylines(const std::vector<analysis::LevelPolyline>& lines, size_t* point_count,
                     size_t* line_count, double* points, size_t point_capacity,
                     int32_t* line_sizes, int32_t* closed, size_t line_capacity);

// Summarises `values` into the caller's struct (its struct_size checked).
void write_statistics(const std::vector<double>& values, linea_field_statistics* statistics);
// Throws unless the output struct's struct_size is usable; call before any work.
void require_statistics_struct(const linea_field_statistics* statistics);

// Computes the field for the drawn mesh's vertices once the camera is final.
using SceneField = std::function<std::vector<double>(const analysis::FieldSpec* spec)>;

// Frames the camera, fills the field (spec is NULL for DEVIATION), draws
// light lines, renders and writes the PNG: shared by both kinds of surface.
void render_scene_png(render::Scene scene, const linea_render_options& o,
                      const SceneField& field_values, const char* path);

}  // namespace linea::capi
