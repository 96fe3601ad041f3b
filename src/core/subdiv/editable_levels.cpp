// Linea's own copy of refined levels: built from an OpenSubdiv refinement, read in public (dense) indices.
#include "core/subdiv/editable_levels.h"

#include <opensubdiv/sdc/crease.h>

#include <algorithm>
#include <unordered_set>

#include "core/error.h"

namespace linea::subdiv {
namespace {

using Far::Index;

// Corners the edge-and-corner rule made sharp are not reported (as Surface::level_corners).
bool rule_corner(const Far::TopologyLevel& level, Index v, bool corner_rule) {
  return corner_rule && level.IsVertexCorner(v) && level.IsVertexInfSharp(v);
}

void add_crease(LevelComponents& c, int32_t a, int32_t b, float sharpness) {
  if (sharpness > 0.0f) c.creases[mesh::undirected_edge_key(a, b)] = sharpness;
}

}  // namespace

EditableLevels::EditableLevels(const Far::TopologyRefiner& refiner, const SurfaceOptions& options)
    : loop_scheme(options.scheme == mesh::Scheme::loop) {
  const int top = refiner.GetMaxLevel();
  const bool corner_rule = options.boundary == mesh::BoundaryInterpolation::edge_and_corner;
  const OpenSubdiv::Sdc::Crease crease(refiner.GetSchemeOptions());
  components.resize(static_cast<std::size_t>(top) + 1);
  children.resize(static_cast<std::size_t>(top));
  for (int l = 0; l < top; ++l) {
    const Far::TopologyLevel& parent = refiner.GetLevel(l);
    LevelChildren& ch = children[l];
    const int nv = parent.GetNumVertices(), nf = parent.GetNumFaces();
    ch.vertex_child.resize(static_cast<std::size_t>(nv));
    for (Index v = 0; v < nv; ++v) ch.vertex_child[v] = parent.GetVertexChildVertex(v);
    ch.face_child.resize(static_cast<std::size_t>(nf));
    if (l == 0) {
      ch.corner_offset.resize(static_cast<std::size_t>(nf));
      ch.corner_count.resize(static_cast<std::size_t>(nf));
      std::size_t offset = 0;
      for (Index f = 0; f < nf; ++f) {
        ch.corner_offset[f] = offset;
        ch.corner_count[f] = parent.GetFaceVertices(f).size();
        offset += static_cast<std::size_t>(ch.corner_count[f]) + 1;  // room for Loop's fourth child face
      }
      ch.edge_child.assign(offset, -1);
      ch.child_faces.assign(offset, -1);
    } else {
      ch.edge_child.assign(static_cast<std::size_t>(nf) * static_cast<std::size_t>(components[l].face_size), -1);
      ch.child_faces.assign(static_cast<std::size_t>(nf) * static_cast<std::size_t>(refined_children()), -1);
    }
    for (Index f = 0; f < nf; ++f) {
      ch.face_child[f] = loop_scheme ? -1 : parent.GetFaceChildVertex(f);  // Loop has none (nor the array)
      const Far::ConstIndexArray edges = parent.GetFaceEdges(f);
      for (int k = 0; k < edges.size(); ++k) ch.edge_child[edge_child_index(l, f, k)] = parent.GetEdgeChildVertex(edges[k]);
      const Far::ConstIndexArray kids = parent.GetFaceChildFaces(f);
      for (int k = 0; k < kids.size(); ++k) ch.child_faces[child_face_index(l, f, k)] = kids[k];
    }
    // The next level's components.
    const Far::TopologyLevel& level = refiner.GetLevel(l + 1);
    LevelComponents& c = components[l + 1];
    c.face_size = loop_scheme ? 3 : 4;
    const int cv = level.GetNumVertices(), cf = level.GetNumFaces();
    c.face_vertices.resize(static_cast<std::size_t>(cf) * static_cast<std::size_t>(c.face_size));
    c.face_live.assign(static_cast<std::size_t>(cf), 1);
    c.face_hole.assign(static_cast<std::size_t>(cf), 0);
    c.vertex_faces.assign(static_cast<std::size_t>(cv), 0);
    c.vertex_live.assign(static_cast<std::size_t>(cv), 1);
    c.vertex_parent.assign(static_cast<std::size_t>(cv), -1);
    c.live_faces = static_cast<std::size_t>(cf);
    c.live_vertices = static_cast<std::size_t>(cv);
    for (Index f = 0; f < cf; ++f) {
      const Far::ConstIndexArray loop = level.GetFaceVertices(f);
      for (int k = 0; k < loop.size(); ++k) {
        c.face_vertices[static_cast<std::size_t>(f) * c.face_size + k] = loop[k];
        ++c.vertex_faces[loop[k]];
      }
      if (level.IsFaceHole(f)) {
        c.face_hole[f] = 1;
        ++c.live_holes;
      }
    }
    for (Index v = 0; v < nv; ++v) c.vertex_parent[ch.vertex_child[v]] = v;
    if (l + 1 < top) {
      // Refined with its edges: sharpness read as Surface reads it.
      for (Index e = 0; e < level.GetNumEdges(); ++e) {
        if (level.IsEdgeBoundary(e)) continue;
        const Far::ConstIndexArray ends = level.GetEdgeVertices(e);
        add_crease(c, ends[0], ends[1], level.GetEdgeSharpness(e));
      }
      for (Index v = 0; v < cv; ++v)
        if (!rule_corner(level, v, corner_rule) && level.GetVertexSharpness(v) > 0.0f)
          c.corners[v] = level.GetVertexSharpness(v);
    } else {
      // The last level has no edges (OpenSubdiv's default): its sharpness is
      // the level above's decayed by OpenSubdiv's uniform rule, on the two
      // halves of each edge and on the vertex children.
      for (Index e = 0; e < parent.GetNumEdges(); ++e) {
        if (parent.IsEdgeBoundary(e) || parent.GetEdgeSharpness(e) <= 0.0f) continue;
        const float s = crease.SubdivideUniformSharpness(parent.GetEdgeSharpness(e));
        const Far::ConstIndexArray ends = parent.GetEdgeVertices(e);
        const Index middle = parent.GetEdgeChildVertex(e);
        add_crease(c, ch.vertex_child[ends[0]], middle, s);
        add_crease(c, middle, ch.vertex_child[ends[1]], s);
      }
      for (Index v = 0; v < nv; ++v) {
        if (rule_corner(parent, v, corner_rule) || parent.GetVertexSharpness(v) <= 0.0f) continue;
        const float s = crease.SubdivideVertexSharpness(parent.GetVertexSharpness(v));
        if (s > 0.0f) c.corners[ch.vertex_child[v]] = s;
      }
    }
  }
}

std::size_t EditableLevels::edge_child_index(int l, int32_t face, int32_t corner) const {
  if (l == 0) return children[0].corner_offset[static_cast<std::size_t>(face)] + static_cast<std::size_t>(corner);
  return static_cast<std::size_t>(face) * static_cast<std::size_t>(components[l].face_size) + static_cast<std::size_t>(corner);
}

std::size_t EditableLevels::child_face_index(int l, int32_t face, int32_t k) const {
  if (l == 0) return children[0].corner_offset[static_cast<std::size_t>(face)] + static_cast<std::size_t>(k);
  return static_cast<std::size_t>(face) * static_cast<std::size_t>(refined_children()) + static_cast<std::size_t>(k);
}

std::vector<int32_t> EditableLevels::dense_vertices(int l) const {
  const LevelComponents& c = components[l];
  std::vector<int32_t> dense;
  if (c.free_vertices.empty()) return dense;
  dense.assign(c.vertex_live.size(), -1);
  int32_t next = 0;
  for (std::size_t v = 0; v < dense.size(); ++v)
    if (c.vertex_live[v]) dense[v] = next++;
  return dense;
}

std::vector<int32_t> EditableLevels::vertex_slots(int l) const {
  const LevelComponents& c = components[l];
  std::vector<int32_t> slots;
  if (c.free_vertices.empty()) return slots;
  slots.reserve(c.live_vertices);
  for (std::size_t v = 0; v < c.vertex_live.size(); ++v)
    if (c.vertex_live[v]) slots.push_back(static_cast<int32_t>(v));
  return slots;
}

void EditableLevels::positions(int l, const std::vector<double>& slots, double* out) const {
  const LevelComponents& c = components[l];
  if (c.free_vertices.empty()) {
    std::copy(slots.begin(), slots.end(), out);
    return;
  }
  for (std::size_t v = 0; v < c.vertex_live.size(); ++v)
    if (c.vertex_live[v]) out = std::copy_n(slots.data() + 3 * v, 3, out);
}

void EditableLevels::faces(int l, int32_t* sizes, int32_t* vertices, std::vector<int32_t>* holes) const {
  const LevelComponents& c = components[l];
  const std::vector<int32_t> dense = dense_vertices(l);
  const auto n = static_cast<std::size_t>(c.face_size);
  int32_t written = 0;
  for (std::size_t f = 0; f < c.face_live.size(); ++f) {
    if (!c.face_live[f] || (c.face_hole[f] && !holes)) continue;
    if (c.face_hole[f]) holes->push_back(written);
    ++written;
    *sizes++ = c.face_size;
    for (std::size_t k = 0; k < n; ++k) {
      const int32_t v = c.face_vertices[n * f + k];
      *vertices++ = dense.empty() ? v : dense[static_cast<std::size_t>(v)];
    }
  }
}

// Each crease edge lies between two faces and runs a -> b with a < b in one of them.
void EditableLevels::creases(int l, std::vector<mesh::CreaseEdge>& out) const {
  out.clear();
  const LevelComponents& c = components[l];
  if (c.creases.empty()) return;
  const std::vector<int32_t> dense = dense_vertices(l);
  const auto n = static_cast<std::size_t>(c.face_size);
  for (std::size_t f = 0; f < c.face_live.size(); ++f) {
    if (!c.face_live[f]) continue;
    for (std::size_t k = 0; k < n; ++k) {
      const int32_t a = c.face_vertices[n * f + k], b = c.face_vertices[n * f + (k + 1) % n];
      if (a > b) continue;
      const auto it = c.creases.find(mesh::undirected_edge_key(a, b));
      if (it == c.creases.end()) continue;
      const auto pa = dense.empty() ? a : dense[static_cast<std::size_t>(a)];
      const auto pb = dense.empty() ? b : dense[static_cast<std::size_t>(b)];
      out.push_back({pa, pb, static_cast<double>(it->second)});
    }
  }
}

void EditableLevels::corners(int l, std::vector<mesh::CornerVertex>& out) const {
  out.clear();
  const LevelComponents& c = components[l];
  const std::vector<int32_t> dense = dense_vertices(l);
  for (const auto& [v, s] : c.corners)
    if (c.vertex_live[static_cast<std::size_t>(v)])
      out.push_back({dense.empty() ? v : dense[static_cast<std::size_t>(v)], static_cast<double>(s)});
  std::sort(out.begin(), out.end(), [](const mesh::CornerVertex& a, const mesh::CornerVertex& b) { return a.vertex < b.vertex; });
}

int32_t EditableLevels::edge_child_of(int l, const mesh::ControlMesh& control, int32_t a, int32_t b) const {
  if (l == 0) {
    const mesh::EdgeFaces faces = control.edge_faces(a, b);
    for (int i = 0; i < faces.count; ++i) {
      const std::vector<int32_t>& loop = control.face(faces.faces[i]);
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const int32_t p = loop[k], q = loop[(k + 1) % loop.size()];
        if ((p == a && q == b) || (p == b && q == a))
          return children[0].edge_child[edge_child_index(0, faces.faces[i], static_cast<int32_t>(k))];
      }
    }
    return -1;
  }
  const LevelComponents& c = components[l];
  const auto n = static_cast<std::size_t>(c.face_size);
  for (std::size_t f = 0; f < c.face_live.size(); ++f) {
    if (!c.face_live[f]) continue;
    for (std::size_t k = 0; k < n; ++k) {
      const int32_t p = c.face_vertices[n * f + k], q = c.face_vertices[n * f + (k + 1) % n];
      if ((p == a && q == b) || (p == b && q == a))
        return children[l].edge_child[edge_child_index(l, static_cast<int32_t>(f), static_cast<int32_t>(k))];
    }
  }
  return -1;
}

