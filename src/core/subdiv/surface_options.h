// How a control mesh is subdivided: scheme and boundary rule.
#pragma once

#include "core/mesh/mesh_data.h"

namespace linea::subdiv {

struct SurfaceOptions {
  mesh::Scheme scheme = mesh::Scheme::catmull_clark;
  mesh::BoundaryInterpolation boundary = mesh::BoundaryInterpolation::edge_and_corner;
};

}  // namespace linea::subdiv
