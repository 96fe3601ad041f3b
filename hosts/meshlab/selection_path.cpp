// Turns a vertex selection into an ordered edge path and a polyline layer into section points.
#include "selection_path.h"

#include <algorithm>
#include <map>
#include <set>

namespace linea_meshlab {
namespace {

// Undirected graph over layer vertex indices (what the messages name).
using Neighbours = std::map<int, std::set<int>>;

QString list_of(const std::vector<int>& ids, size_t at_most = 8) {
  QStringList parts;
  for (size_t i = 0; i < ids.size() && i < at_most; ++i) parts << QString::number(ids[i]);
  if (ids.size() > at_most) parts << QString("… (%1 in all)").arg(ids.size());
  return parts.join(", ");
}

// Orders the nodes of `graph` into one chain (open or closed), or lists
// why they do not form one. `what` and `whats` name one node and several in messages.
bool order_chain(const Neighbours& graph, bool reverse, const QString& what, const QString& whats,
                 std::vector<int>* order, bool* closed, QStringList* problems) {
  std::vector<int> isolated, ends;
  for (const auto& entry : graph) {
    const int node = entry.first;
    const std::set<int>& next = entry.second;
    if (next.empty()) isolated.push_back(node);
    if (next.size() == 1) ends.push_back(node);
    if (next.size() > 2) {
      *problems << QString("%1 %2 has %3 neighbours in the path (%4): the path branches there")
                       .arg(what).arg(node).arg(next.size())
                       .arg(list_of(std::vector<int>(next.begin(), next.end())));
    }
  }
  if (graph.size() == 1) {
    *problems << QString("only %1 %2 is given: a path needs at least 2 vertices joined by an edge")
                     .arg(what).arg(graph.begin()->first);
    return false;
  }
  if (!isolated.empty()) {
    *problems << QString("%1 %2 %3 not joined by an edge to any other vertex of the path")
                     .arg(isolated.size() == 1 ? what : whats).arg(list_of(isolated))
                     .arg(isolated.size() == 1 ? "is" : "are");
  }
  // Connected pieces, by a walk from each unvisited node.
  std::set<int> seen;
  std::vector<int> piece_starts;
  for (const auto& entry : graph) {
    if (seen.count(entry.first)) continue;
    piece_starts.push_back(entry.first);
    std::vector<int> stack{entry.first};
    seen.insert(entry.first);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      for (int next : graph.at(node))
        if (seen.insert(next).second) stack.push_back(next);
    }
  }
  if (piece_starts.size() > 1 && isolated.size() + 1 < piece_starts.size()) {
    *problems << QString("the path falls into %1 separate pieces (starting at %2 %3): it must be one piece")
                     .arg(piece_starts.size()).arg(whats).arg(list_of(piece_starts));
  }
  if (!problems->isEmpty()) return false;

  *closed = ends.empty();
  int start = *closed ? graph.begin()->first : std::min(ends[0], ends[1]);
  if (!*closed && reverse) start = std::max(ends[0], ends[1]);
  order->assign(1, start);
  int previous = -1, current = start;
  while (order->size() < graph.size()) {
    const std::set<int>& next = graph.at(current);
    // A loop leaves its start towards the lower neighbour (the higher when
    // reversed); afterwards every step goes on to the neighbour not just left.
    int step;
    if (previous < 0) step = (reverse && *closed) ? *next.rbegin() : *next.begin();
    else step = *next.begin() == previous ? *next.rbegin() : *next.begin();
    previous = current;
    current = step;
    order->push_back(current);
  }
  return true;
}

}  // namespace

bool directrix_from_selection(const CMeshO& mesh, const LayerPolygons& polygons, bool reverse, Path* directrix,
                              QStringList* problems) {
  std::map<int, int32_t> linea_vertex;  // layer index -> Linea index, selected vertices only
  Neighbours graph;
  for (size_t i = 0; i < polygons.vertex_slot.size(); ++i) {
    const int slot = polygons.vertex_slot[i];
    if (mesh.vert[slot].IsS()) {
      linea_vertex[slot] = static_cast<int32_t>(i);
      graph[slot];
    }
  }
  if (graph.empty()) {
    *problems << "no vertex of the layer is selected: select the vertices of the directrix, "
                 "a path of mesh edges (e.g. with Filters > Selection or the select-vertices tool)";
    return false;
  }
  size_t offset = 0;
  for (int32_t size : polygons.face_sizes) {
    for (int32_t j = 0; j < size; ++j) {
      const int a = polygons.vertex_slot[polygons.face_vertices[offset + j]];
      const int b = polygons.vertex_slot[polygons.face_vertices[offset + (j + 1) % size]];
      if (linea_vertex.count(a) && linea_vertex.count(b)) {
        graph[a].insert(b);
        graph[b].insert(a);
      }
    }
    offset += size;
  }
  std::vector<int> order;
  if (!order_chain(graph, reverse, "selected vertex", "selected vertices", &order, &directrix->closed, problems)) return false;
  directrix->vertices.clear();
  for (int slot : order) directrix->vertices.push_back(linea_vertex.at(slot));
  return true;
}

bool section_from_layer(const CMeshO& mesh, std::vector<double>* points, bool* closed, QStringList* problems) {
  points->clear();
  *closed = false;
  Neighbours graph;
  for (const CEdgeO& e : mesh.edge) {
    if (e.IsD()) continue;
    const int a = static_cast<int>(e.cV(0) - &mesh.vert[0]);
    const int b = static_cast<int>(e.cV(1) - &mesh.vert[0]);
    if (a == b) continue;
    graph[a].insert(b);
    graph[b].insert(a);
  }
  std::vector<int> order;
  if (!graph.empty()) {
    if (!order_chain(graph, false, "section vertex", "section vertices", &order, closed, problems)) return false;
  } else if (mesh.fn > 0) {
    *problems << QString("the section layer holds %1 faces and no edges: it must hold a polyline "
                         "(a PLY edge element) or only vertices, in order")
                     .arg(mesh.fn);
    return false;
  } else {
    for (size_t i = 0; i < mesh.vert.size(); ++i)
      if (!mesh.vert[i].IsD()) order.push_back(static_cast<int>(i));
  }
  for (int slot : order)
    for (int c = 0; c < 3; ++c) points->push_back(mesh.vert[slot].cP()[c]);
  return true;
}

}  // namespace linea_meshlab
