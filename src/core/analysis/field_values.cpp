// Curvature and light-line fields sampled on subdivision limit surfaces and B-spline surfaces.
#include "core/analysis/field_values.h"

#include <optional>

#include "core/analysis/limit_curvature.h"
#include "core/curves/vec3_ops.h"

namespace linea::analysis {

bool is_curvature(FieldKind kind) { return kind == FieldKind::gaussian || kind == FieldKind::mean; }

double field_value(const FieldSpec& spec, const Vec3& position, const Vec3& normal,
                   double gaussian, double mean) {
  switch (spec.kind) {
    case FieldKind::gaussian: return gaussian;
    case FieldKind::mean: return mean;
    case FieldKind::isophote: return isophote_value(normal, spec.line.direction);
    case FieldKind::reflection: return reflection_value(position, normal, spec.line, spec.eye);
    case FieldKind::highlight: return highlight_value(position, normal, spec.line);
    case FieldKind::silhouette: {
      const Vec3 to_eye = curves::sub(spec.eye, position);
      // At the eye itself no direction exists; 0 keeps the field finite.
      if (to_eye == Vec3{0.0, 0.0, 0.0}) return 0.0;
      return silhouette_value(normal, to_eye);
    }
  }
  return 0.0;
}

mesh::MeshData limit_level_mesh(const subdiv::Surface& surface, int32_t level) {
  mesh::MeshData data = surface.level_mesh_data(level);
  surface.limit_points(level, data.positions.data(), nullptr);
  return data;
}

std::vector<double> limit_field_values(const subdiv::Surface& surface, int32_t level,
                                       const FieldSpec& spec) {
  std::vector<double> values;
  if (is_curvature(spec.kind)) {
    const LimitCurvature curvature(surface, level);
    for (const CurvatureSample& s : curvature.at_vertices())
      values.push_back(field_value(spec, s.position, s.normal, s.gaussian, s.mean));
    return values;
  }
  const std::size_t n = surface.level_vertex_count(level);
  std::vector<double> positions(3 * n), normals(3 * n);
  surface.limit_points(level, positions.data(), normals.data());
  values.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p{positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
    const Vec3 normal{normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
    values[i] = field_value(spec, p, normal, 0.0, 0.0);
  }
  return values;
}

double bspline_field_value(const bspline::BSplineSurface& surface, const FieldSpec& spec,
                           double u, double v) {
  const Vec3 position = surface.point(u, v);
  if (surface.try_normal(u, v)) {
    if (is_curvature(spec.kind)) {
      const bspline::Curvature k = surface.curvature(u, v);
      return field_value(spec, position, k.normal, k.gaussian, k.mean);
    }
    return field_value(spec, position, surface.normal(u, v), 0.0, 0.0);
  }
  return field_value(spec, position, bspline::normal_or_limit(surface, u, v), 0.0, 0.0);
}

std::vector<double> bspline_field_values(const bspline::BSplineSurface& surface,
                                         const FieldSpec& spec,
                                         const bspline::SurfaceSampling& sampling) {
  const std::size_t n = sampling.parameters.size() / 2;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] =
        bspline_field_value(surface, spec, sampling.parameters[2 * i], sampling.parameters[2 * i + 1]);
  return values;
}

}  // namespace linea::analysis
