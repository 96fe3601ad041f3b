// The directrix as the construction sees it: a normalised vertex path and its polyline of
// positions.
#pragma once

#include <cstdint>
#include <vector>

#include "core/curves/polyline.h"
#include "core/mesh/control_mesh.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

// A vertex path with the closing vertex given once: for a closed path the
// last vertex joins vertices.front() and is not repeated.
struct DirectrixPath {
  std::vector<int32_t> vertices;
  bool closed = false;
};

// Accepts both spellings of a closed path (the closed flag, or the first
// vertex repeated at the end) and returns the single normal form. Only the
// one trailing repeat is dropped; nothing is validated here (see checks.h).
DirectrixPath normalise_directrix(const DirectrixParams& directrix);

// The positions of the path's vertices, closed when the path is. Throws
// Error(out_of_range) naming the first vertex index the mesh does not have.
curves::Polyline directrix_polyline(const DirectrixPath& path, const mesh::ControlMesh& mesh);

// The boss/pocket curve in space as a polyline; the closed flag, or a last
// point equal to the first, marks it closed (which the checks refuse for
// these classes).
curves::Polyline directrix_curve_polyline(const DirectrixParams& directrix);

// The class's directrix: the vertex path for rib/groove/bump/cavity, the
// curve in space for boss/pocket. Portion starts index its points.
curves::Polyline directrix_polyline(const FeatureParams& params, const mesh::ControlMesh& mesh);

}  // namespace linea::sweep
