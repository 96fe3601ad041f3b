// C entry points for B-spline surface analysis and pictures: exact curvature and light-line
// fields, light-line polylines, statistics of a parameter rectangle and headless PNG rendering.
#include <linea/linea.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "capi/analysis_support.h"
#include "capi/handles.h"
#include "core/analysis/field_values.h"
#include "core/analysis/light_lines.h"
#include "core/bspline/tessellation.h"
#include "core/render/rasteriser.h"

using linea::Error;
using linea::Status;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;
namespace analysis = linea::analysis;
namespace bspline = linea::bspline;
namespace render = linea::render;

namespace {

// The light-line or curvature field of the options, checked. Deviation is
// refused first: the other checks would ask for a reference it cannot use.
analysis::FieldSpec bspline_spec(const linea_field_options* options) {
  if (options != nullptr && linea::capi::enum_value(options->field) == LINEA_FIELD_DEVIATION)
    throw Error(Status::invalid_argument,
                "options.field: DEVIATION is measured on subdivision surfaces only");
  const linea_field_options o = linea::capi::checked_field_options(options);
  return linea::capi::field_spec(linea::capi::enum_value(o.field), o.light_point,
                                 o.light_direction, o.eye);
}

// Edges of the control net (rows along u and along v), for the wireframe overlay.
render::Wireframe control_net(const bspline::BSplineSurface& s) {
  render::Wireframe wire;
  for (const bspline::Vec3& p : s.control_points())
    wire.positions.insert(wire.positions.end(), p.begin(), p.end());
  for (int i = 0; i < s.count_u(); ++i)
    for (int j = 0; j < s.count_v(); ++j) {
      if (i + 1 < s.count_u()) {
        wire.edges.push_back(s.index(i, j));
        wire.edges.push_back(s.index(i + 1, j));
      }
      if (j + 1 < s.count_v()) {
        wire.edges.push_back(s.index(i, j));
        wire.edges.push_back(s.index(i, j + 1));
      }
    }
  return wire;
}

void require_in(double value, double start, double end, const char* parameter) {
  linea::capi::require_finite(value, parameter);
  if (value < start || value > end)
    throw Error(Status::out_of_range, std::string(parameter) + ": " + std::to_string(value) +
                                          " is outside the domain [" + std::to_string(start) +
                                          ", " + std::to_string(end) + "]");
}

// Parameter a of `count` uniform samples on [start, end], exact at both ends.
double sample_at(int32_t a, int32_t count, double start, double end) {
  if (a == count - 1) return end;
  return start + (end - start) * (static_cast<double>(a) / (count - 1));
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_bspline_curvature(linea_bspline surface, double u, double v,
                                               double* k1, double* k2, double* direction1,
                                               double* direction2) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    if (!k1 && !k2 && !direction1 && !direction2)
      throw Error(Status::invalid_argument,
                  "k1, k2, direction1, direction2: all are NULL; pass at least one");
    const bspline::Curvature k = s.curvature(u, v);
    if (k1) *k1 = k.k1;
    if (k2) *k2 = k.k2;
    for (std::size_t c = 0; c < 3; ++c) {
      if (direction1) direction1[c] = k.direction1[c];
      if (direction2) direction2[c] = k.direction2[c];
    }
  });
}

LINEA_API linea_status linea_bspline_field_values(linea_bspline surface,
                                                  const linea_field_options* options,
                                                  int32_t samples_u, int32_t samples_v,
                                                  double* values, size_t capacity) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    const analysis::FieldSpec spec = bspline_spec(options);
    linea::capi::require_samples(samples_u, "samples_u");
    linea::capi::require_samples(samples_v, "samples_v");
    require(values, "values");
    const std::size_t n = static_cast<std::size_t>(samples_u) * static_cast<std::size_t>(samples_v);
    require_capacity(capacity, n, "capacity", "values");
    std::vector<double> field(n);
    for (int32_t a = 0; a < samples_u; ++a) {
      const double u = sample_at(a, samples_u, s.u_start(), s.u_end());
      for (int32_t b = 0; b < samples_v; ++b)
        field[static_cast<std::size_t>(a) * static_cast<std::size_t>(samples_v) +
              static_cast<std::size_t>(b)] =
            analysis::bspline_field_value(s, spec, u, sample_at(b, samples_v, s.v_start(), s.v_end()));
    }
    std::copy(field.begin(), field.end(), values);
  });
}

