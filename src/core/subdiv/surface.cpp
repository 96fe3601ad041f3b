// A subdivision surface: control mesh, options, refined levels and limit evaluation.
#include "core/subdiv/surface.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/subdiv/control_change.h"
#include "core/subdiv/level_path.h"
#include "core/subdiv/limit_evaluator.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/point_array.h"
#include "core/subdiv/refined_levels.h"
#include "core/subdiv/refined_update.h"
#include "core/subdiv/topology_update.h"
#include "core/subdiv/vec3.h"

namespace linea::subdiv {
namespace {

SurfaceOptions merged_options(const mesh::MeshData& data, SurfaceOptions options) {
  if (data.scheme) options.scheme = *data.scheme;
  if (data.boundary) options.boundary = *data.boundary;
  return options;
}

void check_scheme(const mesh::MeshData& data, mesh::Scheme scheme) {
  if (scheme != mesh::Scheme::loop) return;
  for (std::size_t f = 0; f < data.face_count(); ++f) {
    if (data.face_sizes[f] != 3) {
      throw Error(Status::invalid_argument,
                  "options.scheme: Loop subdivision needs a triangle mesh, but face " +
                      std::to_string(f) + " has " + std::to_string(data.face_sizes[f]) +
                      " vertices");
    }
  }
}


}  // namespace

Surface::Surface(const mesh::MeshData& data, const SurfaceOptions& options)
    : options_(merged_options(data, options)), control_(data) {
  check_scheme(data, options_.scheme);
}

// Editable levels are copied with their numbering; others are refined again.
Surface::Surface(const Surface& other) : options_(other.options_), control_(other.control_) {
  if (other.refined_) {
    refined_ = other.refined_->copy_editable();
    if (!refined_) refine(other.refined_->level());
  }
}

Surface::Surface(Surface&& other) noexcept = default;
Surface& Surface::operator=(Surface&& other) noexcept = default;
Surface::~Surface() = default;

void Surface::invalidate() { limit_.reset(); }

double Surface::edge_sharpness(int32_t v0, int32_t v1) const {
  return control_.edge_sharpness(v0, v1);
}

double Surface::vertex_sharpness(int32_t v) const { return control_.vertex_sharpness(v); }

// A crease edit recomputes the refined levels it had, before anything is committed.
void Surface::edit_creases(const std::function<void(mesh::ControlMesh&)>& edit) {
  mesh::ControlMesh edited(control_);
  edit(edited);
  std::unique_ptr<RefinedLevels> levels;
  if (refined_)
    levels = std::make_unique<RefinedLevels>(edited.to_mesh_data(), options_, refined_->level());
  control_ = std::move(edited);
  refined_ = std::move(levels);
  invalidate();
}

void Surface::set_edge_sharpness(int32_t v0, int32_t v1, double sharpness) {
  edit_creases([&](mesh::ControlMesh& m) { m.set_edge_sharpness(v0, v1, sharpness); });
}

void Surface::set_vertex_sharpness(int32_t v, double sharpness) {
  edit_creases([&](mesh::ControlMesh& m) { m.set_vertex_sharpness(v, sharpness); });
}

void Surface::refine(int32_t level) {
  if (level < 0 || level > max_level) {
    throw Error(Status::out_of_range, "level: " + std::to_string(level) +
                                          " is outside 0.." + std::to_string(max_level));
  }
  if (level == refined_level()) return;
  if (level == 0) {
    refined_.reset();
    return;
  }
  refined_ = std::make_unique<RefinedLevels>(control_.to_mesh_data(), options_, level);
}

int32_t Surface::refined_level() const { return refined_ ? refined_->level() : 0; }

void Surface::check_level(int32_t level) const {
  if (level < 0 || level > refined_level()) {
    throw Error(Status::out_of_range,
                "level: " + std::to_string(level) + " is not held; the surface has levels 0.." +
                    std::to_string(refined_level()) + " (call linea_surface_refine first)");
  }
}

std::size_t Surface::level_vertex_count(int32_t level) const {
  check_level(level);
  if (level == 0) return control_.vertex_count();
  if (refined_->editable()) return refined_->editable_levels().components[level].live_vertices;
  return static_cast<std::size_t>(refined_->refiner().GetLevel(level).GetNumVertices());
}

std::size_t Surface::level_face_count(int32_t level) const {
  check_level(level);
  if (level == 0) return control_.face_count();
  if (refined_->editable()) return refined_->editable_levels().face_count(level);
  const auto& topology = refined_->refiner().GetLevel(level);
  std::size_t count = 0;
  for (int f = 0; f < topology.GetNumFaces(); ++f)
    if (!topology.IsFaceHole(f)) ++count;
  return count;
}

std::size_t Surface::level_face_vertex_count(int32_t level) const {
  check_level(level);
  if (level == 0) return control_.face_vertex_count();
  if (refined_->editable()) {
    const EditableLevels& own = refined_->editable_levels();
    return own.face_count(level) * static_cast<std::size_t>(own.components[level].face_size);
  }
  const auto& topology = refined_->refiner().GetLevel(level);
  std::size_t count = 0;
  for (int f = 0; f < topology.GetNumFaces(); ++f)
    if (!topology.IsFaceHole(f)) count += static_cast<std::size_t>(topology.GetFaceVertices(f).size());
  return count;
}

void Surface::level_positions(int32_t level, double* out) const {
  check_level(level);
  if (level == 0) {
    std::vector<double> positions;
    control_.copy_positions(positions);
    std::copy(positions.begin(), positions.end(), out);
    return;
  }
  const auto& positions = refined_->positions(level);
  if (refined_->editable()) {
    refined_->editable_levels().positions(level, positions, out);
    return;
  }
  std::copy(positions.begin(), positions.end(), out);
}

// Faces of refined levels that descend from hole faces are not part of the surface.
void Surface::level_faces(int32_t level, int32_t* sizes, int32_t* vertices) const {
  check_level(level);
  if (level == 0) {
    std::vector<int32_t> face_sizes, face_vertices;
    control_.copy_faces(face_sizes, face_vertices);
    std::copy(face_sizes.begin(), face_sizes.end(), sizes);
    std::copy(face_vertices.begin(), face_vertices.end(), vertices);
    return;
  }
  if (refined_->editable()) {
    refined_->editable_levels().faces(level, sizes, vertices, nullptr);
    return;
  }
  const auto& topology = refined_->refiner().GetLevel(level);
  for (int f = 0; f < topology.GetNumFaces(); ++f) {
    if (topology.IsFaceHole(f)) continue;
    const auto loop = topology.GetFaceVertices(f);
    *sizes++ = loop.size();
    for (int k = 0; k < loop.size(); ++k) *vertices++ = loop[k];
  }
}

// OpenSubdiv tags the child faces of a hole as holes at every level.
void Surface::level_faces_with_holes(int32_t level, mesh::MeshData& data) const {
  if (refined_->editable()) {
    const EditableLevels& own = refined_->editable_levels();
    const LevelComponents& c = own.components[level];
    data.face_sizes.resize(c.live_faces);
    data.face_vertices.resize(c.live_faces * static_cast<std::size_t>(c.face_size));
    data.holes.clear();
    own.faces(level, data.face_sizes.data(), data.face_vertices.data(), &data.holes);
    return;
  }
  const auto& topology = refined_->refiner().GetLevel(level);
  data.face_sizes.clear();
  data.face_vertices.clear();
  data.holes.clear();
  for (int f = 0; f < topology.GetNumFaces(); ++f) {
    if (topology.IsFaceHole(f)) data.holes.push_back(static_cast<int32_t>(data.face_sizes.size()));
    const auto loop = topology.GetFaceVertices(f);
    data.face_sizes.push_back(loop.size());
    data.face_vertices.insert(data.face_vertices.end(), loop.begin(), loop.end());
  }
}

void Surface::level_creases(int32_t level, std::vector<mesh::CreaseEdge>& creases) const {
  check_level(level);
  if (level == 0) {
    control_.copy_creases(creases);
    return;
  }
  if (refined_->editable()) {
    refined_->editable_levels().creases(level, creases);
    return;
  }
  creases.clear();
  const auto& topology = refined_->refiner_with_edges().GetLevel(level);
  // OpenSubdiv tags boundary edges infinitely sharp; they are not creases.
  for (int e = 0; e < topology.GetNumEdges(); ++e) {
    if (topology.IsEdgeBoundary(e)) continue;
    const float sharpness = topology.GetEdgeSharpness(e);
    if (sharpness > 0.0f) {
      const auto ends = topology.GetEdgeVertices(e);
      creases.push_back({ends[0], ends[1], static_cast<double>(sharpness)});
    }
  }
}

void Surface::level_corners(int32_t level, std::vector<mesh::CornerVertex>& corners) const {
  check_level(level);
  if (level == 0) {
    control_.copy_corners(corners);
    return;
  }
  if (refined_->editable()) {
    refined_->editable_levels().corners(level, corners);
    return;
  }
  corners.clear();
  // The corner test counts the faces at each vertex, which needs full topology.
  const auto& topology = refined_->refiner_with_edges().GetLevel(level);
  // Boundary corners made sharp by the edge-and-corner rule are not tagged corners.
  const bool corner_rule = options_.boundary == mesh::BoundaryInterpolation::edge_and_corner;
  for (int v = 0; v < topology.GetNumVertices(); ++v) {
    if (corner_rule && topology.IsVertexCorner(v) && topology.IsVertexInfSharp(v)) continue;
    const float sharpness = topology.GetVertexSharpness(v);
    if (sharpness > 0.0f) corners.push_back({v, static_cast<double>(sharpness)});
  }
}

mesh::MeshData Surface::level_mesh_data(int32_t level, bool keep_holes) const {
  mesh::MeshData data;
  if (level == 0) {
    data = control_.to_mesh_data();
  } else {
    data.positions.resize(3 * level_vertex_count(level));
    level_positions(level, data.positions.data());
    data.face_sizes.resize(level_face_count(level));
    data.face_vertices.resize(level_face_vertex_count(level));
    level_faces(level, data.face_sizes.data(), data.face_vertices.data());
    level_creases(level, data.creases);
    level_corners(level, data.corners);
    if (keep_holes) level_faces_with_holes(level, data);
  }
  data.scheme = options_.scheme;
  data.boundary = options_.boundary;
  return data;
}

std::vector<int32_t> Surface::level_path(int32_t level, const std::vector<int32_t>& path,
                                         bool closed) const {
  check_level(level);
  std::vector<int32_t> checked = checked_path(control_, path, closed);
  if (level == 0) return checked;
  if (refined_->editable())
    return editable_level_path(refined_->editable_levels(), control_, level, std::move(checked), closed);
  return map_path_to_level(refined_->refiner(), level, std::move(checked), closed);
}

std::optional<std::vector<int32_t>> Surface::parent_level_path(int32_t level, const std::vector<int32_t>& path,
                                                               bool closed) const {
  check_level(level);
  if (level < 1) throw Error(Status::out_of_range, "level: level 0 has no parent level");
  if (refined_->editable())
    return editable_parent_level_path(refined_->editable_levels(), control_, level, path, closed);
  return map_path_to_parent_level(refined_->refiner(), level, path, closed);
}

mesh::TopologyEdit Surface::replace_region(const mesh::RegionEdit& edit, mesh::RegionRestore* restore) {
  if (!refined_) {
    mesh::TopologyEdit report = control_.replace_region(edit, restore);
    invalidate();
    return report;
  }
  // The corners of the removed faces, read before they go (the edit is checked only by replace_region).
  std::vector<int32_t> corners;
  for (int32_t f : edit.remove_faces)
    if (f >= 0 && static_cast<std::size_t>(f) < control_.face_count())
      corners.insert(corners.end(), control_.face(f).begin(), control_.face(f).end());
  mesh::TopologyEdit report = control_.replace_region(edit, restore);  // throws only before its first change
  invalidate();
  update_levels_after(report, corners);
  return report;
}

// The levels follow the inverse edit: the reverted edit's new faces are its removed ones.
void Surface::revert_region(const mesh::TopologyEdit& report, mesh::RegionRestore restore) {
  if (!refined_) {
    control_.revert_region(report, std::move(restore));
    invalidate();
    return;
  }
  const mesh::TopologyEdit inverse = mesh::inverse_edit(report);
  std::vector<int32_t> corners;
  for (int32_t f : report.added_faces)
    if (f >= 0 && static_cast<std::size_t>(f) < control_.face_count())
      corners.insert(corners.end(), control_.face(f).begin(), control_.face(f).end());
  control_.revert_region(report, std::move(restore));  // throws only before its first change
  invalidate();
  update_levels_after(inverse, corners);
}

// Out of memory while the levels follow an edit already made leaves them dropped.
void Surface::update_levels_after(const mesh::TopologyEdit& report, const std::vector<int32_t>& corners) noexcept {
  try {
    ControlChange change{report, {}};
    std::unordered_map<int32_t, int32_t> moved(report.moved_vertices.begin(), report.moved_vertices.end());
    const std::unordered_set<int32_t> removed(report.removed_vertices.begin(), report.removed_vertices.end());
    std::unordered_set<int32_t> seeds;
    for (int32_t v : corners) {
      if (removed.count(v)) continue;
      const auto it = moved.find(v);
      seeds.insert(it == moved.end() ? v : it->second);
    }
    for (int32_t f : report.added_faces)
      for (int32_t v : control_.face(f)) seeds.insert(v);
    change.seeds.assign(seeds.begin(), seeds.end());
    std::sort(change.seeds.begin(), change.seeds.end());
    follow_change(change);
  } catch (...) {
    refined_.reset();
    last_recomputed_ = 0;
  }
}

void Surface::follow_change(const ControlChange& change) noexcept {
  last_recomputed_ = 0;
  try {
    const int level = refined_->level();
    // Beyond a quarter of the faces refining afresh costs less than the local
    // walk; a kept vertex left on no face is rare enough to do the same.
    bool afresh = change.edit.removed_faces.size() + change.edit.added_faces.size() > control_.face_count() / 4;
    for (int32_t v : change.seeds) afresh = afresh || control_.is_isolated(v);
    if (afresh) {
      refined_.reset();
      refined_ = std::make_unique<RefinedLevels>(control_.to_mesh_data(), options_, level);
      for (int l = 1; l <= level; ++l) last_recomputed_ += level_vertex_count(l);
      return;
    }
    EditableLevels& own = refined_->make_editable();
    last_recomputed_ = update_refined_topology(own, refined_->all_positions(), control_, options_, change);
  } catch (...) {
    refined_.reset();
    last_recomputed_ = 0;
  }
}

bool Surface::adopt_refined_levels_across(Surface& from, const std::vector<int32_t>& from_vertex) {
  if (!from.refined_ || !(options_.scheme == from.options_.scheme && options_.boundary == from.options_.boundary))
    return false;
  ControlChange change;
  try {
    change = control_change(from.control_, control_, from_vertex);  // out of memory: before any change
  } catch (const Error&) {
    return false;  // not a correspondence of the two meshes
  }
  refined_ = std::move(from.refined_);
  invalidate();
  follow_change(change);
  return true;
}

std::unique_ptr<RefinedLevels> Surface::release_refined_levels() { return std::move(refined_); }

std::size_t Surface::restore_refined_levels(std::unique_ptr<RefinedLevels> levels,
                                           const std::vector<int32_t>& moved) noexcept {
  if (!levels) return 0;
  try {
    RefinedUpdate update = levels->editable() ? plan_editable_update(levels->editable_levels(), control_, options_, moved)
                                              : plan_refined_update(*levels, control_, options_, moved);
    apply_refined_update(*levels, update);
    refined_ = std::move(levels);
    invalidate();
    return update.recomputed();
  } catch (...) {
    return 0;  // out of memory (or OpenSubdiv refusing the patch): the levels stay dropped
  }
}

namespace {

template <typename T>
void sort_by_bytes(std::vector<T>& items) {
  std::sort(items.begin(), items.end(), [](const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) < 0; });
}

// Faces, holes, creases and corners alike (vertex positions aside).
bool same_topology(const mesh::ControlMesh& a, const mesh::ControlMesh& b) {
  if (a.vertex_count() != b.vertex_count() || a.face_count() != b.face_count() ||
      a.face_vertex_count() != b.face_vertex_count())
    return false;
  for (int32_t f = 0; f < static_cast<int32_t>(a.face_count()); ++f)
    if (a.face(f) != b.face(f) || a.is_hole(f) != b.is_hole(f)) return false;
  std::vector<mesh::CreaseEdge> ca, cb;
  a.copy_creases(ca);
  b.copy_creases(cb);
  if (ca.size() != cb.size()) return false;
  for (auto& c : ca)
    if (c.v0 > c.v1) std::swap(c.v0, c.v1);
  for (auto& c : cb)
    if (c.v0 > c.v1) std::swap(c.v0, c.v1);
  sort_by_bytes(ca);
  sort_by_bytes(cb);
  if (ca.size() != cb.size() || (!ca.empty() && std::memcmp(ca.data(), cb.data(), ca.size() * sizeof(ca[0])) != 0))
    return false;
  for (int32_t v = 0; v < static_cast<int32_t>(a.vertex_count()); ++v)
    if (a.vertex_sharpness(v) != b.vertex_sharpness(v)) return false;
  return true;
}

}  // namespace

