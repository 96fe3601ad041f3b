// A section wider than the directrix 1-ring: the influence area widened to the 2-ring (SPEC 2.7).
#include "core/sweep/ring_widening.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/sweep/feature_builder.h"

namespace linea::sweep {
namespace {

using curves::sub;
using subdiv::cross;
using subdiv::dot;

// The directrix vertices and the anchors beyond its open ends: they stay
// where they are or are replaced by section ends, never moved outward, and
// the 2-ring of one side is not reached across them.
std::unordered_set<int32_t> directrix_vertices(const DirectrixSplit& split) {
  std::unordered_set<int32_t> out(split.path.begin(), split.path.end());
  for (int32_t anchor : {split.start_anchor, split.end_anchor})
    if (anchor >= 0) out.insert(anchor);
  return out;
}

Vec3 newell_normal(const std::vector<Vec3>& loop) {
  Vec3 n{0, 0, 0};
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec3& a = loop[k];
    const Vec3& b = loop[(k + 1) % loop.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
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
                          "the section is wider than the directrix's 2-ring: face " + std::to_string(face) +
                              " near the directrix would turn over even with the 1-ring's outer vertices moved "
                              "out towards the 2-ring's (use a narrower section or a smaller scale)");
}

// A 1-ring vertex next to a directrix vertex in a face of the ring (a loop
// neighbour of it): where it goes when the section's ends pass it.
struct Spoke {
  std::vector<std::pair<int32_t, int32_t>> pulls;  // (directrix vertex, the end replacing it on this side)
  int32_t outer = -1;      // the 2-ring vertex beyond it, along which it moves
  double t = 0.0;          // how far along its edge to `outer` it goes (0: it stays)
  bool movable = true;     // a boundary or corner vertex, or one with nowhere to go, stays
};

}  // namespace

std::vector<int32_t> side_two_ring(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                                   const std::vector<int32_t>& side) {
  const std::unordered_set<int32_t> directrix = directrix_vertices(split);
  std::vector<int32_t> out = side;
  std::unordered_set<int32_t> seen(side.begin(), side.end());
  for (int32_t f : side)
    for (int32_t v : mesh.face(f))
      if (!directrix.count(v))
        for (int32_t g : mesh.vertex_faces(v))
          if (seen.insert(g).second) out.push_back(g);
  return out;
}

WidenedRing widen_to_two_ring(const mesh::ControlMesh& mesh, const DirectrixSplit& split,
                              const std::vector<ColumnEnds>& ends, const ReplacedFaces& ring,
                              const std::vector<Vec3>& added) {
  const auto base = static_cast<int32_t>(mesh.vertex_count());
  const std::unordered_set<int32_t> directrix = directrix_vertices(split);
  std::unordered_set<int32_t> ring_vertices;
  for (const auto& face : ring)
    for (int32_t v : mesh.face(face.first)) ring_vertices.insert(v);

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
    double best = 0.0;
    for (int32_t x : mesh.neighbours(u)) {
      if (ring_vertices.count(x)) continue;
      const double along = dot(curves::normalized(sub(mesh.position(x), p)), away);
      if (along > best || (along == best && spoke.outer >= 0 && x < spoke.outer)) {
        best = along;
        spoke.outer = x;
      }
    }
    spoke.movable = spoke.outer >= 0 && !mesh.is_boundary_vertex(u) && mesh.vertex_sharpness(u) == 0.0;
    if (!spoke.movable) continue;
    // Along the spoke's own direction from each directrix vertex: the end at
    // D, the spoke at A, the outer vertex at W; the spoke goes to (D + W) / 2.
    for (const auto& [v, end] : spoke.pulls) {
      const Vec3& at = mesh.position(v);
      const Vec3 axis = curves::normalized(sub(p, at));
      const double a = dot(sub(p, at), axis);
      const double w = dot(sub(mesh.position(spoke.outer), at), axis);
      const double d = dot(sub(added[static_cast<std::size_t>(end - base)], at), axis);
      if (w <= a || d >= w) {
        spoke.t = 1.0;  // no room beyond it, or the end passes even the outer vertex
        continue;
      }
      spoke.t = std::max(spoke.t, (0.5 * (d + w) - a) / (w - a));
    }
    if (spoke.t >= 1.0) spoke.movable = false;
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
  // Move the spokes of every face that turns over or twists, until none is
  // left to move; the moved spokes' other faces join the replaced ones.
  ReplacedFaces faces = ring;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int32_t> joining;
    for (const auto& [f, loop] : faces) {
      if (!bad(f, loop)) continue;
      for (int32_t v : mesh.face(f)) {
        const auto it = spokes.find(v);
        if (it == spokes.end() || moved.count(v) || it->second.t <= 0.0) continue;
        if (!it->second.movable) refuse(f);
        moved.emplace(v, curves::lerp(mesh.position(v), mesh.position(it->second.outer), it->second.t));
        for (int32_t g : mesh.vertex_faces(v)) joining.push_back(g);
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
  return out;
}

}  // namespace linea::sweep
