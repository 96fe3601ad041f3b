// Edge numbering of the stand-in host's mesh.
#include "host_shapes.h"

#include <algorithm>
#include <map>

std::vector<std::pair<int, int>> host_mesh_edges(const HostMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  std::map<std::pair<int, int>, int> seen;
  for (const MIntArray& loop : mesh.polygons) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      if (seen.emplace(key, static_cast<int>(edges.size())).second) edges.emplace_back(a, b);
    }
  }
  return edges;
}
