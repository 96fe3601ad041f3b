// Validation of a sweep feature's parameters before anything is built (SPEC 2.3).
#pragma once

#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/sweep/diagnostic.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

struct CheckTolerances {
  // Largest distance of a section point from its best-fit plane, relative to
  // the section's size (bounding-box diagonal).
  double planarity = 1e-4;
  // Points closer than this (relative to the section's size) are the same point.
  double coincidence = 1e-9;
  // Scale factors closer than this (relative to max(1, |a|, |b|)) are equal.
  double scale = 1e-9;
};

// Every failed check of SPEC 2.3 at once (never just the first), in a stable
// order: section, directrix, scaling, insertion. Empty means the parameters are
// consistent. Only the fields the class and behaviour use are checked (a
// constant behaviour's k0/k1 are ignored, so are the vertex path of a
// boss/pocket and the curve of the other classes). Nothing is modified.
//
// Not checked here, because it needs the feature's construction: whether the
// section's footprint fits the directrix's 1-ring at the insertion level, and
// whether the insertion level exists on the surface (this only sees the
// control mesh).
std::vector<Diagnostic> check_feature(const FeatureParams& params, const mesh::ControlMesh& mesh,
                                      const CheckTolerances& tolerances = {});

}  // namespace linea::sweep
