// Regular grid sampling of a B-spline surface: positions, normals, parameters and quads.
#include "core/bspline/tessellation.h"

#include <cstdint>
#include <optional>
#include <string>

#include "core/bspline/messages.h"

namespace linea::bspline {

namespace {

void check_samples(const std::string& name, int samples) {
  if (samples < 2) detail::throw_invalid(name, std::to_string(samples) + " is not >= 2");
  // Vertex indices are int32_t in MeshData.
  if (samples > 46340) detail::throw_invalid(name, std::to_string(samples) + " is too large");
}

// Parameter a of `count` uniform samples on [start, end], exact at both ends.
double sample_parameter(int a, int count, double start, double end) {
  if (a == count - 1) return end;
  return start + (end - start) * (static_cast<double>(a) / (count - 1));
}

}  // namespace

Vec3 normal_or_limit(const BSplineSurface& surface, double u, double v) {
  if (const std::optional<Vec3> n = surface.try_normal(u, v)) return *n;
  // Step towards the middle of the domain: off a pole or collapsed edge the
  // normal is defined and converges to the limit as the step shrinks.
  const double du = 1e-7 * (surface.u_end() - surface.u_start());
  const double dv = 1e-7 * (surface.v_end() - surface.v_start());
  const double mid_u = 0.5 * (surface.u_start() + surface.u_end());
  const double mid_v = 0.5 * (surface.v_start() + surface.v_end());
  const double nu = u + (u < mid_u ? du : -du);
  const double nv = v + (v < mid_v ? dv : -dv);
  if (const std::optional<Vec3> n = surface.try_normal(nu, nv)) return *n;
  return {0.0, 0.0, 0.0};
}

SurfaceSampling tessellate(const BSplineSurface& surface, int samples_u, int samples_v) {
  check_samples("samples_u", samples_u);
  check_samples("samples_v", samples_v);
  SurfaceSampling s;
  s.samples_u = samples_u;
  s.samples_v = samples_v;
  const std::size_t vertex_count =
      static_cast<std::size_t>(samples_u) * static_cast<std::size_t>(samples_v);
  s.mesh.positions.reserve(3 * vertex_count);
  s.normals.reserve(3 * vertex_count);
  s.parameters.reserve(2 * vertex_count);
  for (int a = 0; a < samples_u; ++a) {
    const double u = sample_parameter(a, samples_u, surface.u_start(), surface.u_end());
    for (int b = 0; b < samples_v; ++b) {
      const double v = sample_parameter(b, samples_v, surface.v_start(), surface.v_end());
      const Vec3 p = surface.point(u, v);
      const Vec3 n = normal_or_limit(surface, u, v);
      s.mesh.positions.insert(s.mesh.positions.end(), p.begin(), p.end());
      s.normals.insert(s.normals.end(), n.begin(), n.end());
      s.parameters.push_back(u);
      s.parameters.push_back(v);
    }
  }
  const std::size_t face_count =
      static_cast<std::size_t>(samples_u - 1) * static_cast<std::size_t>(samples_v - 1);
  s.mesh.face_sizes.assign(face_count, 4);
  s.mesh.face_vertices.reserve(4 * face_count);
  const auto at = [samples_v](int i, int j) { return static_cast<int32_t>(i * samples_v + j); };
  for (int a = 0; a + 1 < samples_u; ++a) {
    for (int b = 0; b + 1 < samples_v; ++b) {
      s.mesh.face_vertices.push_back(at(a, b));
      s.mesh.face_vertices.push_back(at(a + 1, b));
      s.mesh.face_vertices.push_back(at(a + 1, b + 1));
      s.mesh.face_vertices.push_back(at(a, b + 1));
    }
  }
  return s;
}

}  // namespace linea::bspline
