// Updating Linea's own refined levels locally after a control-mesh edit, with OpenSubdiv refining a patch around it.
#include "core/subdiv/topology_update.h"

#include <algorithm>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/refined_levels.h"

namespace linea::subdiv {
namespace {

using Far::Index;

bool valid(Index i) { return i >= 0; }

// The faces within three rings of the seeds, refined by OpenSubdiv with every
// level's edges, and its positions.
struct Patch {
  std::vector<int32_t> faces, vertices;  // control indices of the patch's faces and vertices
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::vector<std::vector<double>> positions;
  std::vector<Index> seeds;  // patch indices of the seeds
};

Patch make_patch(const mesh::ControlMesh& control, const SurfaceOptions& options, const std::vector<int32_t>& seeds,
                 int top) {
  Patch patch;
  patch.faces = faces_around(control, seeds, 3);
  const mesh::MeshData data = control.extract_faces(patch.faces, patch.vertices);
  patch.refiner = make_topology_refiner(data, options);
  Far::TopologyRefiner::UniformOptions uniform(top);
  uniform.fullTopologyInLastLevel = true;
  patch.refiner->RefineUniform(uniform);
  interpolate_positions(*patch.refiner, data.positions, patch.positions);
  std::unordered_map<int32_t, Index> local;
  for (std::size_t i = 0; i < patch.vertices.size(); ++i) local.emplace(patch.vertices[i], static_cast<Index>(i));
  for (int32_t v : seeds) {
    const auto it = local.find(v);
    if (it != local.end()) patch.seeds.push_back(it->second);  // an isolated seed is on no face
  }
  return patch;
}

// Walks the patch's levels beside the held ones, mapping every patch
// component to its slot. With `edits`, a component that has no slot yet (a
// descendant of an added face) gets one and the patch's topology; without,
// every slot must exist already.
class PatchWalk {
 public:
  PatchWalk(EditableLevels& levels, std::vector<std::vector<double>>* positions, const SurfaceOptions& options,
            bool edits)
      : levels_(levels), positions_(positions), edits_(edits),
        corner_rule_(options.boundary == mesh::BoundaryInterpolation::edge_and_corner) {}

  // Calls `value(level, slot, xyz)` for every refined vertex that depends on a seed.
  template <typename Value>
  void run(const Patch& patch, Value&& value) {
    std::vector<int32_t> vertex(patch.vertices.begin(), patch.vertices.end());
    std::vector<int32_t> face(patch.faces.begin(), patch.faces.end());
    std::vector<Index> affected = patch.seeds;
    for (int l = 0; l < levels_.level(); ++l) {
      const Far::TopologyLevel& p = patch.refiner->GetLevel(l);
      const Far::TopologyLevel& pc = patch.refiner->GetLevel(l + 1);
      std::vector<int32_t> child_vertex = map_vertices(p, pc, l, vertex, face);
      face = map_faces(p, pc, l, face, child_vertex);
      vertex = std::move(child_vertex);
      affected = next_affected(p, affected, levels_.loop_scheme);
      for (Index v : affected) value(l + 1, vertex[static_cast<std::size_t>(v)], patch.positions[l + 1].data() + 3 * v);
      if (edits_) refresh_sharpness(pc, l + 1, affected, vertex);
    }
  }

 private:
  int32_t new_vertex(int l, int32_t parent) {
    if (!edits_) throw Error(Status::internal_error, "levels: a refined vertex of the patch has no slot");
    LevelComponents& c = levels_.components[l];
    int32_t slot;
    if (!c.free_vertices.empty()) {
      slot = c.free_vertices.back();
      c.free_vertices.pop_back();
    } else {
      slot = static_cast<int32_t>(c.vertex_live.size());
      c.vertex_live.push_back(0);
      c.vertex_faces.push_back(0);
      c.vertex_parent.push_back(-1);
      (*positions_)[l].resize((*positions_)[l].size() + 3, 0.0);
      if (l < levels_.level()) levels_.children[l].vertex_child.push_back(-1);
    }
    const auto s = static_cast<std::size_t>(slot);
    c.vertex_live[s] = 1;
    c.vertex_faces[s] = 0;
    c.vertex_parent[s] = parent;
    c.corners.erase(slot);
    if (l < levels_.level()) levels_.children[l].vertex_child[s] = -1;
    ++c.live_vertices;
    return slot;
  }

