// Linea's own copy of refined levels 1..L, with the parent-child relations a local topology edit needs.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

namespace Far = OpenSubdiv::Far;

// The faces and vertices of one refined level, in slots. A slot is freed when
// its component is removed and taken again by the next component added (the
// lowest free slot first, then the end of the arrays), so slots stay dense
// but not gap-free: the public indices of a level are its live slots counted
// in slot order (see EditableLevels::dense_vertices).
struct LevelComponents {
  int32_t face_size = 4;               // every face of a refined level: 4 (Catmull-Clark, bilinear) or 3 (Loop)
  std::vector<int32_t> face_vertices;  // face_size per face slot, in OpenSubdiv's loop order
  std::vector<char> face_live, face_hole;
  std::vector<int32_t> vertex_faces;   // live faces using each vertex slot
  std::vector<char> vertex_live;
  std::vector<int32_t> vertex_parent;  // the vertex of the level above whose child it is, else -1
  std::vector<int32_t> free_faces, free_vertices;  // descending: the lowest is taken first
  std::size_t live_faces = 0, live_vertices = 0, live_holes = 0;
  // Sharpness as Linea reports it: creases of edges that are not boundary
  // edges (key: mesh::undirected_edge_key), corners that the boundary rule did
  // not make. Entries whose edge no longer exists are ignored when read.
  std::unordered_map<uint64_t, float> creases;
  std::unordered_map<int32_t, float> corners;
};

// The children of the components of level l in level l + 1, in OpenSubdiv's
// order. Level 0's faces have any size and move with the control mesh, so
// their corners are found through `corner_offset`; refined levels use
// face slot * face size.
struct LevelChildren {
  std::vector<int32_t> vertex_child;  // per vertex slot
  std::vector<int32_t> face_child;    // per face slot; -1 where the scheme has none (Loop)
  std::vector<int32_t> edge_child;    // per face corner k: the child of edge loop[k] -> loop[k + 1]
  std::vector<int32_t> child_faces;   // per face: its child faces
  std::vector<std::size_t> corner_offset;  // level 0 only: per face, where its corners start
  std::vector<int32_t> corner_count;       // level 0 only: per face, its size
};

// Levels 1..level() (index 0 of `components` unused) and the children of
// levels 0..level()-1. Built from an OpenSubdiv refinement when a topology
// edit first meets the levels; from then on it is the levels' topology.
class EditableLevels {
 public:
  EditableLevels(const Far::TopologyRefiner& refiner, const SurfaceOptions& options);

  int level() const { return static_cast<int>(components.size()) - 1; }
  // Child faces per face of a refined level (4 for every scheme), and of a control face of `size` vertices.
  int32_t refined_children() const { return 4; }
  int32_t control_children(int32_t size) const { return loop_scheme ? 4 : size; }

  std::size_t edge_child_index(int l, int32_t face, int32_t corner) const;
  std::size_t child_face_index(int l, int32_t face, int32_t k) const;

  // Public index of every vertex slot (-1 when free), and the slot of every
  // public index; empty vectors when the level has no free slot (identity).
  std::vector<int32_t> dense_vertices(int l) const;
  std::vector<int32_t> vertex_slots(int l) const;

  // Queries of a refined level in public indices (as Surface answers them).
  std::size_t face_count(int l) const { return components[l].live_faces - components[l].live_holes; }
  void positions(int l, const std::vector<double>& slots, double* out) const;
  // Faces in slot order; holes skipped unless `holes` is given, which then receives their positions.
  void faces(int l, int32_t* sizes, int32_t* vertices, std::vector<int32_t>* holes) const;
  void creases(int l, std::vector<mesh::CreaseEdge>& out) const;
  void corners(int l, std::vector<mesh::CornerVertex>& out) const;
  // Level-path steps (subdiv/level_path.h) in slots: the child of the edge a-b of level l, or -1.
  int32_t edge_child_of(int l, const mesh::ControlMesh& control, int32_t a, int32_t b) const;

  bool loop_scheme = false;
  std::vector<LevelComponents> components;  // 1..L
  std::vector<LevelChildren> children;      // 0..L-1
};

// The vertex path of `level` along the edges of a checked control path, in public indices.
std::vector<int32_t> editable_level_path(const EditableLevels& levels, const mesh::ControlMesh& control, int level,
                                         std::vector<int32_t> path, bool closed);
// The path of level - 1 that refines to `path` (public indices of `level`), or nothing.
std::optional<std::vector<int32_t>> editable_parent_level_path(const EditableLevels& levels,
                                                               const mesh::ControlMesh& control, int level,
                                                               const std::vector<int32_t>& path, bool closed);

}  // namespace linea::subdiv
