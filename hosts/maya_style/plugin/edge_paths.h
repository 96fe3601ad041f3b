// Ordering selected mesh edges into directrices: vertex paths, open or closed, one per connected piece.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace linea_maya {

struct VertexPath {
  std::vector<int32_t> vertices;  // in order along the path, the closing vertex not repeated
  bool closed = false;
};

// Orders @p edges (vertex pairs, any order and direction) into simple paths,
// one per connected piece, in the order the pieces are first met. An open
// path starts at its lower-numbered end, a closed one at its lowest vertex,
// unless one of @p starts lies on it: then it starts there (at an end of an
// open path). Returns "" or a sentence saying why the edges are no paths.
std::string order_edge_paths(const std::vector<std::pair<int32_t, int32_t>>& edges,
                             const std::vector<int32_t>& starts, std::vector<VertexPath>& paths);

}  // namespace linea_maya
