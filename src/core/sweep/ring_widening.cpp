// A section wider than the directrix 1-ring: the influence area widened ring by ring (SPEC 2.7).
#include "core/sweep/ring_widening.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/sweep/feature_builder.h"
#include "core/sweep/newell_normal.h"

namespace linea::sweep {
namespace {

using curves::sub;
using subdiv::cross;
using subdiv::dot;

// The directrix vertices and the anchors beyond its open ends: they stay
// where they are or are replaced by section ends, never moved outward, and
// the outer rings of one side are not reached across them.
std::unordered_set<int32_t> directrix_vertices(const DirectrixSplit& split) {
  std::unordered_set<int32_t> out(split.path.begin(), split.path.end());
  for (int32_t anchor : {split.start_anchor, split.end_anchor})
    if (anchor >= 0) out.insert(anchor);
  return out;
}

// A face turned over (its normal against the one it had), or a quad twisted
// into a bow tie (two reflex corners; one is a concave quad, split later).
bool turns_or_twists(const std::vector<Vec3>& now, const Vec3& before) {
  if (dot(newell_normal(now), before) <= 0.0) return true;
  if (now.size() != 4) return false;
  int reflex = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3 in = sub(now[k], now[(k + 3) % 4]);
    const Vec3 out = sub(now[(k + 1) % 4], now[k]);
    if (dot(cross(in, out), before) < 0.0) ++reflex;
  }
  return reflex >= 2;
}

[[noreturn]] void refuse(int32_t face) {
  throw FeatureBuildError(DiagnosticCode::section_wider_than_ring, "section",
                          "the section is wider than any ring of the directrix holds: face " + std::to_string(face) +
                              " near the directrix would turn over even with the rings' vertices moved outward, "
                              "and no ring up to the surface's boundary, a crease or corner, or the " +
                              std::to_string(max_influence_rings) +
                              "-ring holds it (use a narrower section or a smaller scale)");
}

// How far beyond the section end the first chain vertex kept in place must
// lie, as a fraction of its edge along the chain: closer, the vertices moved
// between them would make faces too thin to refine well.
constexpr double room_to_spare = 0.125;

// Where a chain vertex goes: on the chain's edge from vertex `edge` to the
// next, a fraction `t` along it ({i, 0}: chain vertex i stays).
struct ChainPlace {
  int32_t edge = 0;
  double t = 0.0;
  bool operator<(const ChainPlace& o) const { return edge < o.edge || (edge == o.edge && t < o.t); }
};

// A 1-ring vertex next to a directrix vertex in a face of the ring (a loop
// neighbour of it), and the chain outward from it that moves when the
// section's ends pass it.
struct Spoke {
  std::vector<std::pair<int32_t, int32_t>> pulls;  // (directrix vertex, the end replacing it on this side)
  std::vector<int32_t> chain;     // the spoke, then outward ring by ring
  std::vector<ChainPlace> goes;   // where each chain vertex goes (the spoke's first)
  bool blocked = false;           // the ends pass it but its chain cannot move out of their way
};

// The vertex sets of the 1-ring, the 2-ring, ...: each the vertices of the
// faces round the previous one's vertices off the directrix.
class Rings {
 public:
  Rings(const mesh::ControlMesh& mesh, const std::unordered_set<int32_t>& directrix,
        std::unordered_set<int32_t> one_ring)
      : mesh_(mesh), directrix_(directrix), rings_{std::move(one_ring)} {}
  const std::unordered_set<int32_t>& ring(std::size_t k) {  // k = 1: the 1-ring
    while (rings_.size() < k) {
      std::unordered_set<int32_t> next = rings_.back();
      for (int32_t v : rings_.back())
        if (!directrix_.count(v))
          for (int32_t f : mesh_.vertex_faces(v))
            for (int32_t w : mesh_.face(f)) next.insert(w);
      rings_.push_back(std::move(next));
    }
    return rings_[k - 1];
  }

