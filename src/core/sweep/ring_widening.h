// A section wider than the directrix 1-ring: the influence area widened to the 2-ring (SPEC 2.7).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "core/curves/vec3_ops.h"
#include "core/mesh/control_mesh.h"
#include "core/sweep/directrix_split.h"

namespace linea::sweep {

using curves::Vec3;

// How far the feature's influence area reaches from the directrix.
enum class RingReach {
  one_ring,  // the 1-ring only: a section that does not fit is refused
  two_ring,  // the 1-ring, widened to the 2-ring when the section's ends pass it
};

// Faces replaced by an insertion, each with its new loop. A loop index below
// the mesh's vertex count names a vertex kept in place; from there on it
// names the edit's t-th new vertex (mesh.vertex_count() + t).
using ReplacedFaces = std::map<int32_t, std::vector<int32_t>>;

// The faces of one side of a directrix vertex (`side`: its left or right
// faces in the split) and every face sharing with them a vertex that is
// neither on the directrix nor an anchor: the side's part of the 2-ring,
// where a section end wider than the 1-ring lands.
std::vector<int32_t> side_two_ring(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                                   const std::vector<int32_t>& side);

// The section end replacing a directrix vertex on each side of its fan, as
// new-vertex indices of the edit (-1 where the end collapses, unsplit).
struct ColumnEnds {
  int32_t left = -1, right = -1;
};

struct WidenedRing {
  std::vector<int32_t> moved;   // 1-ring vertices moved outward, ascending
  std::vector<Vec3> positions;  // where each goes: on its edge out to the 2-ring
  ReplacedFaces faces;          // the 1-ring's faces and the 2-ring's around a moved vertex
};

// The 1-ring `ring` (loops with the section ends in) would turn over: the
// outer vertices of its faces that the section's ends pass (the loop
// neighbours of the directrix vertices in every face that turns over or
// twists) move outward along their edge to the 2-ring's outer vertex beyond
// them, to half way between the end and that vertex, so they stay exactly on
// the surface before the feature. Faces that turn over because of a move
// move their own outer vertices in turn. `added` holds the positions of the
// edit's new vertices so far (the moved ones become the next, in the order
// of `moved`, and the loops of `faces` name them so). Throws
// FeatureBuildError(section_wider_than_ring, "section") naming a face of the
// 2-ring that turns over or twists even so, or whose outer vertex the end passes.
WidenedRing widen_to_two_ring(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                              const std::vector<ColumnEnds>& ends, const ReplacedFaces& ring,
                              const std::vector<Vec3>& added);

}  // namespace linea::sweep
