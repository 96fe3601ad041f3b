// A control face's limit evaluated on its child faces one Catmull-Clark level down.
#include "core/subdiv/child_face_evaluation.h"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.h"
#include "core/subdiv/fold_hazard.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/surface.h"

namespace linea::subdiv {

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;

namespace {

using Vec2 = std::array<double, 2>;
using Mat2 = std::array<std::array<double, 2>, 2>;  // [row][column]

// Where child face `corner` of a face lies in the face's parameter domain:
// the points V (the corner), E1 (middle of the edge leaving it) and E0
// (middle of the edge arriving at it); it covers V + a (E1 - V) + b (E0 - V)
// for a, b in [0, 1].
struct CornerRegion {
  Vec2 v, e1, e0;
};

CornerRegion corner_region(const Bfr::Parameterization& param, int corner) {
  CornerRegion r{};
  if (param.GetType() == Bfr::Parameterization::QUAD) {
    param.GetVertexCoord(corner, r.v.data());
    param.GetEdgeCoord(corner, 0.5, r.e1.data());
    param.GetEdgeCoord((corner + 3) % 4, 0.5, r.e0.data());
  } else {  // QUAD_SUBFACES: sub-face `corner`, normalised to [0, 1]^2
    const double origin[2] = {0.0, 0.0}, along[2] = {1.0, 0.0}, across[2] = {0.0, 1.0};
    param.ConvertNormalizedSubFaceToCoord(corner, origin, r.v.data());
    param.ConvertNormalizedSubFaceToCoord(corner, along, r.e1.data());
    param.ConvertNormalizedSubFaceToCoord(corner, across, r.e0.data());
  }
  return r;
}

int corner_at(const Bfr::Parameterization& param, double u, double v) {
  if (param.GetType() == Bfr::Parameterization::QUAD)
    return u < 0.5 ? (v < 0.5 ? 0 : 3) : (v < 0.5 ? 1 : 2);
  const double uv[2] = {u, v};
  return std::min(param.GetSubFace(uv), param.GetFaceSize() - 1);
}

Mat2 inverse(const Mat2& m) {
  const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  return {{{m[1][1] / det, -m[0][1] / det}, {-m[1][0] / det, m[0][0] / det}}};
}

Mat2 product(const Mat2& a, const Mat2& b) {
  Mat2 c{};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
  return c;
}

int local_index(const Far::ConstIndexArray& loop, int vertex) {
  for (int k = 0; k < loop.size(); ++k)
    if (loop[k] == vertex) return k;
  return -1;
}

// Level 1 of the base as arrays, with its creases, corners and holes.
mesh::MeshData level_one(const mesh::MeshData& base, const SurfaceOptions& options) {
  Surface refined(base, options);
  refined.refine(1);
  return refined.level_mesh_data(1, /*keep_holes=*/true);
}

}  // namespace

ChildFaceEvaluation::ChildFaceEvaluation(const mesh::MeshData& base, const SurfaceOptions& options)
    : refiner_(make_topology_refiner(base, options)) {
  Far::TopologyRefiner::UniformOptions uniform(1);
  uniform.fullTopologyInLastLevel = true;
  refiner_->RefineUniform(uniform);
  const std::vector<char> hazards = faces_with_fold_hazard(refiner_->GetLevel(1));
  const auto left = std::find(hazards.begin(), hazards.end(), 1);
  if (left != hazards.end()) {
    throw Error(Status::invalid_mesh,
                "mesh: OpenSubdiv cannot evaluate the limit surface next to face " +
                    std::to_string(left - hazards.begin()) +
                    " of the refined mesh (a fold round an interior vertex of valence 2 "
                    "at the boundary, with a crease)");
  }
  children_ = std::make_unique<LimitEvaluator>(level_one(base, options), options);
}

ChildFaceEvaluation::~ChildFaceEvaluation() = default;

LimitSecondSample ChildFaceEvaluation::evaluate(int32_t face, const Bfr::Parameterization& param,
                                                double u, double v) const {
  if (param.GetType() == Bfr::Parameterization::TRI) {
    throw Error(Status::unsupported,
                "face: " + std::to_string(face) +
                    " cannot be evaluated one level down (only Catmull-Clark faces are)");
  }
  const Far::TopologyLevel& parent = refiner_->GetLevel(0);
  const Far::TopologyLevel& child = refiner_->GetLevel(1);
  const int corner = corner_at(param, u, v);
  const int size = param.GetFaceSize();
  const int corner_child = parent.GetVertexChildVertex(parent.GetFaceVertices(face)[corner]);
  const int leaving_child = parent.GetEdgeChildVertex(parent.GetFaceEdges(face)[corner]);
  const int arriving_child =
      parent.GetEdgeChildVertex(parent.GetFaceEdges(face)[(corner + size - 1) % size]);

  // The child face at that corner, and where V, E1 and E0 sit in its own (s, t).
  int child_face = -1, k = -1, k1 = -1, k0 = -1;
  for (int candidate : parent.GetFaceChildFaces(face)) {
    const Far::ConstIndexArray loop = child.GetFaceVertices(candidate);
    k = local_index(loop, corner_child);
    k1 = local_index(loop, leaving_child);
    k0 = local_index(loop, arriving_child);
    if (k >= 0 && k1 >= 0 && k0 >= 0) {
      child_face = candidate;
      break;
    }
  }
  if (child_face < 0) {
    throw Error(Status::internal_error, "face: no child face of face " + std::to_string(face) +
                                            " at corner " + std::to_string(corner));
  }
  const Bfr::Parameterization child_param(refiner_->GetSchemeType(), 4);
  Vec2 q, q1, q0;
  child_param.GetVertexCoord(k, q.data());
  child_param.GetVertexCoord(k1, q1.data());
  child_param.GetVertexCoord(k0, q0.data());

  // (s, t) = q + R A^-1 ((u, v) - V): A spans the region in the parent's
  // domain, R the same corners in the child's.
  const CornerRegion region = corner_region(param, corner);
  const Mat2 a{{{region.e1[0] - region.v[0], region.e0[0] - region.v[0]},
                {region.e1[1] - region.v[1], region.e0[1] - region.v[1]}}};
  const Mat2 r{{{q1[0] - q[0], q0[0] - q[0]}, {q1[1] - q[1], q0[1] - q[1]}}};
  const Mat2 jac = product(r, inverse(a));  // d(s, t) / d(u, v)
  const double du = u - region.v[0], dv = v - region.v[1];
  const double s = std::clamp(q[0] + jac[0][0] * du + jac[0][1] * dv, 0.0, 1.0);
  const double t = std::clamp(q[1] + jac[1][0] * du + jac[1][1] * dv, 0.0, 1.0);

  const LimitSecondSample c = children_->evaluate_second(child_face, s, t);
  LimitSecondSample out;
  out.position = c.position;
  for (int i = 0; i < 3; ++i) {
    out.du[i] = c.du[i] * jac[0][0] + c.dv[i] * jac[1][0];
    out.dv[i] = c.du[i] * jac[0][1] + c.dv[i] * jac[1][1];
    out.duu[i] = jac[0][0] * jac[0][0] * c.duu[i] + 2.0 * jac[0][0] * jac[1][0] * c.duv[i] +
                 jac[1][0] * jac[1][0] * c.dvv[i];
    out.duv[i] = jac[0][0] * jac[0][1] * c.duu[i] +
                 (jac[0][0] * jac[1][1] + jac[1][0] * jac[0][1]) * c.duv[i] +
                 jac[1][0] * jac[1][1] * c.dvv[i];
    out.dvv[i] = jac[0][1] * jac[0][1] * c.duu[i] + 2.0 * jac[0][1] * jac[1][1] * c.duv[i] +
                 jac[1][1] * jac[1][1] * c.dvv[i];
  }
  return out;
}

}  // namespace linea::subdiv