bool Surface::adopt_refined_levels(Surface& from, std::size_t* recomputed) {
  if (!from.refined_ || !(options_.scheme == from.options_.scheme && options_.boundary == from.options_.boundary) ||
      !same_topology(control_, from.control_))
    return false;
  std::vector<int32_t> moved;
  for (int32_t v = 0; v < static_cast<int32_t>(control_.vertex_count()); ++v)
    if (std::memcmp(control_.position(v).data(), from.control_.position(v).data(), sizeof(mesh::Point3)) != 0)
      moved.push_back(v);
  RefinedUpdate update = from.refined_->editable()
                             ? plan_editable_update(from.refined_->editable_levels(), control_, options_, moved)
                             : plan_refined_update(*from.refined_, control_, options_, moved);
  apply_refined_update(*from.refined_, update);
  if (recomputed) *recomputed = update.recomputed();
  refined_ = std::move(from.refined_);
  invalidate();
  return true;
}

// The limit surface of a face depends only on the faces around its corners,
// so the normal at v is exact on the patch of faces around the vertices of
// v's faces. One patch serves all the vertices: the cost follows them, not
// the mesh (a feature insertion must not walk the whole surface).
std::vector<std::array<double, 3>> Surface::vertex_limit_normals(const std::vector<int32_t>& vertices) const {
  std::vector<int32_t> patch_faces;
  std::unordered_set<int32_t> in_patch;
  for (int32_t v : vertices) {
    if (v < 0 || static_cast<std::size_t>(v) >= control_.vertex_count())
      throw Error(Status::out_of_range, "vertices: " + std::to_string(v) + " is not a control vertex");
    for (int32_t f : control_.vertex_faces(v))
      for (int32_t corner : control_.face(f))
        for (int32_t g : control_.vertex_faces(corner))
          if (in_patch.insert(g).second) patch_faces.push_back(g);
  }
  std::vector<int32_t> global;
  mesh::MeshData patch = control_.extract_faces(patch_faces, global);
  patch.scheme = options_.scheme;
  patch.boundary = options_.boundary;
  std::unordered_map<int32_t, int32_t> local;
  for (std::size_t i = 0; i < global.size(); ++i) local.emplace(global[i], static_cast<int32_t>(i));
  const LimitEvaluator limit(patch, options_);
  std::vector<std::array<double, 3>> normals;
  normals.reserve(vertices.size());
  for (int32_t v : vertices) {
    std::array<double, 3> normal{0, 0, 0};
    std::size_t offset = 0;
    for (std::size_t f = 0; f < patch.face_count(); ++f) {
      const auto size = static_cast<std::size_t>(patch.face_sizes[f]);
      const auto begin = patch.face_vertices.begin() + offset;
      const auto it = std::find(begin, begin + size, local.count(v) ? local[v] : -1);
      offset += size;
      if (it == begin + size || !limit.has_limit(static_cast<int32_t>(f))) continue;
      normal = limit.evaluate_corner(static_cast<int32_t>(f), static_cast<int32_t>(it - begin)).normal;
      break;
    }
    normals.push_back(normal);
  }
  return normals;
}

