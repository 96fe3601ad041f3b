// The stand-in of Maya's MFnMesh: reads a scene mesh, and the host's in-place editing primitives.
#pragma once

#include "maya/MObject.h"
#include "maya/MStatus.h"

#include <utility>
#include <vector>

struct HostMesh;

class MFnMesh {
 public:
  explicit MFnMesh(const MDagPath& object, MStatus* ReturnStatus = nullptr);

  int numVertices() const;
  int numPolygons() const;
  int numEdges() const;
  MStatus getPoints(MPointArray& vertexArray) const;
  MStatus getPoint(int vertexId, MPoint& pos) const;
  MStatus setPoint(int vertexId, const MPoint& pos);
  int polygonVertexCount(int polygonId) const;
  MStatus getPolygonVertices(int polygonId, MIntArray& vertexList) const;
  MStatus getEdgeVertices(int edgeId, int2& vertexList) const;
  // Creased edges and their sharpness; setting 0 removes a crease.
  MStatus getCreaseEdges(MUintArray& edgeIds, MDoubleArray& creaseData) const;
  MStatus setCreaseEdges(const MUintArray& edgeIds, const MDoubleArray& creaseData);

  // The stand-in host's primitives for editing a mesh in place by index
  // (Maya itself renumbers on deleteFace/addPolygon; see docs/hosts-maya-style.md).
  MStatus setVertexCount(int count);   // appends origin points, or drops the last vertices
  MStatus setPolygonCount(int count);  // appends empty loops, or drops the last polygons
  MStatus setPolygonVertices(int polygonId, const MIntArray& vertexList);

 private:
  HostMesh* mesh_ = nullptr;
  // Edge numbers, computed when first asked for and again after an edit.
  mutable std::vector<std::pair<int, int>> edges_;
  mutable bool edgesKnown_ = false;
  const std::vector<std::pair<int, int>>& edges() const;
};
