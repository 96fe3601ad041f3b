// C entry points for surface analysis and pictures: limit curvature and headless PNG rendering.
#include <linea/linea.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "capi/handles.h"
#include "core/analysis/light_lines.h"
#include "core/analysis/limit_curvature.h"
#include "core/render/camera.h"
#include "core/render/colour_map.h"
#include "core/render/png_writer.h"
#include "core/render/rasteriser.h"

using linea::Error;
using linea::Status;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;
using linea::capi::surface_of;
namespace analysis = linea::analysis;
namespace render = linea::render;
namespace subdiv = linea::subdiv;

namespace {

constexpr int32_t max_picture_side = 8192;

void require_finite(double value, const std::string& parameter) {
  if (!std::isfinite(value))
    throw Error(Status::invalid_argument, parameter + ": must be a finite number");
}

std::array<double, 3> finite_vector(const double (&v)[3], const std::string& parameter) {
  for (int i = 0; i < 3; ++i) require_finite(v[i], parameter + "[" + std::to_string(i) + "]");
  return {v[0], v[1], v[2]};
}

bool is_zero(const std::array<double, 3>& v) { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; }

void require_level(const subdiv::Surface& s, int32_t level, const std::string& parameter) {
  if (level < 0 || level > s.refined_level()) {
    throw Error(Status::out_of_range,
                parameter + ": " + std::to_string(level) + " is not held; the surface has levels 0.." +
                    std::to_string(s.refined_level()) + " (call linea_surface_refine first)");
  }
}

// The caller's options, checked, with the defaults filled in for NULL.
linea_render_options checked_options(const linea_render_options* options) {
  linea_render_options o{};
  linea_render_options_init(&o);
  if (options == nullptr) return o;
  if (options->struct_size < sizeof(linea_render_options) ||
      options->struct_size > (std::size_t{1} << 16)) {
    throw Error(Status::invalid_argument,
                "options.struct_size: set it with linea_render_options_init()");
  }
  std::memcpy(static_cast<void*>(&o), options, sizeof(o));
  if (o.width < 1 || o.width > max_picture_side)
    throw Error(Status::invalid_argument,
                "options.width: " + std::to_string(o.width) + " is not in 1..8192");
  if (o.height < 1 || o.height > max_picture_side)
    throw Error(Status::invalid_argument,
                "options.height: " + std::to_string(o.height) + " is not in 1..8192");
  const int32_t field = linea::capi::enum_value(options->field);
  if (field < LINEA_FIELD_NONE || field > LINEA_FIELD_REFLECTION)
    throw Error(Status::invalid_argument,
                "options.field: " + std::to_string(field) + " is not a linea_field");
  require_finite(o.range, "options.range");
  finite_vector(o.light_direction, "options.light_direction");
  finite_vector(o.light_point, "options.light_point");
  finite_vector(o.camera_position, "options.camera_position");
  finite_vector(o.camera_target, "options.camera_target");
  finite_vector(o.camera_up, "options.camera_up");
  require_finite(o.field_of_view, "options.field_of_view");
  if (!(o.field_of_view > 0.0 && o.field_of_view < 180.0))
    throw Error(Status::invalid_argument, "options.field_of_view: must be in (0, 180) degrees");
  if (o.stripes != 0 && field == LINEA_FIELD_NONE)
    throw Error(Status::invalid_argument,
                "options.stripes: needs a field (e.g. LINEA_FIELD_ISOPHOTE), but field is NONE");
  if ((field == LINEA_FIELD_ISOPHOTE || field == LINEA_FIELD_REFLECTION) &&
      is_zero(finite_vector(o.light_direction, "options.light_direction")))
    throw Error(Status::invalid_argument, "options.light_direction: must not be zero");
  const auto position = finite_vector(o.camera_position, "options.camera_position");
  const auto target = finite_vector(o.camera_target, "options.camera_target");
  if (position == target)
    throw Error(Status::invalid_argument,
                "options.camera_position: must differ from options.camera_target");
  if (is_zero(finite_vector(o.camera_up, "options.camera_up")))
    throw Error(Status::invalid_argument, "options.camera_up: must not be zero");
  return o;
}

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
    const std::size_t needed = s.level_vertex_count(level);
    require_capacity(capacity, needed, "capacity", "vertices");
    // Computed in full before anything is written, so that a failure writes nothing.
    const analysis::LimitCurvature curvature(s, level);
    const std::vector<analysis::CurvatureSample> samples = curvature.at_vertices();
    if (samples.size() != needed)
      throw Error(Status::internal_error, "limit curvature: vertex count mismatch");
    for (std::size_t i = 0; i < needed; ++i) {
      if (gaussian) gaussian[i] = samples[i].gaussian;
      if (mean) mean[i] = samples[i].mean;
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
  });
}

