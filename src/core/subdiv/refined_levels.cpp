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
    : refiner_(make_topology_refiner(base, options)), level_(level) {
  Far::TopologyRefiner::UniformOptions uniform(level);
  uniform.fullTopologyInLastLevel = true;  // edges of the last level carry its creases
  refiner_->RefineUniform(uniform);
  interpolate_positions(*refiner_, base.positions, positions_);
}

}  // namespace linea::subdiv
