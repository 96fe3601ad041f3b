// Gaussian and mean curvature and principal directions of the subdivision limit surface.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/subdiv/limit_evaluator.h"
#include "core/subdiv/surface.h"

namespace linea::analysis {

using Vec3 = std::array<double, 3>;

// Curvature of a surface point. Sign convention (do Carmo): with the second
// fundamental form taken along the unit normal N = Du x Dv / |Du x Dv|, the
// mean curvature is negative where the surface bends away from N (a sphere
// with outward normals has H = -1/R, K = 1/R^2).
struct CurvatureSample {
  Vec3 position{};
  Vec3 normal{};
  double gaussian = 0.0;  // K = k1 k2
  double mean = 0.0;      // H = (k1 + k2) / 2
  double k1 = 0.0;        // larger principal curvature
  double k2 = 0.0;        // smaller principal curvature
  Vec3 direction1{};      // unit tangent along which the normal curvature is k1
  Vec3 direction2{};      // unit tangent along which it is k2 (N x direction1)
  bool regular = true;    // false where Du x Dv vanishes: every curvature is then 0
};

// Curvature from the first and second fundamental forms of the derivatives.
CurvatureSample curvature_from_derivatives(const subdiv::LimitSecondSample& d);

// Evaluates curvature on the limit surface of one level of a Surface (level 0
// is the control mesh; a refined level has the same limit surface but more,
// smaller faces). Holds its own Bfr evaluator, built once here.
class LimitCurvature {
 public:
  LimitCurvature(const subdiv::Surface& surface, int32_t level = 0);

  // At (u, v) of a face of that level; throws Error for a bad face or (u, v).
  CurvatureSample at(int32_t face, double u, double v) const;
  // At the limit point of every vertex of that level, taken at a corner of
  // the first face (in face order) that uses it; vertices used by no face
  // with a limit surface get a sample with regular = false.
  std::vector<CurvatureSample> at_vertices() const;

  std::size_t vertex_count() const { return vertex_count_; }

 private:
  std::unique_ptr<subdiv::LimitEvaluator> evaluator_;
  std::vector<int32_t> face_sizes_;
  std::vector<int32_t> face_vertices_;
  std::size_t vertex_count_ = 0;
};

// Gaussian or mean curvature values out of samples, for colour maps and statistics.
std::vector<double> gaussian_values(const std::vector<CurvatureSample>& samples);
std::vector<double> mean_values(const std::vector<CurvatureSample>& samples);

}  // namespace linea::analysis
