// C entry points for surface analysis and pictures: limit curvature, fields, light lines,
// deviation, statistics and headless PNG rendering of subdivision surfaces.
#include <linea/linea.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "capi/analysis_support.h"
#include "capi/handles.h"
#include "core/analysis/field_values.h"
#include "core/analysis/light_lines.h"
#include "core/analysis/limit_curvature.h"
#include "core/render/camera.h"
#include "core/render/rasteriser.h"

using linea::Error;
using linea::Status;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;
using linea::capi::require_level;
using linea::capi::surface_of;
namespace analysis = linea::analysis;
namespace render = linea::render;
namespace subdiv = linea::subdiv;

namespace {

// Unique edges of the control mesh, for the wireframe overlay.
render::Wireframe control_wireframe(const subdiv::Surface& s) {
  const linea::mesh::MeshData control = s.level_mesh_data(0);
  render::Wireframe wire;
  wire.positions = control.positions;
  std::set<std::pair<int32_t, int32_t>> seen;
  std::size_t start = 0;
  for (const int32_t size : control.face_sizes) {
    for (int32_t i = 0; i < size; ++i) {
      int32_t a = control.face_vertices[start + static_cast<std::size_t>(i)];
      int32_t b = control.face_vertices[start + static_cast<std::size_t>((i + 1) % size)];
      if (a > b) std::swap(a, b);
      if (seen.insert({a, b}).second) {
        wire.edges.push_back(a);
        wire.edges.push_back(b);
      }
    }
    start += static_cast<std::size_t>(size);
  }
  return wire;
}

// Curvature samples of every vertex of a level, after the shared checks.
std::vector<analysis::CurvatureSample> vertex_curvature(const subdiv::Surface& s, int32_t level,
                                                        std::size_t capacity) {
  const std::size_t needed = s.level_vertex_count(level);
  require_capacity(capacity, needed, "capacity", "vertices");
  const analysis::LimitCurvature curvature(s, level);
  std::vector<analysis::CurvatureSample> samples = curvature.at_vertices();
  if (samples.size() != needed)
    throw Error(Status::internal_error, "limit curvature: vertex count mismatch");
  return samples;
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_surface_limit_curvature(linea_surface surface, int32_t level,
                                                     double* gaussian, double* mean,
                                                     size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    if (!gaussian && !mean)
      throw Error(Status::invalid_argument, "gaussian, mean: both are NULL; pass at least one");
    // Computed in full before anything is written, so that a failure writes nothing.
    const auto samples = vertex_curvature(s, level, capacity);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (gaussian) gaussian[i] = samples[i].gaussian;
      if (mean) mean[i] = samples[i].mean;
    }
  });
}

LINEA_API linea_status linea_surface_limit_principal(linea_surface surface, int32_t level,
                                                     double* k1, double* k2, double* direction1,
                                                     double* direction2, size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    if (!k1 && !k2 && !direction1 && !direction2)
      throw Error(Status::invalid_argument,
                  "k1, k2, direction1, direction2: all are NULL; pass at least one");
    const auto samples = vertex_curvature(s, level, capacity);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (k1) k1[i] = samples[i].k1;
      if (k2) k2[i] = samples[i].k2;
      for (std::size_t c = 0; c < 3; ++c) {
        if (direction1) direction1[3 * i + c] = samples[i].direction1[c];
        if (direction2) direction2[3 * i + c] = samples[i].direction2[c];
      }
    }
  });
}

LINEA_API linea_status linea_render_options_init(linea_render_options* options) {
  return guarded([&] {
    require(options, "options");
    std::memset(static_cast<void*>(options), 0, sizeof(*options));
    options->struct_size = sizeof(*options);
    options->width = 800;
    options->height = 600;
    options->level = -1;
    options->field = LINEA_FIELD_NONE;
    options->range = 0.0;
    options->stripes = 0;
    options->light_direction[2] = 1.0;
    options->wireframe = 0;
    options->auto_frame = 1;
    const render::Camera camera;
    for (int i = 0; i < 3; ++i) {
      options->camera_position[i] = camera.position[static_cast<std::size_t>(i)];
      options->camera_target[i] = camera.target[static_cast<std::size_t>(i)];
      options->camera_up[i] = camera.up[static_cast<std::size_t>(i)];
    }
    options->field_of_view = camera.field_of_view_degrees;
    options->reference = nullptr;
    options->reference_level = -1;
    options->lines = 0;
  });
}

