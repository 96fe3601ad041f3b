// A control-mesh vertex path carried through uniform refinement to the same edges at level k.
#include "core/subdiv/level_path.h"

#include <string>
#include <unordered_map>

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

std::optional<std::vector<int32_t>> map_path_to_parent_level(const OpenSubdiv::Far::TopologyRefiner& refiner,
                                                            int level, const std::vector<int32_t>& path,
                                                            bool closed) {
  const auto& parent = refiner.GetLevel(level - 1);
  const std::size_t n = path.size();
  // An open path of m parent vertices refines to 2m - 1 vertices, a closed one to 2m.
  if (closed ? (n < 6 || n % 2 != 0) : (n < 3 || n % 2 == 0)) return std::nullopt;
  std::unordered_map<int32_t, int32_t> parent_of;  // vertex child -> its parent vertex
  for (int v = 0; v < parent.GetNumVertices(); ++v) parent_of.emplace(parent.GetVertexChildVertex(v), v);
  // A closed path may start at an edge child: try both phases.
  for (std::size_t phase = 0; phase < (closed ? 2u : 1u); ++phase) {
    std::vector<int32_t> coarse;
    bool runs_along_edges = true;
    for (std::size_t i = phase; i < n + phase && runs_along_edges; i += 2) {
      const auto it = parent_of.find(path[i % n]);
      if (it == parent_of.end()) runs_along_edges = false;
      else coarse.push_back(it->second);
    }
    for (std::size_t j = 0; runs_along_edges && j + (closed ? 0 : 1) < coarse.size(); ++j) {
      const int32_t edge = parent.FindEdge(coarse[j], coarse[(j + 1) % coarse.size()]);
      runs_along_edges = edge >= 0 && parent.GetEdgeChildVertex(edge) == path[(phase + 2 * j + 1) % n];
    }
    if (runs_along_edges) return coarse;
  }
  return std::nullopt;
}

}  // namespace linea::subdiv
