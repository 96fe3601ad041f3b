// The feature mesh Mf and its gluing into the cut directrix 1-ring, as one local region edit (SPEC 2.5-2.6).
#pragma once

#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/mesh/region_edit.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

struct FeatureEdit {
  mesh::RegionEdit edit;
  std::size_t influence_faces = 0;     // faces of the directrix 1-ring that are replaced
  std::size_t section_points = 0;      // m: rows of Mf
  std::size_t directrix_vertices = 0;  // n: columns of Mf
};

// Builds the edit for a rib, groove, bump or cavity whose parameters passed
// check_feature. `normals` are the surface normals at the directrix vertices
// (in the order of the normalised path). The m x n feature mesh replaces the
// directrix: each directrix vertex is split into the snapped section ends
// (the left and right sides of its fan take one each), the section copies
// become quads between them, full-size open ends close with a fan of
// triangles to the anchor Pa, vanishing ends collapse onto the endpoint, and
// a 1-ring quad made concave is split in two triangles. Throws
// Error(invalid_argument) when the section is wider than the 1-ring (a face
// of the ring would turn over), naming the directrix vertex.
FeatureEdit build_feature_edit(const mesh::ControlMesh& mesh, const FeatureParams& params,
                               const std::vector<Vec3>& normals);

}  // namespace linea::sweep
