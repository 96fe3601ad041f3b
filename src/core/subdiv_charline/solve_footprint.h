// What a character-line solve on a control mesh read beyond its own area: the reach of its closest-point searches.
#pragma once

#include <vector>

#include "core/subdiv/vec3.h"

namespace linea::subdiv_charline {

// The sample grids of the solve, shared with the code that checks a
// footprint (a cloud of kCloudSamples² points per face for the
// closest-point search, a (kSupportSamples + 1)² grid for the support test).
constexpr int kCloudSamples = 5;
constexpr int kSupportSamples = 8;

// One closest-point search: it read the samples within `cutoff` of `query`
// (the farthest of the few nearest it kept); a sample farther away cannot
// have changed its answer. `cutoff` is infinite when it kept every sample.
struct ProjectionReach {
  subdiv::Vec3 query{};
  double cutoff = 0.0;
};

// A ball that holds one limiting line's region (AreaPolygon): a point
// outside every ball lies outside the deformation area.
struct AreaBall {
  subdiv::Vec3 centre{};
  double radius = 0.0;
};

// Filled by apply_subdiv_character_line when asked. Everything the solve's
// result depends on is either in a near face's limit patch, next to a free
// node, or global: the diagonal, and the sample clouds searched for closest
// points, whose other samples are bounded by `reach` and `area`.
struct SolveFootprint {
  std::vector<char> near_face;  // per control face: one of its samples was read (in a reach or in the area)
  std::vector<ProjectionReach> reach;
  std::vector<AreaBall> area;
  std::vector<int> free_nodes;  // ascending
  double diagonal = 0.0;        // of the control mesh's bounding box
};

}  // namespace linea::subdiv_charline
