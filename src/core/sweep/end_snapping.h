// Moving the end points of each section copy onto the surface (SPEC 2.5 step 6).
#pragma once

#include <vector>

#include "core/curves/vec3_ops.h"
#include "core/mesh/control_mesh.h"

namespace linea::sweep {

using curves::Vec3;

// The point where the line from `inner` through `end` meets the faces (the
// hit nearest to `end`, extending the end segment up to 4 times its length
// when the copy does not reach the mesh). The copy itself is neither rotated
// nor translated: only its end point moves, so the surface keeps priority.
// When the line misses (an end segment parallel to the faces), the end moves
// along `normal` onto them instead; when that misses too, it stays.
Vec3 snap_end_onto_faces(const mesh::ControlMesh& mesh, const std::vector<int32_t>& faces,
                         const Vec3& inner, const Vec3& end, const Vec3& normal);

}  // namespace linea::sweep
