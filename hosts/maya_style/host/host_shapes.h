// The stand-in host's own shapes: a polygon mesh (points and face loops) and a NURBS curve (its CVs).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "maya/MTypes.h"

// The host's mesh, in the host's own containers (not Linea's).
struct HostMesh {
  MPointArray points;
  std::vector<MIntArray> polygons;  // vertex loops, counter-clockwise seen from outside
  std::map<std::pair<int, int>, double> edgeCreases;  // by (lower, higher) vertex index
};

// The host's curve: control vertices, degree (1 = polyline) and form.
struct HostCurve {
  enum Form { kOpen = 1, kClosed = 2, kPeriodic = 3 };
  MPointArray cvs;
  int degree = 1;
  Form form = kOpen;
};

// The mesh's edges, numbered as the host numbers them: in the order they are
// first met walking the faces' loops; each edge's vertices in that order.
std::vector<std::pair<int, int>> host_mesh_edges(const HostMesh& mesh);
