// Gaussian and mean curvature and principal directions of the subdivision limit surface.
#include "core/analysis/limit_curvature.h"

#include <cmath>
#include <string>

#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::analysis {

using curves::add_scaled;
using curves::cross;
using curves::dot;
using curves::normalized;
using curves::scale;

namespace {

// An eigenvector (in (du, dv) coordinates) of the 2x2 shape operator W for
// eigenvalue k; the larger row of W - kI is the better conditioned one.
std::array<double, 2> shape_eigenvector(const double w[2][2], double k) {
  const double r0[2] = {w[0][0] - k, w[0][1]};
  const double r1[2] = {w[1][0], w[1][1] - k};
  const double n0 = r0[0] * r0[0] + r0[1] * r0[1];
  const double n1 = r1[0] * r1[0] + r1[1] * r1[1];
  if (n0 == 0.0 && n1 == 0.0) return {1.0, 0.0};  // umbilic: every direction is principal
  const double* row = n0 >= n1 ? r0 : r1;
  return {-row[1], row[0]};
}

}  // namespace

CurvatureSample curvature_from_derivatives(const subdiv::LimitSecondSample& d) {
  CurvatureSample s;
  s.position = d.position;
  const Vec3 n = cross(d.du, d.dv);
  const double e = dot(d.du, d.du), f = dot(d.du, d.dv), g = dot(d.dv, d.dv);
  const double det = e * g - f * f;
  // Relative test: the tangent plane is degenerate at, e.g., some extraordinary limit points.
  if (!(det > 1e-24 * (e * g)) || !(dot(n, n) > 0.0)) {
    s.regular = false;
    s.normal = normalized(n);
    return s;
  }
  s.normal = normalized(n);
  const double l = dot(d.duu, s.normal), m = dot(d.duv, s.normal), nn = dot(d.dvv, s.normal);
  s.gaussian = (l * nn - m * m) / det;
  s.mean = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  const double disc = std::sqrt(std::max(0.0, s.mean * s.mean - s.gaussian));
  s.k1 = s.mean + disc;
  s.k2 = s.mean - disc;
  // Shape operator W = I^-1 II.
  const double w[2][2] = {{(g * l - f * m) / det, (g * m - f * nn) / det},
                          {(e * m - f * l) / det, (e * nn - f * m) / det}};
  const std::array<double, 2> x = shape_eigenvector(w, s.k1);
  s.direction1 = normalized(add_scaled(scale(d.du, x[0]), d.dv, x[1]));
  s.direction2 = normalized(cross(s.normal, s.direction1));
  return s;
}

LimitCurvature::LimitCurvature(const subdiv::Surface& surface, int32_t level) {
  if (level < 0 || level > surface.refined_level()) {
    throw Error(Status::out_of_range, "level: " + std::to_string(level) +
                                          " is not held by the surface (refined to level " +
                                          std::to_string(surface.refined_level()) + ")");
  }
  mesh::MeshData data = surface.level_mesh_data(level);
  evaluator_ = std::make_unique<subdiv::LimitEvaluator>(data, surface.options());
  face_sizes_ = std::move(data.face_sizes);
  face_vertices_ = std::move(data.face_vertices);
  vertex_count_ = data.vertex_count();
}

CurvatureSample LimitCurvature::at(int32_t face, double u, double v) const {
  return curvature_from_derivatives(evaluator_->evaluate_second(face, u, v));
}

std::vector<CurvatureSample> LimitCurvature::at_vertices() const {
  std::vector<CurvatureSample> samples(vertex_count_);
  std::vector<bool> done(vertex_count_, false);
  for (auto& s : samples) s.regular = false;
  std::size_t offset = 0;
  for (std::size_t face = 0; face < face_sizes_.size(); ++face) {
    const int32_t size = face_sizes_[face];
    const auto f = static_cast<int32_t>(face);
    if (evaluator_->has_limit(f)) {
      for (int32_t corner = 0; corner < size; ++corner) {
        const auto vertex = static_cast<std::size_t>(face_vertices_[offset + corner]);
        if (done[vertex]) continue;
        samples[vertex] = curvature_from_derivatives(evaluator_->evaluate_second_corner(f, corner));
        done[vertex] = true;
      }
    }
    offset += static_cast<std::size_t>(size);
  }
  return samples;
}

std::vector<double> gaussian_values(const std::vector<CurvatureSample>& samples) {
  std::vector<double> values;
  values.reserve(samples.size());
  for (const auto& s : samples) values.push_back(s.gaussian);
  return values;
}

std::vector<double> mean_values(const std::vector<CurvatureSample>& samples) {
  std::vector<double> values;
  values.reserve(samples.size());
  for (const auto& s : samples) values.push_back(s.mean);
  return values;
}

}  // namespace linea::analysis
