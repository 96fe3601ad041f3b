// Reading a linea_edit into host containers, and applying it (or its inverse) to a host mesh in place.
#include "mesh_edit.h"

#include <algorithm>
#include <numeric>

namespace linea_maya {
namespace {

MStatus refuse(const std::string& message) { return MStatus(MS::kFailure, message); }

MStatus linea_failure(const char* call) {
  return refuse(std::string(call) + ": " + linea_last_error_message());
}

// Where every old element goes (-1 when removed), checked to fill each new slot once.
MStatus slot_map(const char* what, int before, int after, const MIntArray& removed,
                 const std::vector<std::pair<int, int>>& moved, const MIntArray& added,
                 std::vector<int>& target) {
  const std::string kind(what);
  target.resize(static_cast<std::size_t>(before));
  std::iota(target.begin(), target.end(), 0);
  for (int r : removed) {
    if (r < 0 || r >= before || target[r] < 0) return refuse("edit: removed " + kind + " " + std::to_string(r) + " is out of place");
    target[r] = -1;
  }
  for (auto [from, to] : moved) {
    if (from < 0 || from >= before || target[from] != from)
      return refuse("edit: moved " + kind + " " + std::to_string(from) + " is out of place");
    target[from] = to;
  }
  std::vector<char> filled(static_cast<std::size_t>(after), 0);
  auto fill = [&](int slot) {
    if (slot < 0 || slot >= after || filled[slot]) return false;
    filled[slot] = 1;
    return true;
  };
  for (int t : target)
    if (t >= 0 && !fill(t)) return refuse("edit: two " + kind + "s land on index " + std::to_string(t));
  for (int a : added)
    if (!fill(a)) return refuse("edit: added " + kind + " " + std::to_string(a) + " is out of place");
  if (std::find(filled.begin(), filled.end(), 0) != filled.end())
    return refuse("edit: some " + kind + " index after the edit is left empty");
  return MS::kSuccess;
}

}  // namespace

MStatus read_mesh_edit(linea_edit edit, MeshEdit& out) {
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  if (linea_edit_get_summary(edit, &summary) != LINEA_OK) return linea_failure("linea_edit_get_summary");
  MeshEdit e;
  e.verticesBefore = static_cast<int>(summary.vertices_before);
  e.verticesAfter = static_cast<int>(summary.vertices_after);
  e.facesBefore = static_cast<int>(summary.faces_before);
  e.facesAfter = static_cast<int>(summary.faces_after);

  std::vector<int32_t> removedV(summary.removed_vertex_count), removedF(summary.removed_face_count);
  if (linea_edit_removed(edit, removedV.data(), removedV.size(), removedF.data(), removedF.size()) != LINEA_OK)
    return linea_failure("linea_edit_removed");
  e.removedVertices.assign(removedV.begin(), removedV.end());
  e.removedFaces.assign(removedF.begin(), removedF.end());

  std::vector<int32_t> addedV(summary.added_vertex_count);
  std::vector<double> positions(3 * summary.added_vertex_count);
  if (linea_edit_added_vertices(edit, addedV.data(), positions.data(), addedV.size()) != LINEA_OK)
    return linea_failure("linea_edit_added_vertices");
  e.addedVertices.assign(addedV.begin(), addedV.end());
  for (std::size_t i = 0; i < addedV.size(); ++i)
    e.addedPoints.emplace_back(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);

  std::vector<int32_t> addedF(summary.added_face_count), sizes(summary.added_face_count),
      loops(summary.added_face_vertex_count);
  if (linea_edit_added_faces(edit, addedF.data(), sizes.data(), addedF.size(), loops.data(), loops.size()) != LINEA_OK)
    return linea_failure("linea_edit_added_faces");
  e.addedFaces.assign(addedF.begin(), addedF.end());
  std::size_t at = 0;
  for (int32_t size : sizes) {
    e.addedLoops.emplace_back(loops.begin() + static_cast<std::ptrdiff_t>(at),
                              loops.begin() + static_cast<std::ptrdiff_t>(at + size));
    at += static_cast<std::size_t>(size);
  }

  std::vector<int32_t> vFrom(summary.moved_vertex_count), vTo(summary.moved_vertex_count),
      fFrom(summary.moved_face_count), fTo(summary.moved_face_count);
  if (linea_edit_moved(edit, vFrom.data(), vTo.data(), vFrom.size(), fFrom.data(), fTo.data(), fFrom.size()) != LINEA_OK)
    return linea_failure("linea_edit_moved");
  for (std::size_t i = 0; i < vFrom.size(); ++i) e.movedVertices.emplace_back(vFrom[i], vTo[i]);
  for (std::size_t i = 0; i < fFrom.size(); ++i) e.movedFaces.emplace_back(fFrom[i], fTo[i]);
  out = std::move(e);
  return MS::kSuccess;
}

MStatus apply_mesh_edit(MFnMesh& mesh, const MeshEdit& edit, MeshEdit& inverse) {
  if (mesh.numVertices() != edit.verticesBefore || mesh.numPolygons() != edit.facesBefore)
    return refuse("edit: the mesh has " + std::to_string(mesh.numVertices()) + " vertices and " +
                  std::to_string(mesh.numPolygons()) + " faces, but the edit was made for " +
                  std::to_string(edit.verticesBefore) + " and " + std::to_string(edit.facesBefore));
  if (edit.addedPoints.size() != edit.addedVertices.size() || edit.addedLoops.size() != edit.addedFaces.size())
    return refuse("edit: the added elements and their data differ in number");
  std::vector<int> vertexTarget, faceTarget;
  MStatus status = slot_map("vertex", edit.verticesBefore, edit.verticesAfter, edit.removedVertices,
                            edit.movedVertices, edit.addedVertices, vertexTarget);
  if (!status) return status;
  status = slot_map("face", edit.facesBefore, edit.facesAfter, edit.removedFaces, edit.movedFaces,
                    edit.addedFaces, faceTarget);
  if (!status) return status;
  for (const MIntArray& loop : edit.addedLoops)
    for (int v : loop)
      if (v < 0 || v >= edit.verticesAfter) return refuse("edit: an added face uses vertex " + std::to_string(v) + ", which does not exist after the edit");
  for (int f = 0; f < edit.facesBefore; ++f) {
    if (faceTarget[f] < 0) continue;
    MIntArray loop;
    mesh.getPolygonVertices(f, loop);
    for (int v : loop)
      if (v < 0 || v >= edit.verticesBefore || vertexTarget[v] < 0) return refuse("edit: kept face " + std::to_string(f) + " uses removed vertex " + std::to_string(v));
  }

  // The inverse, made from what is about to go.
  MeshEdit back;
  back.verticesBefore = edit.verticesAfter;
  back.verticesAfter = edit.verticesBefore;
  back.facesBefore = edit.facesAfter;
  back.facesAfter = edit.facesBefore;
  back.removedVertices = edit.addedVertices;
  std::sort(back.removedVertices.begin(), back.removedVertices.end());
  back.removedFaces = edit.addedFaces;
  std::sort(back.removedFaces.begin(), back.removedFaces.end());
  back.addedVertices = edit.removedVertices;
  for (int v : edit.removedVertices) {
    MPoint p;
    mesh.getPoint(v, p);
    back.addedPoints.push_back(p);
  }
  back.addedFaces = edit.removedFaces;
  for (int f : edit.removedFaces) {
    MIntArray loop;
    mesh.getPolygonVertices(f, loop);
    back.addedLoops.push_back(loop);
  }
  for (auto [from, to] : edit.movedVertices) back.movedVertices.emplace_back(to, from);
  for (auto [from, to] : edit.movedFaces) back.movedFaces.emplace_back(to, from);

  // Vertices: moved ones first read, then written to their new slots.
  MPointArray movedPoints;
  for (auto [from, to] : edit.movedVertices) {
    MPoint p;
    mesh.getPoint(from, p);
    movedPoints.push_back(p);
  }
  // Faces: loops of moved faces, and kept faces renumbered through moved vertices.
  auto renumbered = [&](MIntArray loop) {
    for (int& v : loop) v = vertexTarget[v];
    return loop;
  };
  std::vector<MIntArray> movedLoops;
  for (auto [from, to] : edit.movedFaces) {
    MIntArray loop;
    mesh.getPolygonVertices(from, loop);
    movedLoops.push_back(renumbered(loop));
  }
  if (!edit.movedVertices.empty()) {
    for (int f = 0; f < edit.facesBefore; ++f) {
      if (faceTarget[f] != f) continue;  // removed, or moved (handled above)
      MIntArray loop;
      mesh.getPolygonVertices(f, loop);
      const MIntArray now = renumbered(loop);
      if (now != loop) mesh.setPolygonVertices(f, now);
    }
  }

  if (edit.verticesAfter > edit.verticesBefore) mesh.setVertexCount(edit.verticesAfter);
  for (std::size_t i = 0; i < edit.movedVertices.size(); ++i) mesh.setPoint(edit.movedVertices[i].second, movedPoints[i]);
  for (std::size_t i = 0; i < edit.addedVertices.size(); ++i) mesh.setPoint(edit.addedVertices[i], edit.addedPoints[i]);
  if (edit.verticesAfter < edit.verticesBefore) mesh.setVertexCount(edit.verticesAfter);

  if (edit.facesAfter > edit.facesBefore) mesh.setPolygonCount(edit.facesAfter);
  for (std::size_t i = 0; i < edit.movedFaces.size(); ++i) mesh.setPolygonVertices(edit.movedFaces[i].second, movedLoops[i]);
  for (std::size_t i = 0; i < edit.addedFaces.size(); ++i) mesh.setPolygonVertices(edit.addedFaces[i], edit.addedLoops[i]);
  if (edit.facesAfter < edit.facesBefore) mesh.setPolygonCount(edit.facesAfter);

  inverse = std::move(back);
  return MS::kSuccess;
}

}  // namespace linea_maya
