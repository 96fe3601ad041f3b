// A control face's limit evaluated on its child faces one Catmull-Clark level down.
#pragma once

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/limit_evaluator.h"

namespace linea::subdiv {

// Subdivision does not change the limit surface: the limit of a control face
// at (u, v) is the limit of the child face that covers (u, v) after one
// refinement, at the matching child coordinates. Linea evaluates this way
// the faces that OpenSubdiv's own patch of the face would get wrong
// (subdiv/fold_hazard.h); one level down they are regular enough for Bfr.
// Catmull-Clark only (quad and quad-subface parameterisations).
class ChildFaceEvaluation {
 public:
  // O(mesh): one uniform refinement. Throws Error(invalid_mesh) when the
  // refined mesh still has a face that Bfr would misread.
  ChildFaceEvaluation(const mesh::MeshData& base, const SurfaceOptions& options);
  ~ChildFaceEvaluation();
  ChildFaceEvaluation(const ChildFaceEvaluation&) = delete;
  ChildFaceEvaluation& operator=(const ChildFaceEvaluation&) = delete;

  // Position and first and second derivatives with respect to the parent
  // face's (u, v) in `param` (its Bfr parameterisation; (u, v) checked by the caller).
  LimitSecondSample evaluate(int32_t face, const OpenSubdiv::Bfr::Parameterization& param, double u,
                             double v) const;

 private:
  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;  // the base refined once
  std::unique_ptr<LimitEvaluator> children_;                   // over level 1 of refiner_
};

}  // namespace linea::subdiv
