// The editable control mesh of a surface: compact face loops with vertex-face adjacency and creases.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/mesh/region_edit.h"
#include "core/mesh/region_restore.h"
#include "core/mesh/vertex_grid.h"

namespace linea::mesh {

using Point3 = std::array<double, 3>;

// Topological summary of a control mesh (what `linea info` prints).
struct TopologySummary {
  std::size_t vertices = 0, faces = 0, edges = 0;
  std::size_t boundary_edges = 0, boundary_loops = 0, components = 0;
  int32_t euler_characteristic = 0;
  int32_t genus = -1;  // -1 when not connected
  std::size_t crease_edges = 0, corner_vertices = 0;
  std::size_t extraordinary_vertices = 0, non_quad_faces = 0;
};

// The faces on one edge: one on a boundary edge, two inside.
struct EdgeFaces {
  int32_t count = 0;
  std::array<int32_t, 2> faces{-1, -1};
};

// Vertex and face indices are those of the MeshData it was built from, and
// face loops keep their order and first vertex. Indices stay compact (0..n-1)
// through edits, so a host's own arrays can follow them. Every query a
// feature needs (faces of a vertex, faces of an edge, boundary tests) costs
// O(valence): nothing walks the whole mesh except the summary and copies.
class ControlMesh {
 public:
  // Validates (check_mesh_data) and builds; throws linea::Error.
  explicit ControlMesh(const MeshData& data);

  MeshData to_mesh_data() const;  // creases, corners, holes included

  std::size_t vertex_count() const { return positions_.size(); }
  std::size_t face_count() const { return faces_.size(); }
  const Point3& position(int32_t v) const { return positions_[static_cast<std::size_t>(v)]; }
  const std::vector<int32_t>& face(int32_t f) const { return faces_[static_cast<std::size_t>(f)]; }
  const std::vector<int32_t>& vertex_faces(int32_t v) const {
    return vertex_faces_[static_cast<std::size_t>(v)];
  }
  bool is_hole(int32_t f) const { return hole_[static_cast<std::size_t>(f)] != 0; }

  EdgeFaces edge_faces(int32_t a, int32_t b) const;  // count 0: not an edge
  bool has_edge(int32_t a, int32_t b) const { return edge_faces(a, b).count > 0; }
  bool is_boundary_edge(int32_t a, int32_t b) const { return edge_faces(a, b).count == 1; }
  bool is_boundary_vertex(int32_t v) const;
  bool is_isolated(int32_t v) const { return vertex_faces(v).empty(); }
  // The face whose loop runs a -> b (the face on the left of that edge), or -1.
  int32_t face_of_directed_edge(int32_t a, int32_t b) const;
  // The vertices sharing an edge with v, in no particular order.
  std::vector<int32_t> neighbours(int32_t v) const;
  // Number of edges at v.
  std::size_t valence(int32_t v) const;
  // The vertex on a face nearest p (the lowest index among equals), or -1
  // when none is at a finite distance. It reads the cells of a spatial grid
  // round p: the grid is made on the first call (O(vertices), once per mesh
  // and per copy) and replace_region keeps it up to date, so later calls
  // cost what lies near p, not the mesh.
  int32_t nearest_vertex(const Point3& p) const;

  void copy_positions(std::vector<double>& out) const;
  void copy_faces(std::vector<int32_t>& sizes, std::vector<int32_t>& vertices) const;
  std::size_t face_vertex_count() const { return face_vertex_count_; }
  void copy_creases(std::vector<CreaseEdge>& creases) const;
  void copy_corners(std::vector<CornerVertex>& corners) const;
  std::vector<int32_t> holes() const;

  // Throw Error(out_of_range / invalid_argument) naming the vertex or edge.
  double edge_sharpness(int32_t v0, int32_t v1) const;
  void set_edge_sharpness(int32_t v0, int32_t v1, double sharpness);
  double vertex_sharpness(int32_t v) const;
  void set_vertex_sharpness(int32_t v, double sharpness);

  TopologySummary summary(Scheme scheme) const;

  // The given faces as a mesh of their own (vertices renumbered in order of
  // first use, creases, corners and holes kept); `global_vertices` receives
  // the mesh index of each local vertex.
  MeshData extract_faces(const std::vector<int32_t>& faces, std::vector<int32_t>& global_vertices) const;

  // Replaces faces and vertices in O(size of the edit): removed faces and
  // vertices go, new ones come, indices stay compact. Everything is checked
  // before anything changes (Error(invalid_argument/invalid_mesh) naming the
  // element); the new faces must join the rest into a 2-manifold again.
  // Strong guarantee, out of memory included: a throwing call changes nothing.
  // With `restore`, it also receives what the edit replaced (for revert_region).
  TopologyEdit replace_region(const RegionEdit& edit, RegionRestore* restore = nullptr);
  // Undoes the replace_region that reported `report` and filled `restore`,
  // on the mesh as that edit left it, in O(size of the edit): the mesh is
  // then as it was before the edit, bit for bit. Throws
  // Error(invalid_argument) naming `report` or `restore` when they do not
  // fit this mesh. Strong guarantee, out of memory included.
  void revert_region(const TopologyEdit& report, RegionRestore restore);
  // What replace_region(edit) will report, for an edit it accepts; changes nothing.
  TopologyEdit plan_region(const RegionEdit& edit) const;

 private:
  void check_region(const RegionEdit& edit) const;
  void make_room(std::size_t vertex_room, std::size_t face_room, std::size_t new_creases);
  void move_vertex(int32_t from, int32_t to) noexcept;
  void update_grid(const TopologyEdit& report, const std::vector<Point3>& removed_positions) noexcept;
  void move_face(int32_t from, int32_t to) noexcept;
  void check_vertex(int32_t v, const char* parameter) const;
  void check_edge(int32_t v0, int32_t v1) const;

  std::vector<Point3> positions_;
  std::vector<std::vector<int32_t>> faces_;
  std::vector<std::vector<int32_t>> vertex_faces_;  // unordered
  std::vector<char> hole_;
  std::vector<double> vertex_sharpness_;
  std::unordered_map<uint64_t, double> edge_sharpness_;  // key: (min << 32) | max; only > 0
  std::size_t face_vertex_count_ = 0;
  VertexGridCache grid_;
};

// The key of the undirected edge (a, b) in edge maps.
inline uint64_t undirected_edge_key(int32_t a, int32_t b) {
  const auto lo = static_cast<uint32_t>(a < b ? a : b), hi = static_cast<uint32_t>(a < b ? b : a);
  return (static_cast<uint64_t>(lo) << 32) | hi;
}

}  // namespace linea::mesh
