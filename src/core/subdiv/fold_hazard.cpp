// Faces whose limit patch OpenSubdiv 3.5's Bfr layer would build from uninitialised crease data.
#include "core/subdiv/fold_hazard.h"

namespace linea::subdiv {

namespace {

using OpenSubdiv::Far::TopologyLevel;

bool is_interior_valence_two(const TopologyLevel& level, int vertex) {
  return !level.IsVertexBoundary(vertex) && level.GetVertexFaces(vertex).size() == 2;
}

bool has_sharp_inner_edge(const TopologyLevel& level, int vertex) {
  for (int edge : level.GetVertexEdges(vertex)) {
    if (level.GetEdgeFaces(edge).size() == 1) continue;  // boundary edges are not gathered
    if (level.GetEdgeSharpness(edge) > 0.0f) return true;
  }
  return false;
}

bool has_fold_hazard(const TopologyLevel& level, int face) {
  const auto corners = level.GetFaceVertices(face);
  const auto edges = level.GetFaceEdges(face);
  bool fold = false;
  bool boundary = false;
  for (int k = 0; k < corners.size(); ++k) {
    fold = fold || is_interior_valence_two(level, corners[k]);
    boundary =
        boundary || level.GetEdgeFaces(edges[k]).size() != 2 || level.IsEdgeInfSharp(edges[k]);
  }
  if (!fold || !boundary) return false;
  for (int corner : corners) {
    if (has_sharp_inner_edge(level, corner)) return true;
  }
  return false;
}

}  // namespace

std::vector<char> faces_with_fold_hazard(const TopologyLevel& level) {
  std::vector<char> flags(static_cast<std::size_t>(level.GetNumFaces()), 0);
  for (int face = 0; face < level.GetNumFaces(); ++face) flags[face] = has_fold_hazard(level, face);
  return flags;
}

}  // namespace linea::subdiv
