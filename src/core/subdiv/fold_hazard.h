// Faces whose limit patch OpenSubdiv 3.5's Bfr layer would build from uninitialised crease data.
#pragma once

#include <opensubdiv/far/topologyLevel.h>

#include <vector>

namespace linea::subdiv {

// One flag per face of `level`. OpenSubdiv 3.5.0's Bfr::IrregularPatchBuilder,
// for a face whose corner is an interior vertex of valence 2 (its faces may
// overlap) and that has a boundary edge, appends the boundary's sharp edges
// at the start of its crease array instead of after the creases it gathered:
// as soon as one crease was gathered, the patch reads crease vertex pairs
// that were never written, and can crash (bfr/irregularPatchBuilder.cpp,
// Build() and sharpenBoundaryControlEdges()). A face is flagged when
//   - one of its corners is a non-boundary vertex with exactly two faces,
//   - one of its edges has fewer or more than two faces or is infinitely
//     sharp (Bfr may treat it as a boundary), and
//   - some edge at one of its corners, other than a boundary edge, is sharp
//     (semi-sharp or infinitely sharp),
// which holds for every face the bug reaches (and a few more: a flagged face
// is evaluated another, exact way, so flagging too many costs only time).
// O(sum over faces of their corners' valences).
std::vector<char> faces_with_fold_hazard(const OpenSubdiv::Far::TopologyLevel& level);

}  // namespace linea::subdiv
