// A MeshLab layer (triangles whose faux edges mark polygons) as the polygon arrays Linea reads, and the way back.
#pragma once

#include <common/ml_mesh_type.h>

#include <linea/linea.h>

#include <QString>

#include <cstdint>
#include <vector>

namespace linea_meshlab {

// The control mesh Linea sees, and where each of its elements lives in the layer.
struct LayerPolygons {
  std::vector<double> positions;               // 3 per Linea vertex
  std::vector<int32_t> face_sizes;             // one per Linea face
  std::vector<int32_t> face_vertices;          // the loops, in Linea vertex indices
  std::vector<int> vertex_slot;                // Linea vertex -> index into CMeshO::vert
  std::vector<std::vector<int>> face_slots;    // Linea face -> its triangles in CMeshO::face
};

// Reads the layer's live (not deleted) vertices in order, and rebuilds its
// polygons by joining triangles across faux edges, as MeshLab's importers
// and polygonal filters mark them. Fails with a sentence in `error` when a
// group of triangles has no simple boundary loop.
bool read_layer_polygons(const CMeshO& mesh, LayerPolygons* polygons, QString* error);

// Applies one Linea topology edit to the layer: the removed faces and
// vertices are deleted, the added ones appended (polygons as triangle fans
// with faux inner edges), every other element stays as it was, with its
// colour, quality and flags. The slots of `polygons` follow the edit (its
// arrays are emptied), so the edits of a pattern apply one after another.
bool apply_edit(CMeshO& mesh, LayerPolygons* polygons, linea_edit edit, QString* error);

// Fills an empty layer with a polygon mesh (a refined level), triangle fans with faux inner edges.
void fill_layer(CMeshO& mesh, const std::vector<double>& positions, const std::vector<int32_t>& face_sizes,
                const std::vector<int32_t>& face_vertices);

}  // namespace linea_meshlab
