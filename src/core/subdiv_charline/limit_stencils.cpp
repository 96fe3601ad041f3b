// Limit stencils from OpenSubdiv's Bfr layer, cached per control face.
#include "core/subdiv_charline/limit_stencils.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/subdiv/fold_hazard.h"
#include "core/subdiv/osd_topology.h"

namespace linea::subdiv_charline {

namespace Bfr = OpenSubdiv::Bfr;

Vec3 apply(const std::vector<double>& weights, const std::vector<int>& nodes,
           const std::vector<double>& positions) {
  Vec3 out{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::size_t base = 3 * static_cast<std::size_t>(nodes[k]);
    for (std::size_t c = 0; c < 3; ++c) out[c] += weights[k] * positions[base + c];
  }
  return out;
}

LimitStencils::LimitStencils(const mesh::MeshData& data, const subdiv::SurfaceOptions& options)
    : face_count_(static_cast<int>(data.face_count())),
      vertex_count_(static_cast<int>(data.vertex_count())),
      refiner_(subdiv::make_topology_refiner(data, options)),
      factory_(std::make_unique<Bfr::RefinerSurfaceFactory<>>(*refiner_)),
      surfaces_(data.face_count()),
      support_(data.face_count()),
      fold_hazard_(subdiv::faces_with_fold_hazard(refiner_->GetLevel(0))) {
  std::size_t offset = 0;
  loops_.reserve(data.face_count());
  for (int32_t size : data.face_sizes) {
    loops_.emplace_back(data.face_vertices.begin() + static_cast<std::ptrdiff_t>(offset),
                        data.face_vertices.begin() + static_cast<std::ptrdiff_t>(offset + size));
    offset += static_cast<std::size_t>(size);
  }
}

bool LimitStencils::has_limit(int face) const {
  if (face < 0 || face >= face_count_) return false;
  return loops_[static_cast<std::size_t>(face)].size() == 4 && !fold_hazard_[static_cast<std::size_t>(face)] &&
         factory_->FaceHasLimitSurface(face);
}

const Bfr::Surface<double>& LimitStencils::surface(int face) const {
  if (!has_limit(face)) {
    throw Error(Status::invalid_argument,
                "face: " + std::to_string(face) +
                    " is not a quad with a limit surface (holes, boundary faces under the 'none' "
                    "rule, non-quad faces and faces folded round a valence-2 vertex at the boundary next "
                    "to a crease are not evaluated)");
  }
  auto& slot = surfaces_[static_cast<std::size_t>(face)];
  if (!slot) {
    auto s = std::make_unique<Bfr::Surface<double>>();
    if (!factory_->InitVertexSurface(face, s.get())) {
      throw Error(Status::internal_error,
                  "face: OpenSubdiv built no limit surface for face " + std::to_string(face));
    }
    std::vector<int> indices(static_cast<std::size_t>(s->GetNumControlPoints()));
    s->GetControlPointIndices(indices.data());
    support_[static_cast<std::size_t>(face)] = std::move(indices);
    slot = std::move(s);
  }
  return *slot;
}

namespace {

FacePoint clamped(const FacePoint& where) {
  return {where.face, std::clamp(where.s, 0.0, 1.0), std::clamp(where.t, 0.0, 1.0)};
}

}  // namespace

LimitStencil LimitStencils::stencil(const FacePoint& where) const {
  const Bfr::Surface<double>& s = surface(where.face);
  LimitStencil out;
  out.where = clamped(where);
  out.nodes = support_[static_cast<std::size_t>(where.face)];
  const std::size_t n = out.nodes.size();
  out.p.resize(n);
  out.du.resize(n);
  out.dv.resize(n);
  const double uv[2] = {out.where.s, out.where.t};
  s.EvaluateStencil(uv, out.p.data(), out.du.data(), out.dv.data());
  return out;
}

LimitStencil LimitStencils::stencil_second(const FacePoint& where) const {
  const Bfr::Surface<double>& s = surface(where.face);
  LimitStencil out;
  out.where = clamped(where);
  out.nodes = support_[static_cast<std::size_t>(where.face)];
  const std::size_t n = out.nodes.size();
  for (auto* w : {&out.p, &out.du, &out.dv, &out.duu, &out.duv, &out.dvv}) w->resize(n);
  const double uv[2] = {out.where.s, out.where.t};
  s.EvaluateStencil(uv, out.p.data(), out.du.data(), out.dv.data(), out.duu.data(),
                    out.duv.data(), out.dvv.data());
  return out;
}

}  // namespace linea::subdiv_charline
