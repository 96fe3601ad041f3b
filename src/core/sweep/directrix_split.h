// How the directrix cuts its 1-ring: the faces on each side of every directrix vertex, and the end anchors.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/sweep/directrix_path.h"

namespace linea::sweep {

// The fan of one directrix vertex split by the directrix into the faces on
// its left (seen from outside, walking along d) and on its right.
struct SplitVertex {
  int32_t vertex = -1;
  std::vector<int32_t> left_faces, right_faces;
};

// The cut the feature is glued into (SPEC 2.6). An open end either collapses
// (the section vanishes there: the endpoint stays and is not split) or is
// full size, and then the cut runs one edge further, to the anchor Pa: the
// neighbour of the endpoint most collinear with d.
struct DirectrixSplit {
  std::vector<int32_t> path;
  bool closed = false;
  bool start_collapses = false, end_collapses = false;
  int32_t start_anchor = -1, end_anchor = -1;  // Pa at full-size open ends
  // One per path vertex; vertex -1 where an end collapses (not split).
  std::vector<SplitVertex> columns;
};

// Throws Error(invalid_argument) naming the directrix vertex when the cut
// cannot be made: a vertex on the boundary, no anchor at an open end, an
// anchor on the directrix itself.
DirectrixSplit split_directrix(const mesh::ControlMesh& mesh, const DirectrixPath& path,
                               bool start_collapses, bool end_collapses);

}  // namespace linea::sweep
