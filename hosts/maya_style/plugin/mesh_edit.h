// A topology edit in the host's own containers: read from Linea's edit handle, applied in place to a host mesh, inverted for undo.
#pragma once

#include <linea/linea.h>

#include <utility>
#include <vector>

#include "maya/MFnMesh.h"

namespace linea_maya {

// Indices stay compact (docs/c-api.md): after the edit, vertex i is an added
// vertex if listed, the old vertex `from` if i is the `to` of a moved pair,
// and the old vertex i otherwise; faces likewise.
struct MeshEdit {
  int verticesBefore = 0, verticesAfter = 0, facesBefore = 0, facesAfter = 0;
  MIntArray removedVertices, removedFaces;  // old indices, ascending
  MIntArray addedVertices;                  // new indices
  MPointArray addedPoints;                  // one per added vertex
  MIntArray addedFaces;                     // new indices
  std::vector<MIntArray> addedLoops;        // one per added face, in new vertex indices
  std::vector<std::pair<int, int>> movedVertices, movedFaces;  // (old index, new index)
};

// Copies a Linea edit through the C API (linea_edit_get_summary, _removed,
// _added_vertices, _added_faces, _moved).
MStatus read_mesh_edit(linea_edit edit, MeshEdit& out);

// Applies @p edit to the host mesh in place: kept elements that did not move
// are never written. First checks that the edit fits the mesh (its counts,
// every slot filled once); on failure nothing changes. @p inverse receives
// the edit that takes the mesh back: it keeps the removed vertices'
// positions and the removed faces' loops.
MStatus apply_mesh_edit(MFnMesh& mesh, const MeshEdit& edit, MeshEdit& inverse);

}  // namespace linea_maya
