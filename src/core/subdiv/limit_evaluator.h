// Exact limit-surface evaluation per control face with OpenSubdiv's Bfr layer.
#pragma once

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface.h"

namespace linea::subdiv {

// Holds the topology and positions it was built from; rebuilt after an edit.
class LimitEvaluator {
 public:
  LimitEvaluator(const mesh::MeshData& base, const SurfaceOptions& options);

  // (u, v) in the face's Bfr::Parameterization.
  LimitSample evaluate(int32_t face, double u, double v) const;
  // The limit at a corner of a face, i.e. the limit point of that control vertex.
  LimitSample evaluate_corner(int32_t face, int32_t corner) const;
  std::size_t face_count() const;
  // False for hole faces, and for boundary faces under the "none" boundary rule.
  bool has_limit(int32_t face) const;

 private:
  LimitSample evaluate_initialised(const OpenSubdiv::Bfr::Surface<double>& surface,
                                   const double uv[2]) const;
  void init_surface(int32_t face, OpenSubdiv::Bfr::Surface<double>& surface) const;

  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;
  std::unique_ptr<OpenSubdiv::Bfr::RefinerSurfaceFactory<>> factory_;
  std::vector<double> positions_;  // 3 per control vertex, as when built
};

}  // namespace linea::subdiv