LINEA_API linea_status linea_surface_render_png(linea_surface surface,
                                                const linea_render_options* options,
                                                const char* path) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(path, "path");
    if (*path == '\0') throw Error(Status::invalid_argument, "path: must not be empty");
    const linea_render_options o = linea::capi::checked_render_options(options);
    const int32_t level = linea::capi::held_level(s, o.level, "options.level");
    if (linea::capi::enum_value(o.field) == LINEA_FIELD_DEVIATION) {
      const auto& r = surface_of(o.reference, "options.reference").surface;
      linea::capi::held_level(r, o.reference_level, "options.reference_level");
    }

    // The drawn mesh: the level's faces on its limit points.
    render::Scene scene;
    scene.mesh = analysis::limit_level_mesh(s, level);
    if (o.wireframe != 0) scene.wireframe = control_wireframe(s);
    const auto field = [&](const analysis::FieldSpec* spec) {
      if (spec == nullptr)
        return linea::capi::deviation_values(s, level, o.reference, o.reference_level,
                                             "options.reference", "options.reference_level");
      return analysis::limit_field_values(s, level, *spec);
    };
    linea::capi::render_scene_png(std::move(scene), o, field, path);
  });
}

LINEA_API linea_status linea_field_options_init(linea_field_options* options) {
  return guarded([&] {
    require(options, "options");
    std::memset(static_cast<void*>(options), 0, sizeof(*options));
    options->struct_size = sizeof(*options);
    options->field = LINEA_FIELD_GAUSSIAN;
    options->light_direction[2] = 1.0;
    const render::Camera camera;
    for (int i = 0; i < 3; ++i) options->eye[i] = camera.position[static_cast<std::size_t>(i)];
    options->reference = nullptr;
    options->reference_level = -1;
  });
}

LINEA_API linea_status linea_surface_field_values(linea_surface surface, int32_t level,
                                                  const linea_field_options* options,
                                                  double* values, size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    const linea_field_options o = linea::capi::checked_field_options(options);
    require(values, "values");
    require_capacity(capacity, s.level_vertex_count(level), "capacity", "values");
    const std::vector<double> field = linea::capi::surface_field(s, level, o);
    std::copy(field.begin(), field.end(), values);
  });
}

LINEA_API linea_status linea_surface_deviation(linea_surface surface, int32_t level,
                                               linea_surface reference, int32_t reference_level,
                                               double* distances, size_t capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    const auto& r = surface_of(reference, "reference").surface;
    linea::capi::held_level(r, reference_level, "reference_level");
    require(distances, "distances");
    require_capacity(capacity, s.level_vertex_count(level), "capacity", "distances");
    const std::vector<double> d = linea::capi::deviation_values(
        s, level, reference, reference_level, "reference", "reference_level");
    std::copy(d.begin(), d.end(), distances);
  });
}

LINEA_API linea_status linea_surface_light_lines(linea_surface surface, int32_t level,
                                                 const linea_field_options* options, double value,
                                                 size_t* point_count, size_t* line_count,
                                                 double* points, size_t point_capacity,
                                                 int32_t* line_sizes, int32_t* closed,
                                                 size_t line_capacity) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    const linea_field_options o = linea::capi::checked_field_options(options);
    linea::capi::require_finite(value, "value");
    require(point_count, "point_count");
    require(line_count, "line_count");
    const std::vector<double> field = linea::capi::surface_field(s, level, o);
    const auto lines = analysis::level_set(analysis::limit_level_mesh(s, level), field, value);
    linea::capi::write_polylines(lines, point_count, line_count, points, point_capacity,
                                 line_sizes, closed, line_capacity);
  });
}

LINEA_API linea_status linea_surface_field_statistics(linea_surface surface, int32_t level,
                                                      const linea_field_options* options,
                                                      const int32_t* vertices, size_t vertex_count,
                                                      linea_field_statistics* statistics) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require_level(s, level, "level");
    const linea_field_options o = linea::capi::checked_field_options(options);
    linea::capi::require_statistics_struct(statistics);
    const std::size_t n = s.level_vertex_count(level);
    if (vertices != nullptr) {
      if (vertex_count == 0)
        throw Error(Status::invalid_argument, "vertex_count: is 0; pass NULL vertices for all");
      for (std::size_t i = 0; i < vertex_count; ++i)
        if (vertices[i] < 0 || static_cast<std::size_t>(vertices[i]) >= n)
          throw Error(Status::out_of_range, "vertices[" + std::to_string(i) + "]: " +
                                                std::to_string(vertices[i]) +
                                                " is not a vertex of level " +
                                                std::to_string(level) + " (0.." +
                                                std::to_string(n - 1) + ")");
    }
    const std::vector<double> field = linea::capi::surface_field(s, level, o);
    std::vector<double> region;
    if (vertices == nullptr) {
      region = field;
    } else {
      for (std::size_t i = 0; i < vertex_count; ++i)
        region.push_back(field[static_cast<std::size_t>(vertices[i])]);
    }
    linea::capi::write_statistics(region, statistics);
  });
}

}  // extern "C"
