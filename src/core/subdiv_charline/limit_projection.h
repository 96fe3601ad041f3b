// Closest points on the limit surface of a control mesh: a sample cloud, then Newton in the best faces.
#pragma once

#include <vector>

#include "core/subdiv_charline/limit_stencils.h"
#include "core/subdiv_charline/solve_footprint.h"

namespace linea::subdiv_charline {

struct LimitProjection {
  FacePoint where;
  Vec3 point{};
  double distance = 0.0;
};

// The limit surface of `stencils` over one set of control-point positions.
// Every quad face is sampled on a samples x samples grid once; a query
// starts Newton (Gauss-Newton on |S - q|², clamped to the face's unit
// square) in the faces of the few nearest samples and keeps the best. A
// minimum on a face's border is shared with its neighbour, which is among
// the candidates as well, so the walk never needs to cross faces.
class LimitProjector {
 public:
  LimitProjector(const LimitStencils& stencils, const std::vector<double>& positions,
                 int samples = kCloudSamples);

  const LimitStencils& stencils() const { return stencils_; }
  const std::vector<double>& positions() const { return positions_; }

  Vec3 point(const FacePoint& where) const;
  LimitProjection project(const Vec3& query) const;
  // Newton from `start`, inside start.face only.
  LimitProjection project_in_face(const Vec3& query, const FacePoint& start) const;

  // The samples of the cloud (for area tests), with where they are.
  const std::vector<FacePoint>& sample_points() const { return sample_where_; }
  const std::vector<Vec3>& sample_positions() const { return sample_xyz_; }

  // From now on every project() adds its reach and the faces of the
  // samples within it to `footprint` (nullptr: stop).
  void observe(SolveFootprint* footprint) { footprint_ = footprint; }

 private:
  const LimitStencils& stencils_;
  std::vector<double> positions_;
  std::vector<FacePoint> sample_where_;
  std::vector<Vec3> sample_xyz_;
  SolveFootprint* footprint_ = nullptr;
};

}  // namespace linea::subdiv_charline