  int32_t new_face(int l, const int32_t* loop, bool hole) {
    LevelComponents& c = levels_.components[l];
    const auto n = static_cast<std::size_t>(c.face_size);
    int32_t slot;
    if (!c.free_faces.empty()) {
      slot = c.free_faces.back();
      c.free_faces.pop_back();
    } else {
      slot = static_cast<int32_t>(c.face_live.size());
      c.face_live.push_back(0);
      c.face_hole.push_back(0);
      c.face_vertices.resize(c.face_vertices.size() + n, -1);
      if (l < levels_.level()) {
        LevelChildren& ch = levels_.children[l];
        ch.face_child.push_back(-1);
        ch.edge_child.resize(ch.edge_child.size() + n, -1);
        ch.child_faces.resize(ch.child_faces.size() + static_cast<std::size_t>(levels_.refined_children()), -1);
      }
    }
    const auto s = static_cast<std::size_t>(slot);
    c.face_live[s] = 1;
    c.face_hole[s] = hole ? 1 : 0;
    for (std::size_t k = 0; k < n; ++k) {
      c.face_vertices[n * s + k] = loop[k];
      ++c.vertex_faces[static_cast<std::size_t>(loop[k])];
    }
    if (l < levels_.level()) {
      LevelChildren& ch = levels_.children[l];
      ch.face_child[s] = -1;
      std::fill_n(ch.edge_child.begin() + static_cast<std::ptrdiff_t>(n * s), n, -1);
      const auto kids = static_cast<std::size_t>(levels_.refined_children());
      std::fill_n(ch.child_faces.begin() + static_cast<std::ptrdiff_t>(kids * s), kids, -1);
    }
    ++c.live_faces;
    if (hole) ++c.live_holes;
    return slot;
  }

  // The slots of level l + 1's patch vertices, made where the held level has none.
  std::vector<int32_t> map_vertices(const Far::TopologyLevel& p, const Far::TopologyLevel& pc, int l,
                                    const std::vector<int32_t>& vertex, const std::vector<int32_t>& face) {
    LevelChildren& ch = levels_.children[l];
    std::vector<int32_t> child(static_cast<std::size_t>(pc.GetNumVertices()), -1);
    for (Index f = 0; f < p.GetNumFaces() && !levels_.loop_scheme; ++f) {
      const Index patch_child = p.GetFaceChildVertex(f);
      if (!valid(patch_child)) continue;
      int32_t& slot = ch.face_child[static_cast<std::size_t>(face[f])];
      if (slot < 0) slot = new_vertex(l + 1, -1);
      child[patch_child] = slot;
    }
    // An edge's child is kept on every face corner along it; a new edge gets one vertex for all.
    std::vector<int32_t> edge(static_cast<std::size_t>(p.GetNumEdges()), -1);
    for (Index f = 0; f < p.GetNumFaces(); ++f) {
      const Far::ConstIndexArray edges = p.GetFaceEdges(f);
      for (int k = 0; k < edges.size(); ++k) {
        const int32_t held = ch.edge_child[levels_.edge_child_index(l, face[f], k)];
        if (held >= 0) edge[edges[k]] = held;
      }
    }
    for (Index f = 0; f < p.GetNumFaces(); ++f) {
      const Far::ConstIndexArray edges = p.GetFaceEdges(f);
      for (int k = 0; k < edges.size(); ++k) {
        int32_t& held = ch.edge_child[levels_.edge_child_index(l, face[f], k)];
        if (edge[edges[k]] < 0) edge[edges[k]] = new_vertex(l + 1, -1);
        if (held < 0) held = edge[edges[k]];
      }
    }
    for (Index e = 0; e < p.GetNumEdges(); ++e)
      if (valid(p.GetEdgeChildVertex(e))) child[p.GetEdgeChildVertex(e)] = edge[e];
    for (Index v = 0; v < p.GetNumVertices(); ++v) {
      int32_t& slot = ch.vertex_child[static_cast<std::size_t>(vertex[v])];
      if (slot < 0) slot = new_vertex(l + 1, vertex[v]);
      child[p.GetVertexChildVertex(v)] = slot;
    }
    return child;
  }

  // The slots of level l + 1's patch faces; an added face's children are made with the patch's loops.
  std::vector<int32_t> map_faces(const Far::TopologyLevel& p, const Far::TopologyLevel& pc, int l,
                                 const std::vector<int32_t>& face, const std::vector<int32_t>& child_vertex) {
    LevelChildren& ch = levels_.children[l];
    std::vector<int32_t> child(static_cast<std::size_t>(pc.GetNumFaces()), -1);
    int32_t loop[4];
    for (Index f = 0; f < p.GetNumFaces(); ++f) {
      const Far::ConstIndexArray kids = p.GetFaceChildFaces(f);
      for (int k = 0; k < kids.size(); ++k) {
        int32_t& slot = ch.child_faces[levels_.child_face_index(l, face[f], k)];
        if (slot < 0) {
          if (!edits_) throw Error(Status::internal_error, "levels: a refined face of the patch has no slot");
          const Far::ConstIndexArray corners = pc.GetFaceVertices(kids[k]);
          for (int i = 0; i < corners.size(); ++i) loop[i] = child_vertex[corners[i]];
          slot = new_face(l + 1, loop, pc.IsFaceHole(kids[k]));
        }
        child[kids[k]] = slot;
      }
    }
    return child;
  }

