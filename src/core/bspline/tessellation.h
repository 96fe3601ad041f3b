// A regular grid sampling of a BSplineSurface into the flat mesh arrays the io writers take.
#pragma once

#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/mesh/mesh_data.h"

namespace linea::bspline {

// samples_u x samples_v surface points at parameters uniform over the
// domain, ends included. Vertex (a, b) (a along u, b along v) has index
// a * samples_v + b; mesh.positions, normals and parameters hold 3, 3 and 2
// doubles per vertex in that order. The (samples_u - 1) x (samples_v - 1)
// quads are (a, b), (a + 1, b), (a + 1, b + 1), (a, b + 1): counter-clockwise
// seen from the side the normal Pu x Pv points to. `mesh` is ready for
// linea::io::write_mesh (OBJ/PLY/OFF/STL); normals are kept apart because
// MeshData carries none.
struct SurfaceSampling {
  int samples_u = 0;
  int samples_v = 0;
  mesh::MeshData mesh;
  std::vector<double> normals;
  std::vector<double> parameters;
};

// samples_u, samples_v >= 2, else Error(invalid_argument) "samples_u: ...".
// Where the tangent plane is degenerate (a pole, a collapsed edge) the normal
// is taken a tiny step (1e-7 of the domain) towards the middle of the
// domain, the limit of the neighbouring normals; if that is degenerate too
// the normal is written as (0, 0, 0). Quads at collapsed edges keep their
// repeated positions (as separate vertices), so the mesh stays a regular grid.
SurfaceSampling tessellate(const BSplineSurface& surface, int samples_u, int samples_v);

// The unit normal at (u, v), or where the tangent plane is degenerate the
// normal a tiny step towards the middle of the domain (see tessellate), or 0.
Vec3 normal_or_limit(const BSplineSurface& surface, double u, double v);

}  // namespace linea::bspline
