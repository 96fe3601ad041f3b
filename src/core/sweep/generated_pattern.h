// Generated patterns: copies of a directrix translated along a direction or rotated about an axis,
// re-projected onto the surface and snapped onto edge paths (SPEC 2.7).
#pragma once

#include <vector>

#include "core/curves/vec3_ops.h"
#include "core/mesh/control_mesh.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

struct PatternTransform {
  enum class Kind { translation, rotation } kind = Kind::translation;
  Vec3 step{0, 0, 0};            // translation: the offset from one copy to the next
  Vec3 axis_point{0, 0, 0};      // rotation: a point of the axis ...
  Vec3 axis_direction{0, 0, 1};  // ... its direction ...
  double angle = 0.0;            // ... and the angle from one copy to the next, in radians
};

// The directrices of `count` members: the base path itself, then copy k
// (k = 1 .. count-1) of its vertex positions moved k times by the transform,
// each point projected onto the nearest face of the control mesh and the
// result snapped onto an edge path within half the base path's mean edge
// length. Throws Error(invalid_argument) naming "pattern" or
// "pattern.member[k]" when a copy leaves the surface or finds no edge path.
std::vector<DirectrixParams> generate_pattern_selections(const mesh::ControlMesh& mesh,
                                                         const DirectrixParams& base, int count,
                                                         const PatternTransform& transform);

}  // namespace linea::sweep
