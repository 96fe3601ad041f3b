// Edge selections to vertex paths: branching, start vertices, and the walk along each piece.
#include "edge_paths.h"

#include <algorithm>
#include <map>
#include <set>

namespace linea_maya {

std::string order_edge_paths(const std::vector<std::pair<int32_t, int32_t>>& edges,
                             const std::vector<int32_t>& starts, std::vector<VertexPath>& paths) {
  std::map<int32_t, std::vector<int32_t>> next;  // the selected edges around each vertex
  std::vector<int32_t> met;                       // vertices in the order the edges name them
  std::set<std::pair<int32_t, int32_t>> seen;
  for (auto [a, b] : edges) {
    if (a == b || !seen.insert({std::min(a, b), std::max(a, b)}).second) continue;
    for (int32_t v : {a, b})
      if (next[v].empty()) met.push_back(v);
    next[a].push_back(b);
    next[b].push_back(a);
  }
  for (const auto& [v, around] : next) {
    if (around.size() > 2)
      return "the selected edges branch at vertex " + std::to_string(v) + " (" + std::to_string(around.size()) +
             " of them meet there); select edges that form one path per feature";
  }
  std::set<int32_t> placed;
  std::vector<VertexPath> found;
  for (int32_t first : met) {
    if (placed.count(first)) continue;
    // The piece holding `first`, and its ends.
    std::vector<int32_t> piece{first}, ends;
    std::set<int32_t> inPiece{first};
    for (std::size_t i = 0; i < piece.size(); ++i)
      for (int32_t w : next[piece[i]])
        if (inPiece.insert(w).second) piece.push_back(w);
    for (int32_t v : piece)
      if (next[v].size() == 1) ends.push_back(v);
    VertexPath path;
    path.closed = ends.empty();
    int32_t start = path.closed ? *std::min_element(piece.begin(), piece.end()) : std::min(ends[0], ends[1]);
    std::vector<int32_t> chosen;
    for (int32_t s : starts)
      if (inPiece.count(s) && std::find(chosen.begin(), chosen.end(), s) == chosen.end()) chosen.push_back(s);
    if (chosen.size() > 1)
      return "vertices " + std::to_string(chosen[0]) + " and " + std::to_string(chosen[1]) +
             " are both selected on one edge path; select one vertex per path to mark where it starts";
    if (chosen.size() == 1) {
      if (!path.closed && chosen[0] != ends[0] && chosen[0] != ends[1])
        return "vertex " + std::to_string(chosen[0]) + " is inside the selected edge path, not at one of its ends (" +
               std::to_string(std::min(ends[0], ends[1])) + " and " + std::to_string(std::max(ends[0], ends[1])) +
               "); select an end vertex to mark where the path starts";
      start = chosen[0];
    }
    // Walk from the start; on a loop go first towards the lower-numbered neighbour.
    int32_t previous = -1, at = start;
    while (true) {
      path.vertices.push_back(at);
      placed.insert(at);
      std::vector<int32_t> options;
      for (int32_t w : next[at])
        if (w != previous && !placed.count(w)) options.push_back(w);
      if (options.empty()) break;
      previous = at;
      at = *std::min_element(options.begin(), options.end());
    }
    found.push_back(path);
  }
  for (int32_t s : starts)
    if (!placed.count(s)) return "vertex " + std::to_string(s) + " is not on the selected edges";
  paths = found;
  return "";
}

}  // namespace linea_maya
