// Exact limit-surface evaluation per control face with OpenSubdiv's Bfr layer.
#include "core/subdiv/limit_evaluator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/subdiv/child_face_evaluation.h"
#include "core/subdiv/fold_hazard.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/vec3.h"

namespace linea::subdiv {

namespace Bfr = OpenSubdiv::Bfr;

LimitEvaluator::LimitEvaluator(const mesh::MeshData& base, const SurfaceOptions& options)
    : refiner_(make_topology_refiner(base, options)),
      factory_(std::make_unique<Bfr::RefinerSurfaceFactory<>>(*refiner_)),
      positions_(base.positions) {
  if (options.scheme == mesh::Scheme::bilinear) return;  // linear patches never reach the fault
  goes_down_ = faces_with_fold_hazard(refiner_->GetLevel(0));
  if (std::find(goes_down_.begin(), goes_down_.end(), 1) == goes_down_.end()) {
    goes_down_.clear();
    return;
  }
  down_ = std::make_unique<ChildFaceEvaluation>(base, options);
}

LimitEvaluator::~LimitEvaluator() = default;

bool LimitEvaluator::goes_down(int32_t face) const {
  return !goes_down_.empty() && goes_down_[static_cast<std::size_t>(face)];
}

Bfr::Parameterization LimitEvaluator::parameterization(int32_t face) const {
  return Bfr::Parameterization(refiner_->GetSchemeType(), refiner_->GetLevel(0).GetFaceVertices(face).size());
}

LimitSecondSample LimitEvaluator::evaluate_down(int32_t face, double u, double v) const {
  return down_->evaluate(face, parameterization(face), u, v);
}

std::size_t LimitEvaluator::face_count() const {
  return static_cast<std::size_t>(refiner_->GetLevel(0).GetNumFaces());
}

bool LimitEvaluator::has_limit(int32_t face) const { return factory_->FaceHasLimitSurface(face); }

namespace {

Error no_limit_surface(int32_t face) {
  return Error(Status::invalid_argument,
               "face: " + std::to_string(face) +
                   " has no limit surface (it is a hole, or a boundary face under the 'none' boundary rule)");
}

}  // namespace

// In range and with a limit surface.
void LimitEvaluator::check_face(int32_t face) const {
  if (face < 0 || static_cast<std::size_t>(face) >= face_count()) {
    throw Error(Status::out_of_range, "face: " + std::to_string(face) +
                                          " is not a face of the control mesh (it has " +
                                          std::to_string(face_count()) + " faces)");
  }
  if (!factory_->FaceHasLimitSurface(face)) throw no_limit_surface(face);
}

void LimitEvaluator::init_surface(int32_t face, Bfr::Surface<double>& surface) const {
  if (!factory_->InitVertexSurface(face, &surface)) throw no_limit_surface(face);
}

LimitSample LimitEvaluator::evaluate_initialised(const Bfr::Surface<double>& surface,
                                                 const double uv[2]) const {
  std::vector<double> patch_points(3 * static_cast<std::size_t>(surface.GetNumPatchPoints()));
  surface.PreparePatchPoints(positions_.data(), 3, patch_points.data(), 3);
  LimitSample sample;
  surface.Evaluate(uv, patch_points.data(), 3, sample.position.data(), sample.du.data(),
                   sample.dv.data());
  sample.normal = normalized(cross(sample.du, sample.dv));
  return sample;
}

void LimitEvaluator::check_domain(const Bfr::Parameterization& param, int32_t face, double u, double v) {
  const double uv[2] = {u, v};
  bool inside = std::isfinite(u) && std::isfinite(v) && u >= 0.0 && v >= 0.0;
  if (inside) {
    switch (param.GetType()) {
      case Bfr::Parameterization::QUAD: inside = u <= 1.0 && v <= 1.0; break;
      case Bfr::Parameterization::TRI: inside = u + v <= 1.0; break;
      case Bfr::Parameterization::QUAD_SUBFACES: {
        double sub[2];
        const int sub_face = param.ConvertCoordToNormalizedSubFace(uv, sub);
        inside = sub_face < param.GetFaceSize() && sub[0] >= 0.0 && sub[0] <= 1.0 &&
                 sub[1] >= 0.0 && sub[1] <= 1.0;
        break;
      }
    }
  }
  if (!inside) {
    throw Error(Status::invalid_argument,
                "u, v: (" + std::to_string(u) + ", " + std::to_string(v) +
                    ") is outside the parameter domain of face " + std::to_string(face));
  }
}

namespace {

LimitSample first_order(const LimitSecondSample& second) {
  LimitSample sample;
  sample.position = second.position;
  sample.du = second.du;
  sample.dv = second.dv;
  sample.normal = normalized(cross(sample.du, sample.dv));
  return sample;
}

}  // namespace

LimitSample LimitEvaluator::evaluate(int32_t face, double u, double v) const {
  check_face(face);
  if (goes_down(face)) {
    check_domain(parameterization(face), face, u, v);
    return first_order(evaluate_down(face, u, v));
  }
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  check_domain(surface.GetParameterization(), face, u, v);
  const double uv[2] = {u, v};
  return evaluate_initialised(surface, uv);
}

LimitSecondSample LimitEvaluator::evaluate_second_initialised(const Bfr::Surface<double>& surface,
                                                              const double uv[2]) const {
  std::vector<double> patch_points(3 * static_cast<std::size_t>(surface.GetNumPatchPoints()));
  surface.PreparePatchPoints(positions_.data(), 3, patch_points.data(), 3);
  LimitSecondSample sample;
  surface.Evaluate(uv, patch_points.data(), 3, sample.position.data(), sample.du.data(),
                   sample.dv.data(), sample.duu.data(), sample.duv.data(), sample.dvv.data());
  return sample;
}

LimitSecondSample LimitEvaluator::evaluate_second(int32_t face, double u, double v) const {
  check_face(face);
  if (goes_down(face)) {
    check_domain(parameterization(face), face, u, v);
    return evaluate_down(face, u, v);
  }
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  check_domain(surface.GetParameterization(), face, u, v);
  const double uv[2] = {u, v};
  return evaluate_second_initialised(surface, uv);
}

LimitSecondSample LimitEvaluator::evaluate_second_corner(int32_t face, int32_t corner) const {
  check_face(face);
  double uv[2];
  if (goes_down(face)) {
    parameterization(face).GetVertexCoord(corner, uv);
    return evaluate_down(face, uv[0], uv[1]);
  }
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  surface.GetParameterization().GetVertexCoord(corner, uv);
  return evaluate_second_initialised(surface, uv);
}

LimitSample LimitEvaluator::evaluate_corner(int32_t face, int32_t corner) const {
  check_face(face);
  double uv[2];
  if (goes_down(face)) {
    parameterization(face).GetVertexCoord(corner, uv);
    return first_order(evaluate_down(face, uv[0], uv[1]));
  }
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  surface.GetParameterization().GetVertexCoord(corner, uv);
  return evaluate_initialised(surface, uv);
}

}  // namespace linea::subdiv
