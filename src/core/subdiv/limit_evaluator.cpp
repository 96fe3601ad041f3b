// Exact limit-surface evaluation per control face with OpenSubdiv's Bfr layer.
#include "core/subdiv/limit_evaluator.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/vec3.h"

namespace linea::subdiv {

namespace Bfr = OpenSubdiv::Bfr;

LimitEvaluator::LimitEvaluator(const mesh::MeshData& base, const SurfaceOptions& options)
    : refiner_(make_topology_refiner(base, options)),
      factory_(std::make_unique<Bfr::RefinerSurfaceFactory<>>(*refiner_)),
      positions_(base.positions) {}

std::size_t LimitEvaluator::face_count() const {
  return static_cast<std::size_t>(refiner_->GetLevel(0).GetNumFaces());
}

bool LimitEvaluator::has_limit(int32_t face) const { return factory_->FaceHasLimitSurface(face); }

void LimitEvaluator::init_surface(int32_t face, Bfr::Surface<double>& surface) const {
  if (face < 0 || static_cast<std::size_t>(face) >= face_count()) {
    throw Error(Status::out_of_range, "face: " + std::to_string(face) +
                                          " is not a face of the control mesh (it has " +
                                          std::to_string(face_count()) + " faces)");
  }
  if (!factory_->InitVertexSurface(face, &surface)) {
    throw Error(Status::invalid_argument,
                "face: " + std::to_string(face) + " has no limit surface (it is a hole, or a boundary face under "
                    "the 'none' boundary rule)");
  }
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

void LimitEvaluator::check_domain(const Bfr::Surface<double>& surface, int32_t face, double u,
                                  double v) {
  const Bfr::Parameterization param = surface.GetParameterization();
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

LimitSample LimitEvaluator::evaluate(int32_t face, double u, double v) const {
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  check_domain(surface, face, u, v);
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
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  check_domain(surface, face, u, v);
  const double uv[2] = {u, v};
  return evaluate_second_initialised(surface, uv);
}

LimitSecondSample LimitEvaluator::evaluate_second_corner(int32_t face, int32_t corner) const {
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  double uv[2];
  surface.GetParameterization().GetVertexCoord(corner, uv);
  return evaluate_second_initialised(surface, uv);
}

LimitSample LimitEvaluator::evaluate_corner(int32_t face, int32_t corner) const {
  Bfr::Surface<double> surface;
  init_surface(face, surface);
  double uv[2];
  surface.GetParameterization().GetVertexCoord(corner, uv);
  return evaluate_initialised(surface, uv);
}

}  // namespace linea::subdiv