 private:
  const mesh::ControlMesh& mesh_;
  const std::unordered_set<int32_t>& directrix_;
  std::vector<std::unordered_set<int32_t>> rings_;
};

bool creased(const mesh::ControlMesh& mesh, int32_t v) {
  for (int32_t x : mesh.neighbours(v))
    if (mesh.edge_sharpness(v, x) > 0.0) return true;
  return false;
}

// A chain vertex that may move along the chain: not on the boundary, not a
// corner, and (beyond the spoke itself, whose creases move with it) on no crease.
bool may_move(const mesh::ControlMesh& mesh, const Spoke& spoke, std::size_t i) {
  const int32_t v = spoke.chain[i];
  return !mesh.is_boundary_vertex(v) && mesh.vertex_sharpness(v) == 0.0 && (i == 0 || !creased(mesh, v));
}

// Extends the chain by the last vertex's neighbour most aligned with `away`
// outside the ring the last vertex is in (ties: the lower index); false when
// there is none.
bool extend(const mesh::ControlMesh& mesh, Rings& rings, const std::unordered_set<int32_t>& directrix,
            const Vec3& away, std::vector<int32_t>& chain) {
  const int32_t last = chain.back();
  const std::unordered_set<int32_t>& inside = rings.ring(chain.size());
  const Vec3& p = mesh.position(last);
  double best = 0.0;
  int32_t outer = -1;
  for (int32_t x : mesh.neighbours(last)) {
    if (inside.count(x) || directrix.count(x)) continue;
    if (std::find(chain.begin(), chain.end(), x) != chain.end()) continue;
    const double along = dot(curves::normalized(sub(mesh.position(x), p)), away);
    if (along > best || (along == best && outer >= 0 && x < outer)) {
      best = along;
      outer = x;
    }
  }
  if (outer < 0) return false;
  chain.push_back(outer);
  return true;
}

}  // namespace

std::vector<int32_t> side_rings(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                                const std::vector<int32_t>& side, int rings) {
  const std::unordered_set<int32_t> directrix = directrix_vertices(split);
  std::vector<int32_t> out = side;
  std::unordered_set<int32_t> seen(side.begin(), side.end());
  std::size_t from = 0;
  for (int k = 1; k < rings; ++k) {
    const std::size_t to = out.size();
    for (std::size_t i = from; i < to; ++i)
      for (int32_t v : mesh.face(out[i]))
        if (!directrix.count(v))
          for (int32_t g : mesh.vertex_faces(v))
            if (seen.insert(g).second) out.push_back(g);
    from = to;
  }
  return out;
}

