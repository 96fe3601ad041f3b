// Exact limit-surface evaluation per control face with OpenSubdiv's Bfr layer.
#pragma once

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <array>
#include <memory>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface.h"

namespace linea::subdiv {

class ChildFaceEvaluation;

// A limit point with its first and second partial derivatives (no normal).
struct LimitSecondSample {
  std::array<double, 3> position{};
  std::array<double, 3> du{};
  std::array<double, 3> dv{};
  std::array<double, 3> duu{};
  std::array<double, 3> duv{};
  std::array<double, 3> dvv{};
};

// Holds the topology and positions it was built from; rebuilt after an edit.
class LimitEvaluator {
 public:
  LimitEvaluator(const mesh::MeshData& base, const SurfaceOptions& options);
  ~LimitEvaluator();
  LimitEvaluator(const LimitEvaluator&) = delete;
  LimitEvaluator& operator=(const LimitEvaluator&) = delete;

  // (u, v) in the face's Bfr::Parameterization.
  LimitSample evaluate(int32_t face, double u, double v) const;
  // The limit at a corner of a face, i.e. the limit point of that control vertex.
  LimitSample evaluate_corner(int32_t face, int32_t corner) const;
  // As evaluate / evaluate_corner, with the second derivatives (for curvature).
  LimitSecondSample evaluate_second(int32_t face, double u, double v) const;
  LimitSecondSample evaluate_second_corner(int32_t face, int32_t corner) const;
  std::size_t face_count() const;
  // False for hole faces, and for boundary faces under the "none" boundary rule.
  bool has_limit(int32_t face) const;

 private:
  LimitSample evaluate_initialised(const OpenSubdiv::Bfr::Surface<double>& surface,
                                   const double uv[2]) const;
  LimitSecondSample evaluate_second_initialised(const OpenSubdiv::Bfr::Surface<double>& surface,
                                                const double uv[2]) const;
  void check_face(int32_t face) const;
  void init_surface(int32_t face, OpenSubdiv::Bfr::Surface<double>& surface) const;
  // Throws unless (u, v) lies in the face's parameter domain.
  static void check_domain(const OpenSubdiv::Bfr::Parameterization& param, int32_t face, double u, double v);
  // Faces that Bfr would misread (subdiv/fold_hazard.h) go one level down.
  bool goes_down(int32_t face) const;
  OpenSubdiv::Bfr::Parameterization parameterization(int32_t face) const;
  LimitSecondSample evaluate_down(int32_t face, double u, double v) const;

  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;
  std::unique_ptr<OpenSubdiv::Bfr::RefinerSurfaceFactory<>> factory_;
  std::vector<double> positions_;  // 3 per control vertex, as when built
  std::vector<char> goes_down_;     // per face, see goes_down()
  std::unique_ptr<ChildFaceEvaluation> down_;  // only when some face goes down
};

}  // namespace linea::subdiv
