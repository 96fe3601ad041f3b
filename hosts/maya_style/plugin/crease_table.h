// Edge creases between the host mesh and Linea: the edit carries none, so the whole table is read and set.
#pragma once

#include <linea/linea.h>

#include <vector>

#include "maya/MFnMesh.h"

namespace linea_maya {

struct EdgeCrease {
  int v0 = 0, v1 = 0;  // v0 < v1
  double sharpness = 0.0;
};
using CreaseTable = std::vector<EdgeCrease>;

// The host mesh's creased edges, by vertex pair.
CreaseTable host_creases(const MFnMesh& mesh);
// Makes the host's creases exactly @p table (edges by the mesh's current
// vertex indices); fails, changing nothing, if an edge is not in the mesh.
MStatus set_host_creases(MFnMesh& mesh, const CreaseTable& table);
// Gives Linea's surface the host's creases before an insertion.
MStatus pass_creases_to_linea(linea_surface surface, const CreaseTable& table);
// Linea's control-mesh creases (level 0), after an insertion.
MStatus linea_creases(linea_surface surface, CreaseTable& table);

}  // namespace linea_maya