  // Creases of the edges around the recomputed vertices and their corner
  // sharpness, as the patch has them (its boundary lies far beyond them).
  void refresh_sharpness(const Far::TopologyLevel& pc, int l, const std::vector<Index>& affected,
                         const std::vector<int32_t>& vertex) {
    LevelComponents& c = levels_.components[l];
    std::unordered_set<Index> edges;
    for (Index v : affected) {
      const int32_t slot = vertex[static_cast<std::size_t>(v)];
      const bool rule = corner_rule_ && pc.IsVertexCorner(v) && pc.IsVertexInfSharp(v);
      if (!rule && pc.GetVertexSharpness(v) > 0.0f) c.corners[slot] = pc.GetVertexSharpness(v);
      else c.corners.erase(slot);
      for (Index e : pc.GetVertexEdges(v)) edges.insert(e);
    }
    for (Index e : edges) {
      const Far::ConstIndexArray ends = pc.GetEdgeVertices(e);
      const uint64_t key = mesh::undirected_edge_key(vertex[ends[0]], vertex[ends[1]]);
      if (!pc.IsEdgeBoundary(e) && pc.GetEdgeSharpness(e) > 0.0f) c.creases[key] = pc.GetEdgeSharpness(e);
      else c.creases.erase(key);
    }
  }