LINEA_API linea_status linea_surface_render_png(linea_surface surface,
                                                const linea_render_options* options,
                                                const char* path) {
  return guarded([&] {
    const auto& s = surface_of(surface).surface;
    require(path, "path");
    if (*path == '\0') throw Error(Status::invalid_argument, "path: must not be empty");
    const linea_render_options o = checked_options(options);
    const int32_t level = o.level == -1 ? s.refined_level() : o.level;
    require_level(s, level, "options.level");
    const int32_t field = linea::capi::enum_value(o.field);

    // The drawn mesh: the level's faces on its limit points.
    render::Scene scene;
    scene.mesh = s.level_mesh_data(level);
    const std::size_t n = s.level_vertex_count(level);
    std::vector<double> normals(3 * n);
    s.limit_points(level, scene.mesh.positions.data(), normals.data());
    if (o.wireframe != 0) scene.wireframe = control_wireframe(s);

    render::RenderOptions ro;
    ro.width = o.width;
    ro.height = o.height;
    ro.camera.position = {o.camera_position[0], o.camera_position[1], o.camera_position[2]};
    ro.camera.target = {o.camera_target[0], o.camera_target[1], o.camera_target[2]};
    ro.camera.up = {o.camera_up[0], o.camera_up[1], o.camera_up[2]};
    ro.camera.field_of_view_degrees = o.field_of_view;
    if (o.auto_frame != 0) {
      // Framed here rather than in render() so that reflection lines see the final eye.
      std::vector<double> framed = scene.mesh.positions;
      framed.insert(framed.end(), scene.wireframe.positions.begin(),
                    scene.wireframe.positions.end());
      ro.camera = render::frame_bounding_sphere(ro.camera, framed,
                                                static_cast<double>(o.width) / o.height);
    }
    ro.auto_frame = false;

    const analysis::Vec3 light{o.light_direction[0], o.light_direction[1], o.light_direction[2]};
    auto normal_at = [&](std::size_t i) {
      return analysis::Vec3{normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
    };
    auto position_at = [&](std::size_t i) {
      return analysis::Vec3{scene.mesh.positions[3 * i], scene.mesh.positions[3 * i + 1],
                            scene.mesh.positions[3 * i + 2]};
    };
    switch (field) {
      case LINEA_FIELD_GAUSSIAN:
      case LINEA_FIELD_MEAN: {
        const analysis::LimitCurvature curvature(s, level);
        const auto samples = curvature.at_vertices();
        scene.field = field == LINEA_FIELD_GAUSSIAN ? analysis::gaussian_values(samples)
                                                    : analysis::mean_values(samples);
        break;
      }
      case LINEA_FIELD_ISOPHOTE:
        scene.field.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          scene.field[i] = analysis::isophote_value(normal_at(i), light);
        break;
      case LINEA_FIELD_REFLECTION: {
        analysis::LightLine line;
        line.point = {o.light_point[0], o.light_point[1], o.light_point[2]};
        line.direction = light;
        scene.field.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          scene.field[i] =
              analysis::reflection_value(position_at(i), normal_at(i), line, ro.camera.position);
        break;
      }
      default: break;
    }
    if (field != LINEA_FIELD_NONE) {
      scene.field_range = o.range > 0.0 ? o.range : 0.0;
      if (o.stripes != 0) {
        scene.shading = render::Shading::stripes;
        const double span = o.range > 0.0 ? o.range : render::symmetric_range(scene.field);
        scene.stripe_period = span / 10.0;
      } else {
        scene.shading = render::Shading::field;
      }
    }
    // Rendered and encoded in memory first: a failure before this point writes no file.
    const render::Image image = render::render(scene, ro);
    render::write_png(image, path);
  });
}

}  // extern "C"
