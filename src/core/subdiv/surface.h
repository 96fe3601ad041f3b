// A subdivision surface: control mesh, options, refined levels and limit evaluation.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <opensubdiv/far/topologyRefiner.h>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

class RefinedLevels;
class LimitEvaluator;
struct ControlChange;

// A point of the limit surface with its first derivatives and unit normal.
struct LimitSample {
  std::array<double, 3> position{};
  std::array<double, 3> du{};
  std::array<double, 3> dv{};
  std::array<double, 3> normal{};
};

// Level 0 is the control mesh; levels 1..refined_level() come from
// OpenSubdiv's uniform refinement and stay in OpenSubdiv's flat arrays
// until a topology edit meets them, then in Linea's own (RefinedLevels).
// Caches (refinement, limit factory) are rebuilt lazily after an edit.
class Surface {
 public:
  // Validates everything; tags in `data` (scheme, boundary) win over `options`.
  Surface(const mesh::MeshData& data, const SurfaceOptions& options);
  Surface(const Surface& other);
  Surface& operator=(const Surface& other) = delete;
  // Moves let a feature model replace a surface by its regenerated state in one step.
  Surface(Surface&& other) noexcept;
  Surface& operator=(Surface&& other) noexcept;
  ~Surface();

  const SurfaceOptions& options() const { return options_; }
  const mesh::ControlMesh& control_mesh() const { return control_; }

  double edge_sharpness(int32_t v0, int32_t v1) const;
  void set_edge_sharpness(int32_t v0, int32_t v1, double sharpness);
  double vertex_sharpness(int32_t v) const;
  void set_vertex_sharpness(int32_t v, double sharpness);

  // Uniform refinement to `level` (0..max_level). Strong guarantee.
  void refine(int32_t level);
  int32_t refined_level() const;
  static constexpr int32_t max_level = 10;

  // Level queries; throw Error(out_of_range) for a level not held.
  std::size_t level_vertex_count(int32_t level) const;
  std::size_t level_face_count(int32_t level) const;
  std::size_t level_face_vertex_count(int32_t level) const;
  void level_positions(int32_t level, double* out) const;  // 3 per vertex
  void level_faces(int32_t level, int32_t* sizes, int32_t* vertices) const;
  void level_creases(int32_t level, std::vector<mesh::CreaseEdge>& creases) const;
  void level_corners(int32_t level, std::vector<mesh::CornerVertex>& corners) const;
  // For writing files: a refined level without the faces of holes. With
  // keep_holes, those faces are kept and tagged (to make the level a control mesh).
  mesh::MeshData level_mesh_data(int32_t level, bool keep_holes = false) const;
  // The vertex path of `level` along the edges of a control-mesh vertex path
  // (subdiv/level_path.h); throws naming the level or path[i].
  std::vector<int32_t> level_path(int32_t level, const std::vector<int32_t>& path, bool closed) const;
  // The path of level - 1 that refines to `path`, a path of `level` >= 1
  // (subdiv/level_path.h), or nothing when there is none.
  std::optional<std::vector<int32_t>> parent_level_path(int32_t level, const std::vector<int32_t>& path,
                                                        bool closed) const;

  // Replaces a region of the control mesh (ControlMesh::replace_region),
  // in O(size of the edit). Refined levels held are kept and updated
  // locally (subdiv/topology_update.h): the first such edit moves their
  // topology into Linea's own copy (O(levels), once), and a level updated
  // so numbers its components by slot (docs/feature-model.md, "Refined
  // levels"). An edit of more than a quarter of the faces refines afresh;
  // running out of memory after the control mesh changed drops the levels.
  // Strong guarantee for the control mesh.
  // With `restore`, it also receives what the edit replaced.
  mesh::TopologyEdit replace_region(const mesh::RegionEdit& edit, mesh::RegionRestore* restore = nullptr);
  // Undoes the replace_region that reported `report` and filled `restore`
  // (ControlMesh::revert_region), in O(size of the edit); refined levels
  // held follow as they follow replace_region. Strong guarantee for the
  // control mesh.
  void revert_region(const mesh::TopologyEdit& report, mesh::RegionRestore restore);
  // How many refined vertices the last topology change that met refined
  // levels (replace_region, adopt_refined_levels_across) gave a value:
  // every one when it refined afresh, 0 when it ran out of memory.
  std::size_t last_recomputed() const { return last_recomputed_; }

  // Keeping the refined levels across an edit of control-point positions
  // only (subdiv/refined_update.h): release them before the edit, restore
  // them after it with the vertices it moved, and only the refined vertices
  // that depend on those are recomputed. The caller promises the same
  // topology (faces, holes, creases, corners). A restore that runs out of
  // memory leaves the levels dropped rather than failing, so that it can
  // follow an edit that must not fail; nullptr restores nothing. Returns how
  // many refined vertices were recomputed.
  std::unique_ptr<RefinedLevels> release_refined_levels();
  std::size_t restore_refined_levels(std::unique_ptr<RefinedLevels> levels, const std::vector<int32_t>& moved) noexcept;
  // Takes over `from`'s refined levels when this control mesh has from's
  // topology, recomputing the refined vertices that depend on a control
  // vertex whose position differs (found by comparing the meshes, O(mesh)).
  // False, and nothing changed, when the topology differs or `from` holds
  // no levels. Strong guarantee. `recomputed` (if given) receives how many
  // refined vertices were recomputed.
  bool adopt_refined_levels(Surface& from, std::size_t* recomputed = nullptr);
  // Takes over `from`'s refined levels across a change of topology, for a
  // regeneration that made this control mesh afresh: this mesh's vertex v
  // is from's vertex from_vertex[v] (-1 for a new one). The faces whose loop
  // and hole tag did not change keep their refined descendants, the rest are
  // updated as by replace_region (subdiv/control_change.h finds the change,
  // O(mesh)). False, changing nothing, when `from` holds no levels, has
  // other options or from_vertex is no one-to-one map of the vertices.
  // Throws std::bad_alloc (changing nothing) only before it takes the
  // levels; running out of memory after that leaves both without levels.
  bool adopt_refined_levels_across(Surface& from, const std::vector<int32_t>& from_vertex);

  // Unit limit normals at control vertices (each from a face around it).
  std::vector<std::array<double, 3>> vertex_limit_normals(const std::vector<int32_t>& vertices) const;

  // Limit surface at (u, v) of a control face; throws for a bad face or (u, v).
  LimitSample evaluate_limit(int32_t face, double u, double v) const;
  // Limit position (and unit normal if requested) of every vertex of a level.
  void limit_points(int32_t level, double* positions, double* normals) const;

 private:
  void check_level(int32_t level) const;
  void update_levels_after(const mesh::TopologyEdit& report, const std::vector<int32_t>& corners) noexcept;
  void follow_change(const ControlChange& change) noexcept;
  static void write_limit_points(const OpenSubdiv::Far::TopologyRefiner& refiner, const std::vector<double>& level_positions,
                                 double* positions, double* normals);
  void level_faces_with_holes(int32_t level, mesh::MeshData& data) const;
  void edit_creases(const std::function<void(mesh::ControlMesh&)>& edit);
  const LimitEvaluator& limit_evaluator() const;  // built on first use
  void invalidate();

  SurfaceOptions options_;
  mesh::ControlMesh control_;
  std::unique_ptr<RefinedLevels> refined_;
  mutable std::unique_ptr<LimitEvaluator> limit_;
  std::size_t last_recomputed_ = 0;
};

}  // namespace linea::subdiv
