// MFnMesh over the stand-in scene's HostMesh.
#include "maya/MFnMesh.h"

#include <algorithm>

#include "host_shapes.h"
#include "stand_in_maya.h"

namespace {
MStatus out_of_range(const char* what, int index, std::size_t count) {
  return MStatus(MS::kInvalidParameter, std::string(what) + " " + std::to_string(index) +
                                            ": the mesh has " + std::to_string(count));
}
}  // namespace

MFnMesh::MFnMesh(const MDagPath& object, MStatus* ReturnStatus)
    : mesh_(StandInMaya::current().meshOf(object)) {
  if (ReturnStatus)
    *ReturnStatus = mesh_ ? MStatus(MS::kSuccess)
                          : MStatus(MS::kInvalidParameter, object.partialPathName() + ": not a mesh");
}

int MFnMesh::numVertices() const { return mesh_ ? static_cast<int>(mesh_->points.size()) : 0; }
int MFnMesh::numPolygons() const { return mesh_ ? static_cast<int>(mesh_->polygons.size()) : 0; }
int MFnMesh::numEdges() const { return static_cast<int>(edges().size()); }

const std::vector<std::pair<int, int>>& MFnMesh::edges() const {
  if (!edgesKnown_) edges_ = mesh_ ? host_mesh_edges(*mesh_) : std::vector<std::pair<int, int>>();
  edgesKnown_ = true;
  return edges_;
}

MStatus MFnMesh::getPoints(MPointArray& vertexArray) const {
  if (!mesh_) return MS::kFailure;
  vertexArray = mesh_->points;
  return MS::kSuccess;
}

MStatus MFnMesh::getPoint(int vertexId, MPoint& pos) const {
  if (!mesh_ || vertexId < 0 || vertexId >= numVertices()) return out_of_range("vertex", vertexId, mesh_ ? mesh_->points.size() : 0);
  pos = mesh_->points[vertexId];
  return MS::kSuccess;
}

MStatus MFnMesh::setPoint(int vertexId, const MPoint& pos) {
  if (!mesh_ || vertexId < 0 || vertexId >= numVertices()) return out_of_range("vertex", vertexId, mesh_ ? mesh_->points.size() : 0);
  mesh_->points[vertexId] = pos;
  return MS::kSuccess;
}

int MFnMesh::polygonVertexCount(int polygonId) const {
  if (!mesh_ || polygonId < 0 || polygonId >= numPolygons()) return 0;
  return static_cast<int>(mesh_->polygons[polygonId].size());
}

MStatus MFnMesh::getPolygonVertices(int polygonId, MIntArray& vertexList) const {
  if (!mesh_ || polygonId < 0 || polygonId >= numPolygons()) return out_of_range("polygon", polygonId, mesh_ ? mesh_->polygons.size() : 0);
  vertexList = mesh_->polygons[polygonId];
  return MS::kSuccess;
}

MStatus MFnMesh::getEdgeVertices(int edgeId, int2& vertexList) const {
  const auto& all = edges();
  if (edgeId < 0 || static_cast<std::size_t>(edgeId) >= all.size()) return out_of_range("edge", edgeId, all.size());
  vertexList[0] = all[edgeId].first;
  vertexList[1] = all[edgeId].second;
  return MS::kSuccess;
}

MStatus MFnMesh::getCreaseEdges(MUintArray& edgeIds, MDoubleArray& creaseData) const {
  if (!mesh_) return MS::kFailure;
  edgeIds.clear();
  creaseData.clear();
  const auto& all = edges();
  for (std::size_t e = 0; e < all.size(); ++e) {
    const std::pair<int, int> key = std::minmax(all[e].first, all[e].second);
    auto found = mesh_->edgeCreases.find(key);
    if (found == mesh_->edgeCreases.end()) continue;
    edgeIds.push_back(static_cast<unsigned int>(e));
    creaseData.push_back(found->second);
  }
  return MS::kSuccess;
}

MStatus MFnMesh::setCreaseEdges(const MUintArray& edgeIds, const MDoubleArray& creaseData) {
  if (!mesh_) return MS::kFailure;
  if (edgeIds.size() != creaseData.size())
    return MStatus(MS::kInvalidParameter, "setCreaseEdges: one crease value per edge is needed");
  const auto& all = edges();
  for (unsigned int e : edgeIds)
    if (e >= all.size()) return out_of_range("edge", static_cast<int>(e), all.size());
  for (std::size_t i = 0; i < edgeIds.size(); ++i) {
    const std::pair<int, int> key = std::minmax(all[edgeIds[i]].first, all[edgeIds[i]].second);
    if (creaseData[i] > 0.0) mesh_->edgeCreases[key] = creaseData[i];
    else mesh_->edgeCreases.erase(key);
  }
  return MS::kSuccess;
}

MStatus MFnMesh::setVertexCount(int count) {
  if (!mesh_ || count < 0) return MS::kInvalidParameter;
  mesh_->points.resize(static_cast<std::size_t>(count));
  return MS::kSuccess;
}

MStatus MFnMesh::setPolygonCount(int count) {
  if (!mesh_ || count < 0) return MS::kInvalidParameter;
  mesh_->polygons.resize(static_cast<std::size_t>(count));
  edgesKnown_ = false;
  return MS::kSuccess;
}

MStatus MFnMesh::setPolygonVertices(int polygonId, const MIntArray& vertexList) {
  if (!mesh_ || polygonId < 0 || polygonId >= numPolygons()) return out_of_range("polygon", polygonId, mesh_ ? mesh_->polygons.size() : 0);
  mesh_->polygons[polygonId] = vertexList;
  edgesKnown_ = false;
  return MS::kSuccess;
}
