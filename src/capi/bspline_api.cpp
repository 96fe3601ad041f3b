// C entry points for B-spline surfaces: creation, files (text, IGES, tessellations), evaluation.
#include <linea/linea.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi/handles.h"
#include "core/bspline/bspline_io.h"
#include "core/bspline/iges_export.h"
#include "core/bspline/knot_vector.h"
#include "core/bspline/tessellation.h"
#include "core/io/mesh_format.h"
#include "core/io/mesh_io.h"

using linea::Error;
using linea::Status;
using linea::capi::bspline_of;
using linea::capi::guarded;
using linea::capi::require;
using linea::capi::require_capacity;
namespace bspline = linea::bspline;

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void require_count(int32_t degree, int32_t count, const char* degree_name, const char* count_name) {
  if (degree < 1 || degree > bspline::max_degree)
    throw Error(Status::invalid_argument, std::string(degree_name) + ": " + std::to_string(degree) +
                                              " is not in 1.." + std::to_string(bspline::max_degree));
  if (count < degree + 1)
    throw Error(Status::invalid_argument, std::string(count_name) + ": " + std::to_string(count) +
                                              " control points are fewer than " + degree_name +
                                              " + 1 = " + std::to_string(degree + 1));
}

std::vector<double> knots_of(const double* knots, std::size_t knot_count, int32_t degree,
                             int32_t count, const char* name, const char* count_name) {
  if (knots == nullptr)
    return bspline::KnotVector::clamped_uniform(degree, count, 0.0, 1.0, name).knots();
  const std::size_t needed = static_cast<std::size_t>(count) + static_cast<std::size_t>(degree) + 1;
  if (knot_count != needed)
    throw Error(Status::invalid_argument, std::string(count_name) + ": " +
                                              std::to_string(knot_count) + " knots given but " +
                                              std::to_string(needed) + " are needed");
  return std::vector<double>(knots, knots + knot_count);
}

}  // namespace

extern "C" {

LINEA_API linea_status linea_bspline_create(int32_t degree_u, int32_t degree_v, int32_t count_u,
                                            int32_t count_v, const double* knots_u,
                                            size_t knot_count_u, const double* knots_v,
                                            size_t knot_count_v, const double* control_points,
                                            const double* weights, linea_bspline* out) {
  return guarded([&] {
    require(out, "out");
    require(control_points, "control_points");
    require_count(degree_u, count_u, "degree_u", "count_u");
    require_count(degree_v, count_v, "degree_v", "count_v");
    if (static_cast<long long>(count_u) * count_v > (1LL << 24))
      throw Error(Status::invalid_argument, "count_u, count_v: the net is too large");
    std::vector<double> ku = knots_of(knots_u, knot_count_u, degree_u, count_u, "knots_u",
                                      "knot_count_u");
    std::vector<double> kv = knots_of(knots_v, knot_count_v, degree_v, count_v, "knots_v",
                                      "knot_count_v");
    const std::size_t n = static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v);
    std::vector<bspline::Vec3> points(n);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < 3; ++c) {
        const double x = control_points[3 * k + c];
        if (!std::isfinite(x))
          throw Error(Status::invalid_argument, "control_points[" + std::to_string(3 * k + c) +
                                                    "]: must be a finite number");
        points[k][c] = x;
      }
    }
    std::vector<double> w;
    if (weights != nullptr) {
      w.assign(weights, weights + n);
      for (std::size_t k = 0; k < n; ++k)
        if (!std::isfinite(w[k]) || !(w[k] > 0.0))
          throw Error(Status::invalid_argument,
                      "weights[" + std::to_string(k) + "]: must be a finite number > 0");
    }
    auto object = std::make_unique<linea_bspline_t>(linea_bspline_t{bspline::BSplineSurface(
        degree_u, degree_v, std::move(ku), std::move(kv), std::move(points), std::move(w))});
    object->surface.keep_scratch();
    linea::capi::publish(std::move(object), linea::capi::HandleKind::bspline, out);
  });
}

