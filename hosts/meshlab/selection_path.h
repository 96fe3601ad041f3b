// The directrix and the section a MeshLab user selects: a vertex selection as an edge path, a layer's polyline as points.
#pragma once

#include "layer_polygons.h"

#include <common/ml_mesh_type.h>

#include <QStringList>

#include <cstdint>
#include <vector>

namespace linea_meshlab {

// A path of vertices: Linea indices (directrix) or points (section).
struct Path {
  std::vector<int32_t> vertices;
  bool closed = false;
};

// The directrix: the selected vertices must be exactly the vertices of one
// path (or one loop) of polygon edges, i.e. the edges whose two ends are
// selected join them into a chain without branches. An open path runs from
// the end with the lower vertex index to the other one (`reverse` swaps
// them); a loop starts at its lowest vertex index and goes on towards the
// lower of its two neighbours (the higher one with `reverse`). Every rule a
// selection breaks is listed in `problems`, naming vertices by their index
// in the layer.
bool directrix_from_selection(const CMeshO& mesh, const LayerPolygons& polygons, bool reverse, Path* directrix,
                              QStringList* problems);

// The section: the points of a layer holding a polyline. Its edges (a PLY
// `edge` element) give the order, from the end with the lower vertex index
// (a loop of edges is a closed section); a layer of vertices only is read in
// vertex order. A layer with faces is refused.
bool section_from_layer(const CMeshO& mesh, std::vector<double>* points, bool* closed, QStringList* problems);

}  // namespace linea_meshlab