WidenedRing widen_rings(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                        const std::vector<ColumnEnds>& ends, const ReplacedFaces& ring,
                        const std::vector<Vec3>& added) {
  const auto base = static_cast<int32_t>(mesh.vertex_count());
  const std::unordered_set<int32_t> directrix = directrix_vertices(split);
  std::unordered_set<int32_t> ring_vertices;
  for (const auto& face : ring)
    for (int32_t v : mesh.face(face.first)) ring_vertices.insert(v);
  Rings rings(mesh, directrix, ring_vertices);

  // The spokes, and how far each must go for the ends that pass it.
  std::map<int32_t, Spoke> spokes;
  for (std::size_t i = 0; i < split.columns.size(); ++i) {
    const SplitVertex& column = split.columns[i];
    if (column.vertex < 0) continue;
    for (const auto& [side, end] : {std::pair{&column.left_faces, ends[i].left}, std::pair{&column.right_faces, ends[i].right}}) {
      for (int32_t f : *side) {
        const auto& loop = mesh.face(f);
        const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), column.vertex) - loop.begin());
        for (int32_t u : {loop[(k + loop.size() - 1) % loop.size()], loop[(k + 1) % loop.size()]}) {
          if (directrix.count(u)) continue;
          auto& pulls = spokes[u].pulls;
          if (std::find(pulls.begin(), pulls.end(), std::pair{column.vertex, end}) == pulls.end())
            pulls.emplace_back(column.vertex, end);
        }
      }
    }
  }
  for (auto& [u, spoke] : spokes) {
    const Vec3& p = mesh.position(u);
    Vec3 away{0, 0, 0};
    for (const auto& pull : spoke.pulls) away = curves::add(away, curves::normalized(sub(p, mesh.position(pull.first))));
    spoke.chain = {u};
    // A spoke on the boundary, at a corner, or with nowhere to go stays.
    if (!extend(mesh, rings, directrix, away, spoke.chain) || !may_move(mesh, spoke, 0)) continue;
    spoke.goes = {{0, 0.0}};
    // Along the spoke's own direction from each directrix vertex: the end at
    // D, the chain's vertices at W0 (the spoke), W1, ...; the first beyond D,
    // Wj, stays and the j before it go evenly between D and it, onto the
    // chain's edge into it (one vertex: to (D + W1) / 2).
    for (const auto& [v, end] : spoke.pulls) {
      const Vec3& at = mesh.position(v);
      const Vec3 axis = curves::normalized(sub(p, at));
      const double d = dot(sub(added[static_cast<std::size_t>(end - base)], at), axis);
      std::vector<double> w{dot(sub(p, at), axis)};
      std::size_t j = 1;
      bool found = false;
      for (; j < static_cast<std::size_t>(max_influence_rings); ++j) {
        if (j == spoke.chain.size() && !extend(mesh, rings, directrix, away, spoke.chain)) break;
        w.push_back(dot(sub(mesh.position(spoke.chain[j]), at), axis));
        if (w[j] <= w[j - 1] || mesh.is_boundary_vertex(spoke.chain[j])) break;  // turns back, or reaches the boundary
        if (w[j] - d >= room_to_spare * (w[j] - w[j - 1])) {
          found = true;
          break;
        }
        if (!may_move(mesh, spoke, j)) break;
      }
      if (!found) {
        spoke.blocked = true;  // the end passes every vertex its chain may move, up to the bound
        continue;
      }
      spoke.goes.resize(std::max(spoke.goes.size(), j), ChainPlace{});
      for (std::size_t i = 0; i < j; ++i) {
        const auto end_weight = static_cast<double>(j - i), kept_weight = static_cast<double>(i + 1);
        const double s = (end_weight * d + kept_weight * w[j]) / static_cast<double>(j + 1);
        const ChainPlace here{static_cast<int32_t>(j - 1), (s - w[j - 1]) / (w[j] - w[j - 1])};
        if (spoke.goes[i].edge < static_cast<int32_t>(i)) spoke.goes[i] = {static_cast<int32_t>(i), 0.0};
        spoke.goes[i] = std::max(spoke.goes[i], here);
      }
    }
  }
  std::map<int32_t, Vec3> moved;
  auto position = [&](int32_t v) -> const Vec3& {
    if (v >= base) return added[static_cast<std::size_t>(v - base)];
    const auto it = moved.find(v);
    return it == moved.end() ? mesh.position(v) : it->second;
  };
  auto bad = [&](int32_t f, const std::vector<int32_t>& loop) {
    std::vector<Vec3> now, before;
    for (int32_t v : loop) now.push_back(position(v));
    for (int32_t v : mesh.face(f)) before.push_back(mesh.position(v));
    return turns_or_twists(now, newell_normal(before));
  };
  // Move the spokes (with their chains) of every face that turns over or
  // twists, until none is left to move; the moved vertices' other faces join
  // the replaced ones.
  ReplacedFaces faces = ring;
  int32_t reach = 2;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int32_t> joining;
    for (const auto& [f, loop] : faces) {
      if (!bad(f, loop)) continue;
      for (int32_t v : mesh.face(f)) {
        const auto it = spokes.find(v);
        if (it == spokes.end() || moved.count(v)) continue;
        const Spoke& spoke = it->second;
        if (spoke.blocked) refuse(f);
        if (spoke.goes.empty() || !(ChainPlace{0, 0.0} < spoke.goes[0])) continue;
        for (std::size_t i = 0; i < spoke.goes.size(); ++i) {
          const ChainPlace& to = spoke.goes[i];
          if (!(ChainPlace{static_cast<int32_t>(i), 0.0} < to)) break;
          const auto e = static_cast<std::size_t>(to.edge);
          const Vec3 at = curves::lerp(mesh.position(spoke.chain[e]), mesh.position(spoke.chain[e + 1]), to.t);
          if (!moved.emplace(spoke.chain[i], at).second) refuse(f);  // two chains meet
          for (int32_t g : mesh.vertex_faces(spoke.chain[i])) joining.push_back(g);
          reach = std::max(reach, to.edge + 2);
        }
        changed = true;
      }
    }
    for (int32_t g : joining) faces.emplace(g, mesh.face(g));
  }
  for (const auto& [f, loop] : faces)
    if (bad(f, loop)) refuse(f);

  WidenedRing out;
  std::unordered_map<int32_t, int32_t> renamed;
  const auto first_new = base + static_cast<int32_t>(added.size());
  for (const auto& [v, p] : moved) {
    renamed.emplace(v, first_new + static_cast<int32_t>(out.moved.size()));
    out.moved.push_back(v);
    out.positions.push_back(p);
  }
  for (auto& [f, loop] : faces)
    for (int32_t& v : loop)
      if (const auto it = renamed.find(v); it != renamed.end()) v = it->second;
  out.faces = std::move(faces);
  out.rings = reach;
  return out;
}

}  // namespace linea::sweep
