// Uniform OpenSubdiv refinement of a control mesh in double precision.
#include "core/subdiv/refined_levels.h"

#include <opensubdiv/far/primvarRefiner.h>

#include "core/subdiv/osd_topology.h"
#include "core/subdiv/point_array.h"

namespace linea::subdiv {

void interpolate_positions(const Far::TopologyRefiner& refiner, const std::vector<double>& base,
                           std::vector<std::vector<double>>& levels) {
  const int max_level = refiner.GetMaxLevel();
  levels.resize(static_cast<std::size_t>(max_level) + 1);
  Far::PrimvarRefinerReal<double> primvar(refiner);
  for (int level = 1; level <= max_level; ++level) {
    auto& out = levels[level];
    out.assign(3 * static_cast<std::size_t>(refiner.GetLevel(level).GetNumVertices()), 0.0);
    const std::vector<double>& in = level == 1 ? base : levels[level - 1];
    PointArray src{const_cast<double*>(in.data())};
    PointArray dst{out.data()};
    primvar.Interpolate(level, src, dst);
  }
}

RefinedLevels::RefinedLevels(const mesh::MeshData& base, const SurfaceOptions& options, int level)
    : refiner_(make_topology_refiner(base, options)), options_(options), level_(level) {
  topology_.face_sizes = base.face_sizes;
  topology_.face_vertices = base.face_vertices;
  topology_.creases = base.creases;
  topology_.corners = base.corners;
  topology_.holes = base.holes;
  refiner_->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
  interpolate_positions(*refiner_, base.positions, positions_);
}

std::unique_ptr<RefinedLevels> RefinedLevels::copy_editable() const {
  if (!editable_) return nullptr;
  std::unique_ptr<RefinedLevels> copy(new RefinedLevels(options_, level_));
  copy->editable_ = std::make_unique<EditableLevels>(*editable_);
  copy->positions_ = positions_;
  return copy;
}

EditableLevels& RefinedLevels::make_editable() {
  if (!editable_) {
    editable_ = std::make_unique<EditableLevels>(*refiner_, options_);
    refiner_.reset();
    with_edges_.reset();
    topology_ = mesh::MeshData{};
  }
  return *editable_;
}

const Far::TopologyRefiner& RefinedLevels::refiner_with_edges() const {
  if (!with_edges_) {
    // The factory takes its vertex count from the positions; their values do not matter.
    mesh::MeshData counted = topology_;
    counted.positions.assign(3 * static_cast<std::size_t>(refiner_->GetLevel(0).GetNumVertices()), 0.0);
    // Kept only once refined: running out of memory half-way leaves none.
    std::unique_ptr<Far::TopologyRefiner> built = make_topology_refiner(counted, options_);
    Far::TopologyRefiner::UniformOptions uniform(level_);
    uniform.fullTopologyInLastLevel = true;
    built->RefineUniform(uniform);
    with_edges_ = std::move(built);
  }
  return *with_edges_;
}

}  // namespace linea::subdiv