namespace {

// The children of many edges of refined level l in one pass over its faces.
std::unordered_map<uint64_t, int32_t> edge_children(const EditableLevels& levels, int l,
                                                    const std::unordered_set<uint64_t>& wanted) {
  std::unordered_map<uint64_t, int32_t> out;
  const LevelComponents& c = levels.components[l];
  const auto n = static_cast<std::size_t>(c.face_size);
  for (std::size_t f = 0; f < c.face_live.size() && out.size() < wanted.size(); ++f) {
    if (!c.face_live[f]) continue;
    for (std::size_t k = 0; k < n; ++k) {
      const uint64_t key = mesh::undirected_edge_key(c.face_vertices[n * f + k], c.face_vertices[n * f + (k + 1) % n]);
      if (wanted.count(key))
        out.emplace(key, levels.children[l].edge_child[levels.edge_child_index(l, static_cast<int32_t>(f), static_cast<int32_t>(k))]);
    }
  }
  return out;
}

// The child of edge a-b of level l, through a pass over that level's faces for every pair of the path.
int32_t find_child(const EditableLevels& levels, const mesh::ControlMesh& control, int l,
                   const std::unordered_map<uint64_t, int32_t>& known, int32_t a, int32_t b) {
  if (l == 0) return levels.edge_child_of(0, control, a, b);
  const auto it = known.find(mesh::undirected_edge_key(a, b));
  return it == known.end() ? -1 : it->second;
}

std::unordered_map<uint64_t, int32_t> path_edge_children(const EditableLevels& levels, int l,
                                                         const std::vector<int32_t>& path, std::size_t steps) {
  if (l == 0) return {};
  std::unordered_set<uint64_t> wanted;
  for (std::size_t i = 0; i < steps; ++i) wanted.insert(mesh::undirected_edge_key(path[i], path[(i + 1) % path.size()]));
  return edge_children(levels, l, wanted);
}

}  // namespace

