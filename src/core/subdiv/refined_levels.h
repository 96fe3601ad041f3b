// Uniform OpenSubdiv refinement of a control mesh, kept as OpenSubdiv's own flat levels.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/editable_levels.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

namespace Far = OpenSubdiv::Far;

// Positions of levels 1..level() interpolated in double precision; the
// topology of every level is read from the refiner on demand. The last
// level is refined the way OpenSubdiv does by default, faces and vertices
// only (full topology there doubles the cost of a refinement, measured);
// its edges are built on the first query that needs them.
//
// A topology edit of the control mesh that meets the levels makes them
// editable (make_editable): the topology moves into Linea's own
// EditableLevels, the refiner is dropped, and from then on the levels are
// read from and updated in that copy (subdiv/topology_update.h).
class RefinedLevels {
 public:
  RefinedLevels(const mesh::MeshData& base, const SurfaceOptions& options, int level);
  RefinedLevels(const RefinedLevels&) = delete;
  RefinedLevels& operator=(const RefinedLevels&) = delete;

  int level() const { return level_; }
  // Editable levels are copied as they are (their numbering is not a fresh
  // refinement's); others are refined again by the caller (nullptr).
  std::unique_ptr<RefinedLevels> copy_editable() const;
  bool editable() const { return editable_ != nullptr; }
  // Builds the own topology from the refiner (strong guarantee) and drops the refiner.
  EditableLevels& make_editable();
  const EditableLevels& editable_levels() const { return *editable_; }
  EditableLevels& editable_levels() { return *editable_; }
  std::vector<std::vector<double>>& all_positions() { return positions_; }
  // Counts, faces and vertex sharpness of every level (levels that are not editable).
  const Far::TopologyRefiner& refiner() const { return *refiner_; }
  // The same refinement with the last level's edges too (creases, limit points).
  const Far::TopologyRefiner& refiner_with_edges() const;
  // 3 doubles per vertex of `level` (1..level()).
  const std::vector<double>& positions(int level) const { return positions_[level]; }
  // For an update of the positions that keeps the topology (subdiv/refined_update.h).
  std::vector<double>& positions(int level) { return positions_[level]; }

 private:
  RefinedLevels(const SurfaceOptions& options, int level) : options_(options), level_(level) {}

  std::unique_ptr<Far::TopologyRefiner> refiner_;
  std::unique_ptr<EditableLevels> editable_;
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
