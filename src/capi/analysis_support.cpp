// Shared checks and plumbing of the analysis entry points: options, field specs, polylines, pictures.
#include "capi/analysis_support.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include "capi/handles.h"
#include "core/analysis/deviation.h"
#include "core/analysis/statistics.h"
#include "core/render/camera.h"
#include "core/render/colour_map.h"
#include "core/render/png_writer.h"

namespace linea::capi {

namespace {

constexpr int32_t max_picture_side = 8192;
constexpr int32_t max_lines = 64;

bool is_zero(const std::array<double, 3>& v) { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; }

std::string field_text(int32_t field) { return std::to_string(field) + " is not a linea_field"; }

// Copies the caller's struct over the defaults: an older header's smaller
// struct (at least `first_size` bytes, the first version's) keeps the
// defaults of the members it lacks.
template <typename Struct>
void copy_in(Struct& defaults, const Struct* given, std::size_t first_size, const char* init) {
  const std::size_t given_size = given->struct_size;
  if (given_size < first_size || given_size > (std::size_t{1} << 16))
    throw Error(Status::invalid_argument,
                std::string("options.struct_size: set it with ") + init + "()");
  const std::size_t size = std::min(given_size, sizeof(Struct));
  std::memcpy(static_cast<void*>(&defaults), given, size);
  defaults.struct_size = sizeof(Struct);
}

}  // namespace

void require_finite(double value, const std::string& parameter) {
  if (!std::isfinite(value))
    throw Error(Status::invalid_argument, parameter + ": must be a finite number");
}

std::array<double, 3> finite_vector(const double (&v)[3], const std::string& parameter) {
  for (int i = 0; i < 3; ++i) require_finite(v[i], parameter + "[" + std::to_string(i) + "]");
  return {v[0], v[1], v[2]};
}

void require_level(const subdiv::Surface& s, int32_t level, const std::string& parameter) {
  if (level < 0 || level > s.refined_level()) {
    throw Error(Status::out_of_range,
                parameter + ": " + std::to_string(level) + " is not held; the surface has levels 0.." +
                    std::to_string(s.refined_level()) + " (call linea_surface_refine first)");
  }
}

int32_t held_level(const subdiv::Surface& s, int32_t level, const std::string& parameter) {
  if (level == -1) return s.refined_level();
  require_level(s, level, parameter);
  return level;
}

void require_samples(int32_t samples, const char* parameter) {
  if (samples < 2 || samples > 4096)
    throw Error(Status::invalid_argument,
                std::string(parameter) + ": " + std::to_string(samples) + " is not in 2..4096");
}

linea_render_options checked_render_options(const linea_render_options* options) {
  linea_render_options o{};
  linea_render_options_init(&o);
  if (options == nullptr) return o;
  copy_in(o, options, offsetof(linea_render_options, reference), "linea_render_options_init");
  if (o.width < 1 || o.width > max_picture_side)
    throw Error(Status::invalid_argument,
                "options.width: " + std::to_string(o.width) + " is not in 1..8192");
  if (o.height < 1 || o.height > max_picture_side)
    throw Error(Status::invalid_argument,
                "options.height: " + std::to_string(o.height) + " is not in 1..8192");
  const int32_t field = enum_value(o.field);
  if (field < LINEA_FIELD_NONE || field > LINEA_FIELD_DEVIATION)
    throw Error(Status::invalid_argument, "options.field: " + field_text(field));
  require_finite(o.range, "options.range");
  finite_vector(o.light_direction, "options.light_direction");
  finite_vector(o.light_point, "options.light_point");
  const auto position = finite_vector(o.camera_position, "options.camera_position");
  const auto target = finite_vector(o.camera_target, "options.camera_target");
  finite_vector(o.camera_up, "options.camera_up");
  require_finite(o.field_of_view, "options.field_of_view");
  if (!(o.field_of_view > 0.0 && o.field_of_view < 180.0))
    throw Error(Status::invalid_argument, "options.field_of_view: must be in (0, 180) degrees");
  if (o.stripes != 0 && field == LINEA_FIELD_NONE)
    throw Error(Status::invalid_argument,
                "options.stripes: needs a field (e.g. LINEA_FIELD_ISOPHOTE), but field is NONE");
  if (o.lines < 0 || o.lines > max_lines)
    throw Error(Status::invalid_argument,
                "options.lines: " + std::to_string(o.lines) + " is not in 0..64");
  if (o.lines != 0 && field == LINEA_FIELD_NONE)
    throw Error(Status::invalid_argument,
                "options.lines: light lines need a field, but field is NONE");
  if ((field == LINEA_FIELD_ISOPHOTE || field == LINEA_FIELD_REFLECTION ||
       field == LINEA_FIELD_HIGHLIGHT) &&
      is_zero(finite_vector(o.light_direction, "options.light_direction")))
    throw Error(Status::invalid_argument, "options.light_direction: must not be zero");
  if (position == target)
    throw Error(Status::invalid_argument,
                "options.camera_position: must differ from options.camera_target");
  if (is_zero(finite_vector(o.camera_up, "options.camera_up")))
    throw Error(Status::invalid_argument, "options.camera_up: must not be zero");
  if (field == LINEA_FIELD_DEVIATION) require(o.reference, "options.reference");
  return o;
}

linea_field_options checked_field_options(const linea_field_options* options) {
  require(options, "options");
  linea_field_options o{};
  linea_field_options_init(&o);
  copy_in(o, options, sizeof(linea_field_options), "linea_field_options_init");
  const int32_t field = enum_value(o.field);
  if (field < LINEA_FIELD_GAUSSIAN || field > LINEA_FIELD_DEVIATION)
    throw Error(Status::invalid_argument,
                "options.field: " + (field == LINEA_FIELD_NONE
                                         ? std::string("NONE is no field; choose one")
                                         : field_text(field)));
  finite_vector(o.light_point, "options.light_point");
  const auto direction = finite_vector(o.light_direction, "options.light_direction");
  finite_vector(o.eye, "options.eye");
  if (is_zero(direction))
    throw Error(Status::invalid_argument, "options.light_direction: must not be zero");
  if (field == LINEA_FIELD_DEVIATION) require(o.reference, "options.reference");
  return o;
}

analysis::FieldSpec field_spec(int32_t field, const double (&light_point)[3],
                               const double (&light_direction)[3], const double (&eye)[3]) {
  analysis::FieldSpec spec;
  switch (field) {
    case LINEA_FIELD_GAUSSIAN: spec.kind = analysis::FieldKind::gaussian; break;
    case LINEA_FIELD_MEAN: spec.kind = analysis::FieldKind::mean; break;
    case LINEA_FIELD_ISOPHOTE: spec.kind = analysis::FieldKind::isophote; break;
    case LINEA_FIELD_REFLECTION: spec.kind = analysis::FieldKind::reflection; break;
    case LINEA_FIELD_HIGHLIGHT: spec.kind = analysis::FieldKind::highlight; break;
    case LINEA_FIELD_SILHOUETTE: spec.kind = analysis::FieldKind::silhouette; break;
    default: throw Error(Status::internal_error, "field_spec: " + field_text(field));
  }
  spec.line.point = {light_point[0], light_point[1], light_point[2]};
  spec.line.direction = {light_direction[0], light_direction[1], light_direction[2]};
  spec.eye = {eye[0], eye[1], eye[2]};
  return spec;
}

std::vector<double> deviation_values(const subdiv::Surface& s, int32_t level,
                                     linea_surface reference, int32_t reference_level,
                                     const char* reference_name, const char* level_name) {
  const subdiv::Surface& r = surface_of(reference, reference_name).surface;
  const int32_t to_level = held_level(r, reference_level, level_name);
  return analysis::vertex_deviation(analysis::limit_level_mesh(s, level),
                                    analysis::limit_level_mesh(r, to_level));
}

std::vector<double> surface_field(const subdiv::Surface& s, int32_t level,
                                  const linea_field_options& o) {
  const int32_t field = enum_value(o.field);
  if (field == LINEA_FIELD_DEVIATION)
    return deviation_values(s, level, o.reference, o.reference_level, "options.reference",
                            "options.reference_level");
  return analysis::limit_field_values(s, level,
                                      field_spec(field, o.light_point, o.light_direction, o.eye));
}

void write_polylines(const std::vector<analysis::LevelPolyline>& lines, size_t* point_count,
                     size_t* line_count, double* points, size_t point_capacity,
                     int32_t* line_sizes, int32_t* closed, size_t line_capacity) {
  std::size_t total = 0;
  for (const auto& line : lines) total += line.points.size();
  if (points) require_capacity(point_capacity, total, "point_capacity", "points");
  if (line_sizes || closed)
    require_capacity(line_capacity, lines.size(), "line_capacity", "polylines");
  *point_count = total;
  *line_count = lines.size();
  std::size_t k = 0;  // the next point's index in `points`
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (line_sizes) line_sizes[i] = static_cast<int32_t>(lines[i].points.size());
    if (closed) closed[i] = lines[i].closed ? 1 : 0;
    if (!points) continue;
    for (const auto& p : lines[i].points) {
      for (std::size_t c = 0; c < 3; ++c) points[3 * k + c] = p[c];
      ++k;
    }
  }
}