std::vector<int32_t> editable_level_path(const EditableLevels& levels, const mesh::ControlMesh& control, int level,
                                         std::vector<int32_t> path, bool closed) {
  for (int parent = 0; parent < level && !path.empty(); ++parent) {
    const std::size_t steps = closed ? path.size() : path.size() - 1;
    const auto known = path_edge_children(levels, parent, path, steps);
    std::vector<int32_t> child;
    child.reserve(2 * path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      child.push_back(levels.children[parent].vertex_child[static_cast<std::size_t>(path[i])]);
      if (i >= steps) continue;
      const int32_t middle = find_child(levels, control, parent, known, path[i], path[(i + 1) % path.size()]);
      if (middle < 0) throw Error(Status::internal_error, "path: a refined step of the path is not an edge");
      child.push_back(middle);
    }
    path = std::move(child);
  }
  const std::vector<int32_t> dense = levels.dense_vertices(level);
  if (!dense.empty())
    for (int32_t& v : path) v = dense[static_cast<std::size_t>(v)];
  return path;
}

std::optional<std::vector<int32_t>> editable_parent_level_path(const EditableLevels& levels,
                                                               const mesh::ControlMesh& control, int level,
                                                               const std::vector<int32_t>& path, bool closed) {
  const std::size_t n = path.size();
  if (closed ? (n < 6 || n % 2 != 0) : (n < 3 || n % 2 == 0)) return std::nullopt;
  const LevelComponents& c = levels.components[level];
  const std::vector<int32_t> slots = levels.vertex_slots(level);
  std::vector<int32_t> slot_path(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (path[i] < 0 || static_cast<std::size_t>(path[i]) >= c.live_vertices) return std::nullopt;
    slot_path[i] = slots.empty() ? path[i] : slots[static_cast<std::size_t>(path[i])];
  }
  const std::vector<int32_t> parent_dense = level - 1 == 0 ? std::vector<int32_t>{} : levels.dense_vertices(level - 1);
  for (std::size_t phase = 0; phase < (closed ? 2u : 1u); ++phase) {
    std::vector<int32_t> coarse;
    bool runs_along_edges = true;
    for (std::size_t i = phase; i < n + phase && runs_along_edges; i += 2) {
      const int32_t parent = c.vertex_parent[static_cast<std::size_t>(slot_path[i % n])];
      if (parent < 0) runs_along_edges = false;
      else coarse.push_back(parent);
    }
    if (!runs_along_edges) continue;
    const std::size_t steps = closed ? coarse.size() : coarse.size() - 1;
    const auto known = path_edge_children(levels, level - 1, coarse, steps);
    for (std::size_t j = 0; runs_along_edges && j < steps; ++j) {
      const int32_t middle = find_child(levels, control, level - 1, known, coarse[j], coarse[(j + 1) % coarse.size()]);
      runs_along_edges = middle >= 0 && middle == slot_path[(phase + 2 * j + 1) % n];
    }
    if (!runs_along_edges) continue;
    if (!parent_dense.empty())
      for (int32_t& v : coarse) v = parent_dense[static_cast<std::size_t>(v)];
    return coarse;
  }
  return std::nullopt;
}

}  // namespace linea::subdiv
