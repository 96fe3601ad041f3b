// Curvature and light-line fields sampled on subdivision limit surfaces and B-spline surfaces.
#pragma once

#include <cstdint>
#include <vector>

#include "core/analysis/light_lines.h"
#include "core/bspline/bspline_surface.h"
#include "core/bspline/tessellation.h"
#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface.h"

namespace linea::analysis {

enum class FieldKind { gaussian, mean, isophote, reflection, highlight, silhouette };

// A field and what its light-line kinds are computed from.
struct FieldSpec {
  FieldKind kind = FieldKind::gaussian;
  LightLine line;       // A + t B: isophotes use B, highlight and reflection lines both
  Vec3 eye{0, 0, 1};    // O: reflection lines and silhouettes
};

bool is_curvature(FieldKind kind);

// The field at a point Q with unit normal N and curvatures K, H (the
// curvatures are read only by the curvature kinds). Silhouettes use the
// direction from Q to the eye, so their zero set is the perspective outline.
double field_value(const FieldSpec& spec, const Vec3& position, const Vec3& normal,
                   double gaussian, double mean);

// The faces of one level of a Surface drawn on the limit points of its vertices.
mesh::MeshData limit_level_mesh(const subdiv::Surface& surface, int32_t level);

// The field at the limit point of every vertex of a level (curvature from
// LimitCurvature::at_vertices, light lines from the limit normals).
std::vector<double> limit_field_values(const subdiv::Surface& surface, int32_t level,
                                       const FieldSpec& spec);

// The field at (u, v) of a B-spline surface, from its exact derivatives.
// Where the tangent plane is degenerate the normal is bspline::normal_or_limit
// and the curvatures are 0.
double bspline_field_value(const bspline::BSplineSurface& surface, const FieldSpec& spec,
                           double u, double v);

// The field at every vertex of a tessellation (at its stored parameters).
std::vector<double> bspline_field_values(const bspline::BSplineSurface& surface,
                                         const FieldSpec& spec,
                                         const bspline::SurfaceSampling& sampling);

}  // namespace linea::analysis
