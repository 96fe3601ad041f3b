// Reading and setting edge crease tables on the host mesh (MFnMesh) and on a linea_surface.
#include "crease_table.h"

#include <algorithm>
#include <map>

namespace linea_maya {

CreaseTable host_creases(const MFnMesh& mesh) {
  MUintArray ids;
  MDoubleArray values;
  mesh.getCreaseEdges(ids, values);
  CreaseTable table;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    int2 ends;
    mesh.getEdgeVertices(static_cast<int>(ids[i]), ends);
    table.push_back({std::min(ends[0], ends[1]), std::max(ends[0], ends[1]), values[i]});
  }
  return table;
}

MStatus set_host_creases(MFnMesh& mesh, const CreaseTable& table) {
  std::map<std::pair<int, int>, unsigned int> edgeOf;
  for (int e = 0; e < mesh.numEdges(); ++e) {
    int2 ends;
    mesh.getEdgeVertices(e, ends);
    edgeOf[std::minmax(ends[0], ends[1])] = static_cast<unsigned int>(e);
  }
  MUintArray ids;
  MDoubleArray values;
  for (const EdgeCrease& c : table) {
    auto found = edgeOf.find({c.v0, c.v1});
    if (found == edgeOf.end())
      return MStatus(MS::kFailure, "creases: the mesh has no edge from vertex " + std::to_string(c.v0) + " to " +
                                       std::to_string(c.v1));
    ids.push_back(found->second);
    values.push_back(c.sharpness);
  }
  MUintArray oldIds;
  MDoubleArray oldValues;
  mesh.getCreaseEdges(oldIds, oldValues);
  mesh.setCreaseEdges(oldIds, MDoubleArray(oldIds.size(), 0.0));
  return mesh.setCreaseEdges(ids, values);
}

MStatus pass_creases_to_linea(linea_surface surface, const CreaseTable& table) {
  for (const EdgeCrease& c : table)
    if (linea_surface_set_edge_sharpness(surface, c.v0, c.v1, c.sharpness) != LINEA_OK)
      return MStatus(MS::kFailure, std::string("creases: ") + linea_last_error_message());
  return MS::kSuccess;
}

MStatus linea_creases(linea_surface surface, CreaseTable& table) {
  size_t count = 0;
  if (linea_surface_level_crease_count(surface, 0, &count) != LINEA_OK)
    return MStatus(MS::kFailure, std::string("creases: ") + linea_last_error_message());
  table.clear();
  if (count == 0) return MS::kSuccess;  // the copy call refuses empty (NULL) buffers
  std::vector<int32_t> ends(2 * count);
  std::vector<double> sharpness(count);
  if (linea_surface_level_creases(surface, 0, ends.data(), sharpness.data(), count) != LINEA_OK)
    return MStatus(MS::kFailure, std::string("creases: ") + linea_last_error_message());
  for (size_t i = 0; i < count; ++i)
    table.push_back({std::min(ends[2 * i], ends[2 * i + 1]), std::max(ends[2 * i], ends[2 * i + 1]), sharpness[i]});
  return MS::kSuccess;
}

}  // namespace linea_maya
