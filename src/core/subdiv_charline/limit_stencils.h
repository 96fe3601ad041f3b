// Limit stencils of a Catmull-Clark control mesh: limit points and derivatives as weights of control points.
#pragma once

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface_options.h"
#include "core/subdiv/vec3.h"

namespace linea::subdiv_charline {

using Vec3 = subdiv::Vec3;

// A point of the limit surface: control face and (s, t) in the face's own
// parameterisation (the unit square for a quad).
struct FacePoint {
  int face = 0;
  double s = 0.0;
  double t = 0.0;
};

// P = Σ p[k] x[nodes[k]], Pu = Σ du[k] x[nodes[k]], Pv = Σ dv[k] x[nodes[k]]:
// the limit surface and its first derivatives at one point, linear in the
// control points (OpenSubdiv's Bfr::Surface::EvaluateStencil).
struct LimitStencil {
  FacePoint where;
  std::vector<int> nodes;
  std::vector<double> p, du, dv;
  // Second derivatives, only filled by LimitStencils::stencil_second.
  std::vector<double> duu, duv, dvv;
};

// The limit point of `stencil` over `positions` (3 doubles per control point).
Vec3 apply(const std::vector<double>& weights, const std::vector<int>& nodes,
           const std::vector<double>& positions);

// OpenSubdiv's limit surface of a control mesh, face by face. The stencils
// depend only on the topology (and creases), never on the positions: that
// is why a subdivision surface deforms by the Force Density Method exactly
// like a B-spline — its limit points are fixed linear combinations of the
// control points. The Bfr surfaces of the faces are built on first use.
//
// Only quad faces are evaluated (the parameterisation the projection
// walks), and not those whose Bfr patch OpenSubdiv 3.5 would build wrongly
// (subdiv/fold_hazard.h); other faces answer has_limit() = false.
class LimitStencils {
 public:
  LimitStencils(const mesh::MeshData& data, const subdiv::SurfaceOptions& options);
  LimitStencils(const LimitStencils&) = delete;
  LimitStencils& operator=(const LimitStencils&) = delete;

  int face_count() const { return face_count_; }
  int vertex_count() const { return vertex_count_; }
  bool has_limit(int face) const;
  // The control vertices of a face (its own loop, not the stencil's support).
  const std::vector<int>& face_vertices(int face) const { return loops_[static_cast<std::size_t>(face)]; }

  // (s, t) is clamped into the unit square.
  LimitStencil stencil(const FacePoint& where) const;
  LimitStencil stencil_second(const FacePoint& where) const;

 private:
  const OpenSubdiv::Bfr::Surface<double>& surface(int face) const;

  int face_count_ = 0;
  int vertex_count_ = 0;
  std::vector<std::vector<int>> loops_;
  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;
  std::unique_ptr<OpenSubdiv::Bfr::RefinerSurfaceFactory<>> factory_;
  mutable std::vector<std::unique_ptr<OpenSubdiv::Bfr::Surface<double>>> surfaces_;
  mutable std::vector<std::vector<int>> support_;
  std::vector<char> fold_hazard_;  // faces Bfr would misread (subdiv/fold_hazard.h): not evaluated
};

}  // namespace linea::subdiv_charline