LINEA_API linea_status linea_bspline_create_from_file(const char* path, linea_bspline* out) {
  return guarded([&] {
    require(path, "path");
    require(out, "out");
    auto object = std::make_unique<linea_bspline_t>(
        linea_bspline_t{bspline::read_bspline_file(path)});
    object->surface.keep_scratch();
    linea::capi::publish(std::move(object), linea::capi::HandleKind::bspline, out);
  });
}

LINEA_API linea_status linea_bspline_write_file(linea_bspline surface, const char* path,
                                                int32_t samples) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    require(path, "path");
    if (*path == '\0') throw Error(Status::invalid_argument, "path: must not be empty");
    const std::string ext = lower_extension(path);
    if (ext == ".bspline") {
      bspline::write_bspline_file(path, s);
    } else if (ext == ".igs" || ext == ".iges") {
      bspline::IgesOptions options;
      const std::string p(path);
      const std::size_t slash = p.find_last_of("/\\");
      options.file_name = slash == std::string::npos ? p : p.substr(slash + 1);
      bspline::write_iges_file(path, s, options);
    } else {
      linea::io::format_from_path(path);  // an unknown extension fails before any work
      if (samples < 2 || samples > 4096)
        throw Error(Status::invalid_argument,
                    "samples: " + std::to_string(samples) + " is not in 2..4096");
      const bspline::SurfaceSampling sampling = bspline::tessellate(s, samples, samples);
      linea::io::write_mesh(path, sampling.mesh);
    }
  });
}

LINEA_API linea_status linea_bspline_clone(linea_bspline surface, linea_bspline* out) {
  return guarded([&] {
    const auto& source = bspline_of(surface);
    require(out, "out");
    auto object = std::make_unique<linea_bspline_t>(linea_bspline_t{source.surface, source.model, {}});
    object->surface.keep_scratch();  // its own, not the original's
    linea::capi::publish(std::move(object), linea::capi::HandleKind::bspline, out);
  });
}

LINEA_API void linea_bspline_release(linea_bspline surface) {
  if (surface == nullptr) return;
  guarded([&] {
    bspline_of(surface);
    linea::capi::unregister_handle(surface);
    delete surface;
  });
}

LINEA_API linea_status linea_bspline_get_counts(linea_bspline surface, int32_t* degree_u,
                                                int32_t* degree_v, int32_t* count_u,
                                                int32_t* count_v) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    if (degree_u) *degree_u = s.degree_u();
    if (degree_v) *degree_v = s.degree_v();
    if (count_u) *count_u = s.count_u();
    if (count_v) *count_v = s.count_v();
  });
}

LINEA_API linea_status linea_bspline_control_points(linea_bspline surface, double* points,
                                                    size_t capacity) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    require(points, "points");
    const auto& net = s.control_points();
    require_capacity(capacity, net.size(), "capacity", "points");
    for (std::size_t k = 0; k < net.size(); ++k)
      for (int c = 0; c < 3; ++c) points[3 * k + static_cast<std::size_t>(c)] = net[k][c];
  });
}

LINEA_API linea_status linea_bspline_evaluate(linea_bspline surface, double u, double v,
                                              double* position, double* du, double* dv,
                                              double* normal, double* gaussian, double* mean) {
  return guarded([&] {
    const auto& s = bspline_of(surface).surface;
    require(position, "position");
    // Everything is computed before anything is written.
    const bspline::SurfacePoint p = s.evaluate(u, v);
    bspline::Curvature k;
    const bool need_curvature = normal || gaussian || mean;
    if (need_curvature) k = s.curvature(u, v);
    for (int c = 0; c < 3; ++c) {
      position[c] = p.position[c];
      if (du) du[c] = p.du[c];
      if (dv) dv[c] = p.dv[c];
      if (normal) normal[c] = k.normal[c];
    }
    if (gaussian) *gaussian = k.gaussian;
    if (mean) *mean = k.mean;
  });
}

}  // extern "C"
