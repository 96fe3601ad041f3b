// A section wider than the directrix 1-ring: the influence area widened ring by ring (SPEC 2.7).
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
  widened,   // the 1-ring, widened ring by ring (up to max_influence_rings) when the section's ends pass it
};

// The farthest ring a widened influence area reaches: a section wider than
// that, or whose widening meets the surface's boundary first, is refused.
constexpr int max_influence_rings = 8;

// Faces replaced by an insertion, each with its new loop. A loop index below
// the mesh's vertex count names a vertex kept in place; from there on it
// names the edit's t-th new vertex (mesh.vertex_count() + t).
using ReplacedFaces = std::map<int32_t, std::vector<int32_t>>;

// The faces of one side of a directrix vertex (`side`: its left or right
// faces in the split) and, `rings` - 1 times over, every face sharing with
// those a vertex that is neither on the directrix nor an anchor: the side's
// part of the `rings`-ring, where a section end wider than the 1-ring lands.
std::vector<int32_t> side_rings(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                                const std::vector<int32_t>& side, int rings);

// The section end replacing a directrix vertex on each side of its fan, as
// new-vertex indices of the edit (-1 where the end collapses, unsplit).
struct ColumnEnds {
  int32_t left = -1, right = -1;
};

struct WidenedRing {
  std::vector<int32_t> moved;   // ring vertices moved outward, ascending
  std::vector<Vec3> positions;  // where each goes: on an edge of its chain outward
  ReplacedFaces faces;          // the 1-ring's faces and those around a moved vertex
  int32_t rings = 2;            // the farthest ring whose vertices hold the moved ones
};

// The 1-ring `ring` (loops with the section ends in) would turn over: the
// outer vertices of its faces that the section's ends pass (the spokes: the
// loop neighbours of the directrix vertices in every face that turns over or
// twists) move outward. Each spoke's chain runs outward from it: its
// neighbour most aligned with the way away from the directrix outside the
// 1-ring, that vertex's own outside the 2-ring, and so on. The first chain
// vertex beyond the section end with room to spare (an eighth of its edge)
// stays; the chain vertices before it move,
// spaced evenly between the end and it (one vertex: half way), onto the
// chain's edge into that vertex, so they stay exactly on the surface before
// the feature. Faces that turn over because of a move move their own spokes
// in turn. `added` holds the positions of the edit's new vertices so far
// (the moved ones become the next, in the order of `moved`, and the loops of
// `faces` name them so). Throws FeatureBuildError(section_wider_than_ring,
// "section") naming a face that turns over or twists even so, or whose
// spoke's chain meets the surface's boundary (a kept vertex on it too), a
// crease or corner, the directrix, another chain, or the
// max_influence_rings-ring before a vertex beyond the end.
WidenedRing widen_rings(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                        const std::vector<ColumnEnds>& ends, const ReplacedFaces& ring,
                        const std::vector<Vec3>& added);

}  // namespace linea::sweep