LINEA_API linea_status linea_bspline_light_lines(linea_bspline surface,
                                                 const linea_field_options* options,
                                                 int32_t samples, double value,
                                                 size_t* point_count, size_t* line_count,
                                                 double* points, size_t point_capacity,
                                                 int32_t* line_sizes, int32_t* closed,
                                                 size_t line_capacity) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    const analysis::FieldSpec spec = bspline_spec(options);
    linea::capi::require_samples(samples, "samples");
    linea::capi::require_finite(value, "value");
    require(point_count, "point_count");
    require(line_count, "line_count");
    const bspline::SurfaceSampling sampling = bspline::tessellate(s, samples, samples);
    const std::vector<double> field = analysis::bspline_field_values(s, spec, sampling);
    const auto lines = analysis::level_set(sampling.mesh, field, value);
    linea::capi::write_polylines(lines, point_count, line_count, points, point_capacity,
                                 line_sizes, closed, line_capacity);
  });
}

LINEA_API linea_status linea_bspline_field_statistics(linea_bspline surface,
                                                      const linea_field_options* options,
                                                      double u0, double u1, double v0, double v1,
                                                      int32_t samples,
                                                      linea_field_statistics* statistics) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    const analysis::FieldSpec spec = bspline_spec(options);
    require_in(u0, s.u_start(), s.u_end(), "u0");
    require_in(u1, s.u_start(), s.u_end(), "u1");
    require_in(v0, s.v_start(), s.v_end(), "v0");
    require_in(v1, s.v_start(), s.v_end(), "v1");
    if (u1 < u0) throw Error(Status::invalid_argument, "u1: is smaller than u0");
    if (v1 < v0) throw Error(Status::invalid_argument, "v1: is smaller than v0");
    linea::capi::require_samples(samples, "samples");
    linea::capi::require_statistics_struct(statistics);
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(samples) * static_cast<std::size_t>(samples));
    for (int32_t a = 0; a < samples; ++a)
      for (int32_t b = 0; b < samples; ++b)
        values.push_back(analysis::bspline_field_value(s, spec, sample_at(a, samples, u0, u1),
                                                       sample_at(b, samples, v0, v1)));
    linea::capi::write_statistics(values, statistics);
  });
}

LINEA_API linea_status linea_bspline_render_png(linea_bspline surface,
                                                const linea_render_options* options,
                                                int32_t samples, const char* path) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    require(path, "path");
    if (*path == '\0') throw Error(Status::invalid_argument, "path: must not be empty");
    // Refused before the other checks, which would ask for a reference first.
    if (options != nullptr && linea::capi::enum_value(options->field) == LINEA_FIELD_DEVIATION)
      throw Error(Status::invalid_argument,
                  "options.field: DEVIATION is measured on subdivision surfaces only");
    const linea_render_options o = linea::capi::checked_render_options(options);
    linea::capi::require_samples(samples, "samples");
    bspline::SurfaceSampling sampling = bspline::tessellate(s, samples, samples);
    render::Scene scene;
    scene.mesh = sampling.mesh;
    if (o.wireframe != 0) scene.wireframe = control_net(s);
    const auto field = [&](const analysis::FieldSpec* spec) {
      return analysis::bspline_field_values(s, *spec, sampling);
    };
    linea::capi::render_scene_png(std::move(scene), o, field, path);
  });
}

}  // extern "C"