void require_statistics_struct(const linea_field_statistics* statistics) {
  require(statistics, "statistics");
  if (statistics->struct_size < sizeof(linea_field_statistics) ||
      statistics->struct_size > (std::size_t{1} << 16))
    throw Error(Status::invalid_argument,
                "statistics.struct_size: set it to sizeof(linea_field_statistics)");
}

void write_statistics(const std::vector<double>& values, linea_field_statistics* statistics) {
  const analysis::FieldStatistics s = analysis::field_statistics(values);
  linea_field_statistics out{};
  out.count = s.count;
  out.min = s.min;
  out.max = s.max;
  out.mean = s.mean;
  out.rms = s.rms;
  copy_out(statistics, out);
}

void render_scene_png(render::Scene scene, const linea_render_options& o,
                      const SceneField& field_values, const char* path) {
  const int32_t field = enum_value(o.field);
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
    framed.insert(framed.end(), scene.wireframe.positions.begin(), scene.wireframe.positions.end());
    ro.camera =
        render::frame_bounding_sphere(ro.camera, framed, static_cast<double>(o.width) / o.height);
  }
  ro.auto_frame = false;
  if (field == LINEA_FIELD_NONE) {
    const render::Image image = render::render(scene, ro);
    render::write_png(image, path);
    return;
  }
  const double eye[3] = {ro.camera.position[0], ro.camera.position[1], ro.camera.position[2]};
  if (field == LINEA_FIELD_DEVIATION) {
    scene.field = field_values(nullptr);
  } else {
    const analysis::FieldSpec spec = field_spec(field, o.light_point, o.light_direction, eye);
    scene.field = field_values(&spec);
  }
  const double span = o.range > 0.0 ? o.range : render::symmetric_range(scene.field);
  scene.field_range = o.range > 0.0 ? o.range : 0.0;
  if (o.stripes != 0) {
    scene.shading = render::Shading::stripes;
    scene.stripe_period = span / 10.0;
  } else {
    scene.shading = render::Shading::field;
  }
  // Light lines join the wireframe: black edges with the same depth test.
  for (int32_t i = 1; i <= o.lines; ++i) {
    const double level = -span + 2.0 * span * i / (o.lines + 1);
    for (const analysis::LevelPolyline& line : analysis::level_set(scene.mesh, scene.field, level)) {
      const auto first = static_cast<int32_t>(scene.wireframe.positions.size() / 3);
      for (const auto& p : line.points)
        scene.wireframe.positions.insert(scene.wireframe.positions.end(), p.begin(), p.end());
      const auto n = static_cast<int32_t>(line.points.size());
      for (int32_t k = 0; k + 1 < n; ++k) {
        scene.wireframe.edges.push_back(first + k);
        scene.wireframe.edges.push_back(first + k + 1);
      }
      if (line.closed && n > 2) {
        scene.wireframe.edges.push_back(first + n - 1);
        scene.wireframe.edges.push_back(first);
      }
    }
  }
  // Rendered and encoded in memory first: a failure before this point writes no file.
  const render::Image image = render::render(scene, ro);
  render::write_png(image, path);
}

}  // namespace linea::capi
