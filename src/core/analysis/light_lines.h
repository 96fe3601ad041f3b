// Light-line scalar fields (isophotes, highlight and reflection lines, silhouettes) and their level sets.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh_data.h"

namespace linea::analysis {

using Vec3 = std::array<double, 3>;

// The light line L(t) = A + t B (B need not be unit; it is normalised here).
struct LightLine {
  Vec3 point{};                   // A
  Vec3 direction{0.0, 0.0, 1.0};  // B
};

// Isophote value <N, B> for unit normal N and light direction B (unit-normalised).
double isophote_value(const Vec3& normal, const Vec3& light_direction);
// Silhouette value <N, view>: its zero set is the silhouette seen along `view`.
double silhouette_value(const Vec3& normal, const Vec3& view_direction);
// Highlight-line value <B x N, A - Q>: zero where the normal line at Q meets L.
double highlight_value(const Vec3& position, const Vec3& normal, const LightLine& line);
// Reflection-line value: the ray from the eye O to Q, reflected about N,
// against the light line; the signed distance between the two lines (sign of
// <R x B, A - Q>), zero where the reflected ray meets L. A reflected ray
// parallel to L gives the distance between the parallel lines.
double reflection_value(const Vec3& position, const Vec3& normal, const LightLine& line,
                        const Vec3& eye);

// A polyline of a level set; `closed` when its last point joins its first.
struct LevelPolyline {
  std::vector<Vec3> points;
  bool closed = false;
};

// The level set field = level on a polygon mesh (one value per vertex).
// Triangles are marched directly; other polygons are split into triangles
// around their centroid (value: the mean of the corners), which resolves
// the saddle ambiguity of quads. Crossings are linear on edges; segments are
// chained into polylines across faces. Throws Error for a bad field or mesh.
std::vector<LevelPolyline> level_set(const mesh::MeshData& mesh, const std::vector<double>& field,
                                     double level);

}  // namespace linea::analysis
