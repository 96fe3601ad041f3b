// Closest points on the limit surface: the sample cloud and the per-face Newton iteration.
#include "core/subdiv_charline/limit_projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"

namespace linea::subdiv_charline {

namespace {

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double length(const Vec3& a) { return std::sqrt(subdiv::dot(a, a)); }

}  // namespace

LimitProjector::LimitProjector(const LimitStencils& stencils, const std::vector<double>& positions,
                               int samples)
    : stencils_(stencils), positions_(positions) {
  const int n = std::max(samples, 2);
  for (int f = 0; f < stencils.face_count(); ++f) {
    if (!stencils.has_limit(f)) continue;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const FacePoint where{f, (a + 0.5) / n, (b + 0.5) / n};
        sample_where_.push_back(where);
        sample_xyz_.push_back(point(where));
      }
    }
  }
  if (sample_where_.empty()) {
    throw Error(Status::invalid_argument,
                "surface: the control mesh has no quad face with a limit surface");
  }
}

Vec3 LimitProjector::point(const FacePoint& where) const {
  const LimitStencil s = stencils_.stencil(where);
  return apply(s.p, s.nodes, positions_);
}

LimitProjection LimitProjector::project_in_face(const Vec3& query, const FacePoint& start) const {
  FacePoint at{start.face, std::clamp(start.s, 0.0, 1.0), std::clamp(start.t, 0.0, 1.0)};
  LimitStencil st = stencils_.stencil(at);
  Vec3 p = apply(st.p, st.nodes, positions_);
  double best = length(minus(p, query));
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Vec3 du = apply(st.du, st.nodes, positions_);
    const Vec3 dv = apply(st.dv, st.nodes, positions_);
    const Vec3 r = minus(p, query);
    // Gauss-Newton: [du·du du·dv; du·dv dv·dv] δ = −[du·r; dv·r].
    const double a = subdiv::dot(du, du), b = subdiv::dot(du, dv), c = subdiv::dot(dv, dv);
    const double gu = subdiv::dot(du, r), gv = subdiv::dot(dv, r);
    const double det = a * c - b * b;
    if (!(det > 1e-300)) break;
    double ds = -(c * gu - b * gv) / det;
    double dt = -(a * gv - b * gu) / det;
    bool improved = false;
    for (int halving = 0; halving < 30 && !improved; ++halving) {
      const FacePoint trial{at.face, std::clamp(at.s + ds, 0.0, 1.0),
                            std::clamp(at.t + dt, 0.0, 1.0)};
      LimitStencil trial_st = stencils_.stencil(trial);
      const Vec3 trial_p = apply(trial_st.p, trial_st.nodes, positions_);
      const double d = length(minus(trial_p, query));
      if (d < best || (d == best && trial.s == at.s && trial.t == at.t)) {
        const double moved = std::abs(trial.s - at.s) + std::abs(trial.t - at.t);
        improved = d < best;
        at = trial;
        st = std::move(trial_st);
        p = trial_p;
        best = d;
        if (moved < 1e-15) return {at, p, best};
      } else {
        ds *= 0.5;
        dt *= 0.5;
      }
    }
    if (!improved) break;
  }
  return {at, p, best};
}

LimitProjection LimitProjector::project(const Vec3& query) const {
  // The faces of the nearest samples, each once, nearest first.
  constexpr std::size_t candidates = 6;  // a vertex of valence up to 6 shares its corner
  std::vector<std::pair<double, std::size_t>> nearest;
  for (std::size_t k = 0; k < sample_xyz_.size(); ++k) {
    const double d = length(minus(sample_xyz_[k], query));
    nearest.emplace_back(d, k);
  }
  const std::size_t keep = std::min<std::size_t>(nearest.size(), 32);
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(keep),
                    nearest.end());
  if (footprint_ != nullptr && keep > 0) {
    // Every sample at or within the farthest kept one could have been kept.
    const double cutoff =
        keep < nearest.size() ? nearest[keep - 1].first : std::numeric_limits<double>::infinity();
    footprint_->reach.push_back({query, cutoff});
    footprint_->near_face.resize(static_cast<std::size_t>(stencils_.face_count()), 0);
    for (const auto& [d, k] : nearest)
      if (d <= cutoff) footprint_->near_face[static_cast<std::size_t>(sample_where_[k].face)] = 1;
  }
  std::vector<int> faces;
  LimitProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < keep && faces.size() < candidates; ++k) {
    const FacePoint& start = sample_where_[nearest[k].second];
    if (std::find(faces.begin(), faces.end(), start.face) != faces.end()) continue;
    faces.push_back(start.face);
    const LimitProjection p = project_in_face(query, start);
    if (p.distance < best.distance) best = p;
  }
  return best;
}

}  // namespace linea::subdiv_charline
