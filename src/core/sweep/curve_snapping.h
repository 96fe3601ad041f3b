// Snapping a directrix given as a curve near the surface onto a path of control-mesh edges (SPEC 2.7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/curves/polyline.h"
#include "core/mesh/control_mesh.h"

namespace linea::sweep {

using curves::Vec3;

struct SnappedPath {
  std::vector<int32_t> vertices;  // the edge path, closed when the curve is
  bool closed = false;
  double max_distance = 0.0;      // of its vertices from the curve
};

// Why `curve` cannot be snapped onto any mesh with `tolerance` (the tolerance
// is not a positive number, the curve has fewer than 2 points or a point that
// is not finite), or an empty string when it can be tried. A curve without
// such a problem that does not snap may snap onto a finer mesh.
std::string curve_snapping_problem(const curves::Polyline& curve, double tolerance);

// The mesh vertices nearest the curve's first and last points (for a
// closed curve both are the first's), found through the mesh's vertex grid
// (ControlMesh::nearest_vertex): after the grid's first use, the cost of
// the cells round the ends, not of the mesh.
struct CurveEnds {
  int32_t start = -1, end = -1;
};
CurveEnds nearest_curve_ends(const mesh::ControlMesh& mesh, const curves::Polyline& curve);

// The shortest path of mesh edges whose vertices all lie within `tolerance`
// of the curve, from the vertex nearest the curve's start to the vertex
// nearest its end (a closed curve is walked in two halves). The search
// stays inside that tube around the curve, so its cost follows the curve,
// except for finding the two end vertices. Throws Error(invalid_argument)
// naming "directrix_curve" when no such path exists (the curve is farther
// than the tolerance from every edge path) or curve_snapping_problem names one.
SnappedPath snap_curve_to_edges(const mesh::ControlMesh& mesh, const curves::Polyline& curve,
                                double tolerance);

}  // namespace linea::sweep
