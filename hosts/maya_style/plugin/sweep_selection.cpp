// Reading the lineaSweep selection: one mesh's components into vertex paths, one curve into a section.
#include "sweep_selection.h"

#include <algorithm>
#include <set>

#include "maya/MFnMesh.h"
#include "maya/MFnNurbsCurve.h"

namespace linea_maya {
namespace {

MStatus refuse(const std::string& message) { return MStatus(MS::kInvalidParameter, message); }

// The mesh edges whose both vertices are selected.
std::vector<std::pair<int32_t, int32_t>> edges_between(const MFnMesh& mesh, const std::set<int>& vertices) {
  std::vector<std::pair<int32_t, int32_t>> edges;
  for (int e = 0; e < mesh.numEdges(); ++e) {
    int2 ends;
    mesh.getEdgeVertices(e, ends);
    if (vertices.count(ends[0]) && vertices.count(ends[1])) edges.emplace_back(ends[0], ends[1]);
  }
  return edges;
}

MStatus read_section(const MDagPath& curvePath, SweepSelection& s) {
  MFnNurbsCurve curve(curvePath);
  const std::string name = curvePath.partialPathName();
  if (curve.degree() == 1) s.sectionKind = LINEA_SECTION_POLYLINE;
  else if (curve.degree() == 3) s.sectionKind = LINEA_SECTION_CUBIC_BSPLINE;
  else
    return refuse(name + ": a section curve of degree " + std::to_string(curve.degree()) +
                  "; use degree 1 (a polyline) or 3 (a cubic B-spline)");
  MPointArray cvs;
  curve.getCVs(cvs);
  for (const MPoint& p : cvs) s.section.insert(s.section.end(), {p.x, p.y, p.z});
  s.sectionClosed = curve.form() != MFnNurbsCurve::kOpen;
  return MS::kSuccess;
}

}  // namespace

MStatus read_sweep_selection(const MSelectionList& list, SweepSelection& out) {
  if (list.isEmpty())
    return refuse("selection: nothing is selected; select mesh edges or vertices (the directrix) and a NURBS curve (the section)");
  SweepSelection s;
  std::string meshItem;  // the first component's name, for errors
  std::vector<int> edgeIds, vertexIds;
  for (unsigned int i = 0; i < list.length(); ++i) {
    MDagPath path;
    MObject component;
    list.getDagPath(i, path, component);
    const std::string item = selection_string(path, component);
    if (path.apiType() == MFn::kNurbsCurve) {
      if (s.curve.isValid() && s.curve.partialPathName() != path.partialPathName())
        return refuse("selection: " + s.curve.partialPathName() + " and " + path.partialPathName() +
                      " are both selected; select one curve for the section");
      s.curve = path;
      continue;
    }
    if (path.apiType() != MFn::kMesh) return refuse(item + ": neither a mesh nor a NURBS curve");
    if (component.isNull())
      return refuse(item + ": the whole mesh is selected; select its edges or vertices for the directrix");
    if (s.mesh.isValid() && s.mesh.partialPathName() != path.partialPathName())
      return refuse(item + ": on mesh " + path.partialPathName() + ", but " + meshItem + " is on " +
                    s.mesh.partialPathName() + "; select the components of one mesh");
    if (!s.mesh.isValid()) {
      s.mesh = path;
      meshItem = item;
    }
    MIntArray elements;
    MFnSingleIndexedComponent(component).getElements(elements);
    auto& into = component.apiType() == MFn::kMeshEdgeComponent ? edgeIds : vertexIds;
    into.insert(into.end(), elements.begin(), elements.end());
  }
  if (!s.mesh.isValid()) return refuse("selection: no mesh edges or vertices are selected for the directrix");
  if (!s.curve.isValid()) return refuse("selection: no NURBS curve is selected for the section");

  MFnMesh mesh(s.mesh);
  const std::string meshName = s.mesh.partialPathName();
  for (int v : vertexIds)
    if (v < 0 || v >= mesh.numVertices())
      return refuse("selection: " + meshName + ".vtx[" + std::to_string(v) + "] is not a vertex of " + meshName);
  std::vector<std::pair<int32_t, int32_t>> edges;
  std::vector<int32_t> starts;
  if (!edgeIds.empty()) {
    for (int e : edgeIds) {
      int2 ends;
      if (!mesh.getEdgeVertices(e, ends))
        return refuse("selection: " + meshName + ".e[" + std::to_string(e) + "] is not an edge of " + meshName);
      edges.emplace_back(ends[0], ends[1]);
    }
    starts.assign(vertexIds.begin(), vertexIds.end());
  } else {
    const std::set<int> selected(vertexIds.begin(), vertexIds.end());
    edges = edges_between(mesh, selected);
    std::set<int> joined;
    for (auto [a, b] : edges) joined.insert({a, b});
    for (int v : selected)
      if (!joined.count(v))
        return refuse("selection: " + meshName + ".vtx[" + std::to_string(v) +
                      "] is not joined by a mesh edge to another selected vertex; select vertices along a path of edges");
  }
  const std::string why = order_edge_paths(edges, starts, s.paths);
  if (!why.empty()) return refuse("selection: " + why);
  MStatus status = read_section(s.curve, s);
  if (!status) return status;
  out = s;
  return MS::kSuccess;
}

}  // namespace linea_maya
