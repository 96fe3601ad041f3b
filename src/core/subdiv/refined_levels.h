// Uniform OpenSubdiv refinement of a control mesh, kept as OpenSubdiv's own flat levels.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

namespace Far = OpenSubdiv::Far;

// Positions of levels 1..level() interpolated in double precision; the
// topology of every level is read from the refiner on demand. The last
// level is refined the way OpenSubdiv does by default, faces and vertices
// only (full topology there doubles the cost of a refinement, measured);
// its edges are built on the first query that needs them.
class RefinedLevels {
 public:
  RefinedLevels(const mesh::MeshData& base, const SurfaceOptions& options, int level);
  RefinedLevels(const RefinedLevels&) = delete;
  RefinedLevels& operator=(const RefinedLevels&) = delete;

  int level() const { return level_; }
  // Counts, faces and vertex sharpness of every level.
  const Far::TopologyRefiner& refiner() const { return *refiner_; }
  // The same refinement with the last level's edges too (creases, limit points).
  const Far::TopologyRefiner& refiner_with_edges() const;
  // 3 doubles per vertex of `level` (1..level()).
  const std::vector<double>& positions(int level) const { return positions_[level]; }
  // For an update of the positions that keeps the topology (subdiv/refined_update.h).
  std::vector<double>& positions(int level) { return positions_[level]; }

 private:
  std::unique_ptr<Far::TopologyRefiner> refiner_;
  mutable std::unique_ptr<Far::TopologyRefiner> with_edges_;
  mesh::MeshData topology_;  // the base mesh without positions, to build with_edges_
  SurfaceOptions options_;
  std::vector<std::vector<double>> positions_;  // index 0 unused
  int level_;
};

// Interpolates 3-vectors through a refiner level by level, in double precision.
void interpolate_positions(const Far::TopologyRefiner& refiner, const std::vector<double>& base,
                           std::vector<std::vector<double>>& levels);

}  // namespace linea::subdiv
