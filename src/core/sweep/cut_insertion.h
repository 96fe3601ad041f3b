// A feature along a directrix curve cut into the control mesh: the cut and the feature as one local edit (SPEC 2.7).
#pragma once

#include <cstdint>
#include <vector>

#include "core/subdiv/surface.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/diagnostic.h"
#include "core/sweep/feature_builder.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

struct CutFeature {
  // Why the cut was refused: the cut's own sentence (directrix_curve), or
  // what the checks or the construction said of the feature along it.
  std::vector<Diagnostic> refused;
  // The cut and the feature as one region edit of the control mesh;
  // influence_faces counts the control-mesh faces it replaces.
  FeatureEdit feature;
  // The edge path the feature runs along, in the cut mesh: control-mesh
  // vertices keep their indices, the cut's t-th new vertex is vertex_count() + t.
  std::vector<int32_t> directrix;
};

// Cuts the control mesh of `surface` along params.directrix.snap_curve
// (cut_along_curve) and builds the feature along the cut's edge path, as one
// edit. The checks and the construction run on a copy of the crossed faces
// and three rings of faces around them, cut: everything the feature's 1-ring
// and the surface normals at the directrix see, so the cost follows the
// curve, not the mesh (the 2-ring, when `reach` lets a wide section widen
// the area to it, lies in the second; a wider widening is refused). Changes nothing.
CutFeature build_cut_feature(const subdiv::Surface& surface, const FeatureParams& params,
                             RingReach reach = RingReach::one_ring);

}  // namespace linea::sweep
