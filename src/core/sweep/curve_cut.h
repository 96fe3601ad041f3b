// Cutting a control mesh along a directrix curve that follows no edge path, so that it runs along edges (SPEC 2.7).
#pragma once

#include <cstdint>
#include <vector>

#include "core/curves/polyline.h"
#include "core/mesh/control_mesh.h"
#include "core/mesh/region_edit.h"
#include "core/sweep/curve_snapping.h"

namespace linea::sweep {

// A crossing of the curve within this fraction of an edge's length from one
// of its ends is moved onto that end vertex (no sliver faces).
inline constexpr double cut_vertex_fraction = 0.25;

struct CurveCut {
  // The cut alone: every crossed face replaced by its pieces, a new vertex on
  // every crossed edge. Only crossed faces are removed, and no vertex is.
  mesh::RegionEdit edit;
  // The edge path along the curve in the cut mesh: indices below the mesh's
  // vertex count are its own vertices, vertex_count() + t is edit.new_vertices[t].
  std::vector<int32_t> path;
  bool closed = false;
};

// Walks the curve from face to face through the mesh's adjacency, starting at
// the mesh vertex nearest the curve's start, and cuts every face it crosses
// in two along the segment between the points where it enters and leaves it.
// Where the curve crosses an edge is where it passes through the plane of
// that edge and of the mean normal of its two faces; the new vertex lies on
// the edge there, or is the edge's end vertex when the crossing is within
// cut_vertex_fraction of it. The path starts at the vertex nearest the
// curve's start and ends at the vertex nearest its end (both within
// `tolerance` of the curve's ends, as for snapping); where the curve ends
// inside a face, the last piece runs from its last crossing to that vertex,
// which must be a corner of the face. A closed curve returns to its start.
//
// Throws Error(invalid_argument) naming "directrix_curve", with a sentence,
// and cuts nothing when: an end has no vertex within the tolerance; the
// curve crosses a face or an edge twice, or passes a vertex twice; it leaves
// the mesh through a boundary edge or passes farther than the tolerance from
// an edge it crosses; it runs from one vertex of a face straight to another
// that is not its neighbour (across a diagonal: the pieces would be two
// triangles and no new vertex, which refinement does better); an edge it
// crosses is creased or a face it crosses is a hole.
// The cost follows the curve (the end vertices come from the mesh's vertex
// grid, nearest_curve_ends).
CurveCut cut_along_curve(const mesh::ControlMesh& mesh, const curves::Polyline& curve, double tolerance);

}  // namespace linea::sweep