  EditableLevels& levels_;
  std::vector<std::vector<double>>* positions_;
  bool edits_;
  bool corner_rule_;
};

void free_vertex(LevelComponents& c, int32_t v) {
  c.vertex_live[static_cast<std::size_t>(v)] = 0;
  c.corners.erase(v);
  c.free_vertices.push_back(v);
  --c.live_vertices;
}

// Removes the descendants of the removed control faces level by level: their
// child faces, and every vertex left on no face whose parent is gone too (a
// vertex child of a kept vertex stays, for the faces that come).
void remove_descendants(EditableLevels& levels, const mesh::TopologyEdit& edit) {
  const LevelChildren& top = levels.children[0];
  std::vector<int32_t> faces;
  for (int32_t f : edit.removed_faces) {
    const int32_t kids = levels.control_children(top.corner_count[static_cast<std::size_t>(f)]);
    for (int32_t k = 0; k < kids; ++k) faces.push_back(top.child_faces[levels.child_face_index(0, f, k)]);
  }
  const std::unordered_set<int32_t> removed_control(edit.removed_vertices.begin(), edit.removed_vertices.end());
  std::vector<int32_t> candidates;
  for (int32_t v : edit.removed_vertices) candidates.push_back(top.vertex_child[static_cast<std::size_t>(v)]);
  for (int l = 1; l <= levels.level(); ++l) {
    LevelComponents& c = levels.components[l];
    const auto n = static_cast<std::size_t>(c.face_size);
    std::vector<int32_t> next;
    for (int32_t f : faces) {
      const auto s = static_cast<std::size_t>(f);
      if (!c.face_live[s]) continue;
      c.face_live[s] = 0;
      --c.live_faces;
      if (c.face_hole[s]) --c.live_holes;
      c.free_faces.push_back(f);
      for (std::size_t k = 0; k < n; ++k) {
        const int32_t v = c.face_vertices[n * s + k];
        --c.vertex_faces[static_cast<std::size_t>(v)];
        candidates.push_back(v);
      }
      if (l < levels.level())
        for (int32_t k = 0; k < levels.refined_children(); ++k)
          next.push_back(levels.children[l].child_faces[levels.child_face_index(l, f, k)]);
    }
    for (int32_t v : candidates) {
      const auto s = static_cast<std::size_t>(v);
      if (v < 0 || !c.vertex_live[s] || c.vertex_faces[s] > 0) continue;
      const int32_t parent = c.vertex_parent[s];
      const bool parent_kept = parent >= 0 && (l == 1 ? removed_control.count(parent) == 0
                                                      : levels.components[l - 1].vertex_live[static_cast<std::size_t>(parent)] != 0);
      if (!parent_kept) free_vertex(c, v);
    }
    std::sort(c.free_faces.begin(), c.free_faces.end(), std::greater<>());
    std::sort(c.free_vertices.begin(), c.free_vertices.end(), std::greater<>());
    faces = std::move(next);
    candidates.clear();
  }
}

// Level 0's children follow the control mesh's renumbering: moved faces and
// vertices take their entries along, added ones start with none.
void renumber_control(EditableLevels& levels, const mesh::ControlMesh& control, const mesh::TopologyEdit& edit) {
  LevelChildren& top = levels.children[0];
  top.vertex_child.resize(std::max(edit.vertices_before, edit.vertices_after), -1);
  top.face_child.resize(std::max(edit.faces_before, edit.faces_after), -1);
  top.corner_offset.resize(top.face_child.size(), 0);
  top.corner_count.resize(top.face_child.size(), 0);
  std::vector<int32_t>& parents = levels.components[1].vertex_parent;
  // Every source is read before any target is written: the moves may permute.
  std::vector<int32_t> vertex_children;
  vertex_children.reserve(edit.moved_vertices.size());
  for (const auto& moved : edit.moved_vertices) vertex_children.push_back(top.vertex_child[static_cast<std::size_t>(moved.first)]);
  for (std::size_t i = 0; i < edit.moved_vertices.size(); ++i) {
    const int32_t after = edit.moved_vertices[i].second, child = vertex_children[i];
    top.vertex_child[static_cast<std::size_t>(after)] = child;
    if (child >= 0) parents[static_cast<std::size_t>(child)] = after;
  }
  struct FaceEntry {
    int32_t child;
    std::size_t offset;
    int32_t count;
  };
  std::vector<FaceEntry> faces;
  faces.reserve(edit.moved_faces.size());
  for (const auto& moved : edit.moved_faces) {
    const auto b = static_cast<std::size_t>(moved.first);
    faces.push_back({top.face_child[b], top.corner_offset[b], top.corner_count[b]});
  }
  for (std::size_t i = 0; i < edit.moved_faces.size(); ++i) {
    const auto a = static_cast<std::size_t>(edit.moved_faces[i].second);
    top.face_child[a] = faces[i].child;
    top.corner_offset[a] = faces[i].offset;
    top.corner_count[a] = faces[i].count;
  }
  for (int32_t v : edit.added_vertices) top.vertex_child[static_cast<std::size_t>(v)] = -1;
  for (int32_t f : edit.added_faces) {
    const auto s = static_cast<std::size_t>(f);
    const auto size = static_cast<int32_t>(control.face(f).size());
    top.face_child[s] = -1;
    top.corner_offset[s] = top.edge_child.size();
    top.corner_count[s] = size;
    top.edge_child.resize(top.edge_child.size() + static_cast<std::size_t>(size) + 1, -1);
    top.child_faces.resize(top.child_faces.size() + static_cast<std::size_t>(size) + 1, -1);
  }
  top.vertex_child.resize(edit.vertices_after);
  top.face_child.resize(edit.faces_after);
  top.corner_offset.resize(edit.faces_after);
  top.corner_count.resize(edit.faces_after);
}

}  // namespace

std::size_t update_refined_topology(EditableLevels& levels, std::vector<std::vector<double>>& positions,
                                    const mesh::ControlMesh& control, const SurfaceOptions& options,
                                    const ControlChange& change) {
  // No seed: only renumbered control components, or a whole piece removed.
  const Patch patch = change.seeds.empty() ? Patch{} : make_patch(control, options, change.seeds, levels.level());
  remove_descendants(levels, change.edit);
  renumber_control(levels, control, change.edit);
  if (change.seeds.empty()) return 0;
  PatchWalk walk(levels, &positions, options, true);
  std::size_t recomputed = 0;
  walk.run(patch, [&](int l, int32_t slot, const double* xyz) {
    std::copy_n(xyz, 3, positions[l].data() + 3 * static_cast<std::size_t>(slot));
    ++recomputed;
  });
  return recomputed;
}

RefinedUpdate plan_editable_update(const EditableLevels& levels, const mesh::ControlMesh& control,
                                   const SurfaceOptions& options, const std::vector<int32_t>& moved) {
  RefinedUpdate update;
  update.vertices.resize(static_cast<std::size_t>(levels.level()) + 1);
  update.positions.resize(static_cast<std::size_t>(levels.level()) + 1);
  if (moved.empty()) return update;
  const Patch patch = make_patch(control, options, moved, levels.level());
  // Nothing is made without `edits`, so the walk only reads the levels.
  PatchWalk walk(const_cast<EditableLevels&>(levels), nullptr, options, false);
  walk.run(patch, [&](int l, int32_t slot, const double* xyz) {
    update.vertices[static_cast<std::size_t>(l)].push_back(slot);
    auto& out = update.positions[static_cast<std::size_t>(l)];
    out.insert(out.end(), xyz, xyz + 3);
  });
  return update;
}

}  // namespace linea::subdiv
