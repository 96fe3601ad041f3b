// A control-mesh vertex path carried through uniform refinement to the same edges at level k.
#include "core/subdiv/level_path.h"

#include <string>

#include "core/error.h"

namespace linea::subdiv {
namespace {

std::string at(std::size_t i) { return "path[" + std::to_string(i) + "]"; }

}  // namespace

std::vector<int32_t> checked_path(const mesh::ControlMesh& control, const std::vector<int32_t>& path,
                                  bool closed) {
  std::vector<int32_t> checked = path;
  if (closed && checked.size() > 1 && checked.front() == checked.back()) checked.pop_back();
  if (closed && checked.size() < 3)
    throw Error(Status::invalid_argument,
                "closed: a closed path needs at least 3 vertices, but it has " +
                    std::to_string(checked.size()));
  const auto vertex_count = control.vertex_count();
  for (std::size_t i = 0; i < checked.size(); ++i) {
    if (checked[i] < 0 || static_cast<std::size_t>(checked[i]) >= vertex_count)
      throw Error(Status::out_of_range, at(i) + ": " + std::to_string(checked[i]) +
                                            " is not a control vertex (the mesh has " +
                                            std::to_string(vertex_count) + ")");
  }
  const std::size_t steps = closed ? checked.size() : (checked.empty() ? 0 : checked.size() - 1);
  for (std::size_t i = 0; i < steps; ++i) {
    const std::size_t next = (i + 1) % checked.size();
    if (!control.has_edge(checked[i], checked[next]))
      throw Error(Status::invalid_argument, at(next) + ": " + std::to_string(checked[next]) +
                                                " shares no edge with " + at(i) + " = " +
                                                std::to_string(checked[i]));
  }
  return checked;
}

std::vector<int32_t> map_path_to_level(const OpenSubdiv::Far::TopologyRefiner& refiner, int level,
                                       std::vector<int32_t> path, bool closed) {
  for (int parent = 0; parent < level && !path.empty(); ++parent) {
    const auto& topology = refiner.GetLevel(parent);
    std::vector<int32_t> child;
    child.reserve(2 * path.size());
    const std::size_t steps = closed ? path.size() : path.size() - 1;
    for (std::size_t i = 0; i < path.size(); ++i) {
      child.push_back(topology.GetVertexChildVertex(path[i]));
      if (i >= steps) continue;
      const int32_t edge = topology.FindEdge(path[i], path[(i + 1) % path.size()]);
      if (edge < 0)  // checked_path made every step an edge; its children are edges too
        throw Error(Status::internal_error, "path: a refined step of the path is not an edge");
      child.push_back(topology.GetEdgeChildVertex(edge));
    }
    path = std::move(child);
  }
  return path;
}

}  // namespace linea::subdiv
