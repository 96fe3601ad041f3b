// Recomputing only the refined vertices that depend on moved control vertices, with OpenSubdiv's own rules on a local patch.
#include "core/subdiv/refined_update.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/subdiv/osd_topology.h"

namespace linea::subdiv {
namespace {

using Far::Index;

bool valid(Index i) { return i >= 0; }

// The refined vertices whose value depends on a vertex of `affected` at the
// level below, for each level 1..L: the children of every face touching an
// affected vertex, of its edges and of its vertices.
std::vector<std::vector<int32_t>> affected_vertices(const Far::TopologyRefiner& refiner, std::vector<int32_t> moved) {
  const int top = refiner.GetMaxLevel();
  const bool loop = refiner.GetSchemeType() == OpenSubdiv::Sdc::SCHEME_LOOP;
  std::vector<std::vector<int32_t>> out(static_cast<std::size_t>(top) + 1);
  out[0] = std::move(moved);
  for (int l = 0; l < top; ++l) {
    out[l + 1] = next_affected(refiner.GetLevel(l), out[l], loop);
  }
  return out;
}

// Patch components mapped to the refinement of the whole mesh, one level at a time.
struct LevelMap {
  std::vector<Index> vertex, face;
};

Index matching_child_face(const Far::TopologyLevel& patch_child, Index patch_face, const Far::TopologyLevel& global_child,
                          Far::ConstIndexArray global_faces, const std::vector<Index>& vertex_map) {
  std::vector<Index> wanted;
  for (Index v : patch_child.GetFaceVertices(patch_face)) wanted.push_back(vertex_map[static_cast<std::size_t>(v)]);
  std::sort(wanted.begin(), wanted.end());
  for (Index g : global_faces) {
    Far::ConstIndexArray loop = global_child.GetFaceVertices(g);
    std::vector<Index> have(loop.begin(), loop.end());
    std::sort(have.begin(), have.end());
    if (have == wanted) return g;
  }
  return -1;
}

// The next level's map from this one's, through the child relations of both refiners.
LevelMap child_map(const Far::TopologyRefiner& patch, const Far::TopologyRefiner& global, int l, const LevelMap& map,
                   bool with_faces) {
  const Far::TopologyLevel& p = patch.GetLevel(l);
  const Far::TopologyLevel& g = global.GetLevel(l);
  LevelMap next;
  next.vertex.assign(static_cast<std::size_t>(patch.GetLevel(l + 1).GetNumVertices()), -1);
  const auto set = [&](Index patch_child, Index global_child) {
    if (valid(patch_child)) next.vertex[static_cast<std::size_t>(patch_child)] = global_child;
  };
  const bool loop = patch.GetSchemeType() == OpenSubdiv::Sdc::SCHEME_LOOP;  // no face-child vertices (nor their array)
  for (Index f = 0; f < p.GetNumFaces() && !loop; ++f) set(p.GetFaceChildVertex(f), g.GetFaceChildVertex(map.face[f]));
  for (Index e = 0; e < p.GetNumEdges(); ++e) {
    Far::ConstIndexArray ends = p.GetEdgeVertices(e);
    const Index global_edge = g.FindEdge(map.vertex[static_cast<std::size_t>(ends[0])], map.vertex[static_cast<std::size_t>(ends[1])]);
    if (valid(global_edge)) set(p.GetEdgeChildVertex(e), g.GetEdgeChildVertex(global_edge));
  }
  for (Index v = 0; v < p.GetNumVertices(); ++v) set(p.GetVertexChildVertex(v), g.GetVertexChildVertex(map.vertex[v]));
  if (!with_faces) return next;
  const Far::TopologyLevel& pc = patch.GetLevel(l + 1);
  const Far::TopologyLevel& gc = global.GetLevel(l + 1);
  next.face.assign(static_cast<std::size_t>(pc.GetNumFaces()), -1);
  for (Index f = 0; f < p.GetNumFaces(); ++f) {
    Far::ConstIndexArray global_children = g.GetFaceChildFaces(map.face[f]);
    for (Index child : p.GetFaceChildFaces(f))
      next.face[static_cast<std::size_t>(child)] = matching_child_face(pc, child, gc, global_children, next.vertex);
  }
  return next;
}

}  // namespace

std::vector<Far::Index> next_affected(const Far::TopologyLevel& level, const std::vector<Far::Index>& affected,
                                      bool loop) {
  using Far::Index;
  std::unordered_set<Index> faces, out;
  for (Index v : affected) {
    for (Index f : level.GetVertexFaces(v)) faces.insert(f);
    out.insert(level.GetVertexChildVertex(v));
  }
  for (Index f : faces) {
    if (!loop) out.insert(level.GetFaceChildVertex(f));  // Loop has no face-child vertices (nor their array)
    for (Index e : level.GetFaceEdges(f)) out.insert(level.GetEdgeChildVertex(e));
    for (Index w : level.GetFaceVertices(f)) out.insert(level.GetVertexChildVertex(w));
  }
  std::vector<Index> sorted(out.begin(), out.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}


// The faces within `rings` rings of `vertices` (a face is in the next ring
// when it shares a vertex with one in the last), in mesh order.
std::vector<int32_t> faces_around(const mesh::ControlMesh& control, const std::vector<int32_t>& vertices, int rings) {
  std::unordered_set<int32_t> faces, seen(vertices.begin(), vertices.end());
  std::vector<int32_t> frontier = vertices;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<int32_t> next;
    for (int32_t v : frontier)
      for (int32_t f : control.vertex_faces(v))
        if (faces.insert(f).second)
          for (int32_t w : control.face(f))
            if (seen.insert(w).second) next.push_back(w);
    frontier = std::move(next);
  }
  std::vector<int32_t> sorted(faces.begin(), faces.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::size_t RefinedUpdate::recomputed() const {
  std::size_t count = 0;
  if (whole) {
    for (const auto& level : positions) count += level.size() / 3;
  } else {
    for (const auto& level : vertices) count += level.size();
  }
  return count;
}

RefinedUpdate plan_refined_update(const RefinedLevels& levels, const mesh::ControlMesh& control,
                                  const SurfaceOptions& options, const std::vector<int32_t>& moved) {
  RefinedUpdate update;
  const Far::TopologyRefiner& global = levels.refiner();
  const int top = levels.level();
  update.vertices.resize(static_cast<std::size_t>(top) + 1);
  update.positions.resize(static_cast<std::size_t>(top) + 1);
  if (moved.empty()) return update;
  std::vector<double> base;
  const auto interpolate_all = [&] {
    update = RefinedUpdate{};
    update.whole = true;
    control.copy_positions(base);
    interpolate_positions(global, base, update.positions);
    return update;
  };
  // A local update walks the rings of every moved vertex; beyond a quarter of
  // the mesh, interpolating every level again (the topology stays) is cheaper.
  if (moved.size() > control.vertex_count() / 4) return interpolate_all();

  const std::vector<std::vector<int32_t>> affected = affected_vertices(global, moved);
  std::vector<int32_t> global_vertices;
  const std::vector<int32_t> faces = faces_around(control, moved, 3);
  const mesh::MeshData data = control.extract_faces(faces, global_vertices);
  std::unique_ptr<Far::TopologyRefiner> patch;
  try {
    patch = make_topology_refiner(data, options);
  } catch (const Error&) {
    return interpolate_all();  // OpenSubdiv refused the patch's topology: not expected of a piece of a valid mesh
  }
  patch->RefineUniform(Far::TopologyRefiner::UniformOptions(top));
  std::vector<std::vector<double>> patch_positions;
  interpolate_positions(*patch, data.positions, patch_positions);

  LevelMap map;
  map.vertex.assign(global_vertices.begin(), global_vertices.end());
  map.face.assign(faces.begin(), faces.end());
  for (int l = 0; l < top; ++l) {
    map = child_map(*patch, global, l, map, l + 1 < top);
    std::unordered_map<Index, Index> local;
    for (std::size_t p = 0; p < map.vertex.size(); ++p)
      if (valid(map.vertex[p])) local.emplace(map.vertex[p], static_cast<Index>(p));
    const auto level = static_cast<std::size_t>(l + 1);
    for (int32_t v : affected[level]) {
      const auto it = local.find(v);
      if (it == local.end()) return interpolate_all();  // not expected: the patch holds every affected vertex
      update.vertices[level].push_back(v);
      const double* value = patch_positions[level].data() + 3 * static_cast<std::size_t>(it->second);
      update.positions[level].insert(update.positions[level].end(), value, value + 3);
    }
  }
  return update;
}

void apply_refined_update(RefinedLevels& levels, RefinedUpdate& update) noexcept {
  for (int l = 1; l <= levels.level(); ++l) {
    std::vector<double>& positions = levels.positions(l);
    const auto level = static_cast<std::size_t>(l);
    if (update.whole) {
      positions.swap(update.positions[level]);
      continue;
    }
    for (std::size_t k = 0; k < update.vertices[level].size(); ++k)
      std::copy_n(update.positions[level].data() + 3 * k, 3,
                  positions.data() + 3 * static_cast<std::size_t>(update.vertices[level][k]));
  }
}

}  // namespace linea::subdiv
