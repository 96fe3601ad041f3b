// Light-line scalar fields (isophotes, highlight and reflection lines, silhouettes) and their level sets.
#include "core/analysis/light_lines.h"

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/analysis/mesh_checks.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::analysis {

using curves::add_scaled;
using curves::cross;
using curves::dot;
using curves::lerp;
using curves::norm;
using curves::normalized;
using curves::scale;
using curves::sub;

double isophote_value(const Vec3& normal, const Vec3& light_direction) {
  return dot(normal, normalized(light_direction));
}

double silhouette_value(const Vec3& normal, const Vec3& view_direction) {
  return dot(normal, normalized(view_direction));
}

double highlight_value(const Vec3& position, const Vec3& normal, const LightLine& line) {
  return dot(cross(normalized(line.direction), normal), sub(line.point, position));
}

double reflection_value(const Vec3& position, const Vec3& normal, const LightLine& line,
                        const Vec3& eye) {
  const Vec3 in = normalized(sub(position, eye));
  const Vec3 reflected = add_scaled(in, normal, -2.0 * dot(in, normal));
  const Vec3 b = normalized(line.direction);
  const Vec3 aq = sub(line.point, position);
  const Vec3 c = cross(reflected, b);
  const double c_norm = norm(c);
  if (c_norm < 1e-12) return norm(cross(aq, b));  // parallel lines
  return dot(c, aq) / c_norm;
}

namespace {

// A crossing point is identified by the (ordered) pair of nodes of its edge;
// nodes are mesh vertices or, past the vertex count, face centroids.
using EdgeKey = std::pair<int64_t, int64_t>;

EdgeKey edge_key(int64_t a, int64_t b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

struct Node {
  int64_t id;
  Vec3 position;
  double value;
};

struct Segment {
  EdgeKey ends[2];
  Vec3 points[2];
};

void march_triangle(const Node (&t)[3], double level, std::vector<Segment>& out) {
  Segment s;
  int found = 0;
  for (int i = 0; i < 3; ++i) {
    const Node& a = t[i];
    const Node& b = t[(i + 1) % 3];
    const bool a_above = a.value >= level;
    const bool b_above = b.value >= level;
    if (a_above == b_above) continue;
    const double w = (level - a.value) / (b.value - a.value);
    if (found < 2) {
      s.ends[found] = edge_key(a.id, b.id);
      s.points[found] = lerp(a.position, b.position, w);
    }
    ++found;
  }
  if (found == 2) out.push_back(s);
}

}  // namespace

std::vector<LevelPolyline> level_set(const mesh::MeshData& mesh, const std::vector<double>& field,
                                     double level) {
  check_polygon_mesh(mesh, "mesh");
  check_vertex_field(field, mesh.vertex_count(), "field");
  if (!std::isfinite(level)) throw Error(Status::invalid_argument, "level: is not finite");
  const auto vertex = [&](int32_t v) {
    const auto i = static_cast<std::size_t>(v);
    return Node{v, {mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]},
                field[i]};
  };
  std::vector<Segment> segments;
  std::size_t offset = 0;
  const auto vertex_total = static_cast<int64_t>(mesh.vertex_count());
  for (std::size_t face = 0; face < mesh.face_sizes.size(); ++face) {
    const auto size = static_cast<std::size_t>(mesh.face_sizes[face]);
    const int32_t* loop = mesh.face_vertices.data() + offset;
    offset += size;
    if (size == 3) {
      const Node t[3] = {vertex(loop[0]), vertex(loop[1]), vertex(loop[2])};
      march_triangle(t, level, segments);
      continue;
    }
    Node centre{vertex_total + static_cast<int64_t>(face), {0.0, 0.0, 0.0}, 0.0};
    for (std::size_t k = 0; k < size; ++k) {
      const Node n = vertex(loop[k]);
      centre.position = add_scaled(centre.position, n.position, 1.0 / static_cast<double>(size));
      centre.value += n.value / static_cast<double>(size);
    }
    for (std::size_t k = 0; k < size; ++k) {
      const Node t[3] = {vertex(loop[k]), vertex(loop[(k + 1) % size]), centre};
      march_triangle(t, level, segments);
    }
  }

  // Chain segments through shared crossing points (at most two per edge on a manifold).
  std::map<EdgeKey, std::vector<std::size_t>> at_key;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    at_key[segments[i].ends[0]].push_back(i);
    at_key[segments[i].ends[1]].push_back(i);
  }
  std::vector<bool> used(segments.size(), false);
  // A level through a mesh node gives zero-length segments: their repeated points are dropped.
  const auto append = [](std::vector<Vec3>& points, const Vec3& p) {
    if (points.empty() || points.back() != p) points.push_back(p);
  };
  // Walks from `key` along unused segments, appending points.
  const auto walk = [&](EdgeKey key, std::vector<Vec3>& points) {
    for (;;) {
      std::size_t next = segments.size();
      for (std::size_t candidate : at_key[key]) {
        if (!used[candidate]) {
          next = candidate;
          break;
        }
      }
      if (next == segments.size()) return key;
      used[next] = true;
      const int far = segments[next].ends[0] == key ? 1 : 0;
      append(points, segments[next].points[far]);
      key = segments[next].ends[far];
    }
  };
  std::vector<LevelPolyline> lines;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    LevelPolyline line;
    std::vector<Vec3> forward{segments[i].points[0]};
    append(forward, segments[i].points[1]);
    const EdgeKey end = walk(segments[i].ends[1], forward);
    if (end == segments[i].ends[0]) {
      if (forward.size() > 1 && forward.back() == forward.front()) forward.pop_back();  // closed
      line.closed = true;
      line.points = std::move(forward);
    } else {
      std::vector<Vec3> backward;
      walk(segments[i].ends[0], backward);
      line.points.assign(backward.rbegin(), backward.rend());
      for (const Vec3& p : forward) append(line.points, p);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace linea::analysis