const LimitEvaluator& Surface::limit_evaluator() const {
  if (!limit_) limit_ = std::make_unique<LimitEvaluator>(control_.to_mesh_data(), options_);
  return *limit_;
}

LimitSample Surface::evaluate_limit(int32_t face, double u, double v) const {
  return limit_evaluator().evaluate(face, u, v);
}

void Surface::limit_points(int32_t level, double* positions, double* normals) const {
  check_level(level);
  if (level == 0) {
    // Each control vertex's limit point is the limit at its corner of a
    // face around it; vertices on no face with a limit stay where they are.
    const LimitEvaluator& limit = limit_evaluator();
    std::vector<double> control;
    control_.copy_positions(control);
    std::copy(control.begin(), control.end(), positions);
    if (normals) std::fill(normals, normals + control.size(), 0.0);
    std::vector<bool> done(control_.vertex_count(), false);
    for (int32_t f = 0; f < static_cast<int32_t>(control_.face_count()); ++f) {
      if (!limit.has_limit(f)) continue;
      const auto& loop = control_.face(f);
      for (int32_t corner = 0; corner < static_cast<int32_t>(loop.size()); ++corner) {
        const auto v = static_cast<std::size_t>(loop[corner]);
        if (done[v]) continue;
        done[v] = true;
        const LimitSample sample = limit.evaluate_corner(f, corner);
        std::copy(sample.position.begin(), sample.position.end(), positions + 3 * v);
        if (normals) std::copy(sample.normal.begin(), sample.normal.end(), normals + 3 * v);
      }
    }
    return;
  }
  if (refined_->editable()) {
    // The level as a control mesh of its own: OpenSubdiv's limit masks of its vertices read only the level.
    mesh::MeshData data = level_mesh_data(level, true);
    const std::unique_ptr<Far::TopologyRefiner> own = make_topology_refiner(data, options_);
    write_limit_points(*own, data.positions, positions, normals);
    return;
  }
  // PrimvarRefiner::Limit works on the last level of a refiner, so a lower
  // level than the one held gets a refiner of its own.
  std::unique_ptr<RefinedLevels> own;
  const RefinedLevels* levels = refined_.get();
  if (level != refined_->level()) {
    own = std::make_unique<RefinedLevels>(control_.to_mesh_data(), options_, level);
    levels = own.get();
  }
  write_limit_points(levels->refiner_with_edges(), levels->positions(level), positions, normals);
}

// Limit positions (and unit normals) of the last level of `refiner`, whose vertices are at `level_positions`.
void Surface::write_limit_points(const Far::TopologyRefiner& refiner, const std::vector<double>& level_positions,
                                 double* positions, double* normals) {
  const std::size_t n = level_positions.size() / 3;
  std::vector<double> du(3 * n), dv(3 * n);
  Far::PrimvarRefinerReal<double> primvar(refiner);
  PointArray src{const_cast<double*>(level_positions.data())};
  PointArray dst{positions}, tan1{du.data()}, tan2{dv.data()};
  primvar.Limit(src, dst, tan1, tan2);
  if (normals) {
    for (std::size_t v = 0; v < n; ++v) {
      const Vec3 a{du[3 * v], du[3 * v + 1], du[3 * v + 2]};
      const Vec3 b{dv[3 * v], dv[3 * v + 1], dv[3 * v + 2]};
      const Vec3 normal = normalized(cross(a, b));
      std::copy(normal.begin(), normal.end(), normals + 3 * v);
    }
  }
}

}  // namespace linea::subdiv
