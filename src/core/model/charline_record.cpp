// Recording what a character-line solve read, and checking that its result still holds on a changed mesh.
#include "core/model/charline_record.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "core/error.h"
#include "core/subdiv_charline/limit_stencils.h"
#include "core/subdiv_charline/subdiv_plan.h"

namespace linea::model {
namespace {

using subdiv_charline::FacePoint;
using subdiv_charline::LimitStencil;
using subdiv_charline::LimitStencils;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The faces of every vertex, and the start of each face's loop.
struct Adjacency {
  std::vector<std::size_t> offset;            // per face, into face_vertices
  std::vector<std::vector<int32_t>> faces_of;  // per vertex
  Adjacency(const mesh::MeshData& data) : offset(data.face_count() + 1, 0), faces_of(data.vertex_count()) {
    for (std::size_t f = 0; f < data.face_count(); ++f) {
      offset[f + 1] = offset[f] + static_cast<std::size_t>(data.face_sizes[f]);
      for (std::size_t k = offset[f]; k < offset[f + 1]; ++k)
        faces_of[static_cast<std::size_t>(data.face_vertices[k])].push_back(static_cast<int32_t>(f));
    }
  }
};

// Calls `visit` with every vertex of every face that shares a vertex with
// face `f`: the control points its limit patch can read (OpenSubdiv's
// support of a face lies in this ring).
template <typename Visit>
void for_patch_vertices(const mesh::MeshData& data, const Adjacency& adjacency, std::size_t f, Visit visit) {
  for (std::size_t k = adjacency.offset[f]; k < adjacency.offset[f + 1]; ++k) {
    for (int32_t g : adjacency.faces_of[static_cast<std::size_t>(data.face_vertices[k])]) {
      const std::size_t gg = static_cast<std::size_t>(g);
      for (std::size_t m = adjacency.offset[gg]; m < adjacency.offset[gg + 1]; ++m) visit(data.face_vertices[m]);
    }
  }
}

std::vector<std::tuple<int32_t, int32_t, double>> edge_creases(const mesh::MeshData& data) {
  std::vector<std::tuple<int32_t, int32_t, double>> out;
  for (const mesh::CreaseEdge& c : data.creases) out.emplace_back(std::min(c.v0, c.v1), std::max(c.v0, c.v1), c.sharpness);
  std::sort(out.begin(), out.end());
  return out;
}

// The vertices whose position, faces, creases or holes differ between the
// two meshes (index by index; a vertex only one of them has is dirty).
std::vector<char> dirty_vertices(const mesh::MeshData& a, const mesh::MeshData& b, bool& any) {
  const std::size_t na = a.vertex_count(), nb = b.vertex_count();
  std::vector<char> dirty(std::max(na, nb), 0);
  for (std::size_t v = 0; v < std::max(na, nb); ++v) {
    if (v >= na || v >= nb) {
      dirty[v] = 1;
      continue;
    }
    for (std::size_t c = 0; c < 3; ++c)
      if (!same_bits(a.positions[3 * v + c], b.positions[3 * v + c])) dirty[v] = 1;
  }
  const auto mark_face = [&dirty](const mesh::MeshData& data, const Adjacency& adjacency, std::size_t f) {
    for (std::size_t k = adjacency.offset[f]; k < adjacency.offset[f + 1]; ++k)
      dirty[static_cast<std::size_t>(data.face_vertices[k])] = 1;
  };
  const Adjacency adj_a(a), adj_b(b);
  const std::size_t fa = a.face_count(), fb = b.face_count();
  for (std::size_t f = 0; f < std::max(fa, fb); ++f) {
    bool same = f < fa && f < fb && a.face_sizes[f] == b.face_sizes[f];
    if (same)
      same = std::equal(a.face_vertices.begin() + static_cast<std::ptrdiff_t>(adj_a.offset[f]),
                        a.face_vertices.begin() + static_cast<std::ptrdiff_t>(adj_a.offset[f + 1]),
                        b.face_vertices.begin() + static_cast<std::ptrdiff_t>(adj_b.offset[f]));
    if (same) continue;
    if (f < fa) mark_face(a, adj_a, f);
    if (f < fb) mark_face(b, adj_b, f);
  }
  std::vector<int32_t> holes_a = a.holes, holes_b = b.holes, changed;
  std::sort(holes_a.begin(), holes_a.end());
  std::sort(holes_b.begin(), holes_b.end());
  std::set_symmetric_difference(holes_a.begin(), holes_a.end(), holes_b.begin(), holes_b.end(),
                                std::back_inserter(changed));
  for (int32_t h : changed) {
    if (h >= 0 && static_cast<std::size_t>(h) < fa) mark_face(a, adj_a, static_cast<std::size_t>(h));
    if (h >= 0 && static_cast<std::size_t>(h) < fb) mark_face(b, adj_b, static_cast<std::size_t>(h));
  }
  const auto creases_a = edge_creases(a), creases_b = edge_creases(b);
  std::vector<std::tuple<int32_t, int32_t, double>> crease_changes;
  std::set_symmetric_difference(creases_a.begin(), creases_a.end(), creases_b.begin(), creases_b.end(),
                                std::back_inserter(crease_changes));
  for (const auto& [v0, v1, sharpness] : crease_changes) {
    (void)sharpness;
    dirty[static_cast<std::size_t>(v0)] = dirty[static_cast<std::size_t>(v1)] = 1;
  }
  std::vector<std::pair<int32_t, double>> corners_a, corners_b, corner_changes;
  for (const mesh::CornerVertex& c : a.corners) corners_a.emplace_back(c.vertex, c.sharpness);
  for (const mesh::CornerVertex& c : b.corners) corners_b.emplace_back(c.vertex, c.sharpness);
  std::sort(corners_a.begin(), corners_a.end());
  std::sort(corners_b.begin(), corners_b.end());
  std::set_symmetric_difference(corners_a.begin(), corners_a.end(), corners_b.begin(), corners_b.end(),
                                std::back_inserter(corner_changes));
  for (const auto& corner : corner_changes) dirty[static_cast<std::size_t>(corner.first)] = 1;
  any = std::find(dirty.begin(), dirty.end(), 1) != dirty.end();
  return dirty;
}

double distance(const subdiv::Vec3& a, const subdiv::Vec3& b) {
  const subdiv::Vec3 d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::sqrt(subdiv::dot(d, d));
}

// Whether a face's limit samples stay out of everything the solve read:
// its cloud beyond every reach, its support grid outside every area ball.
bool stays_out(const LimitStencils& stencils, int face, const std::vector<double>& positions,
               const subdiv_charline::SolveFootprint& footprint) {
  if (!stencils.has_limit(face)) return true;  // no samples: nothing read
  constexpr int cloud = subdiv_charline::kCloudSamples, grid = subdiv_charline::kSupportSamples;
  for (int a = 0; a < cloud; ++a) {
    for (int b = 0; b < cloud; ++b) {
      const LimitStencil s = stencils.stencil({face, (a + 0.5) / cloud, (b + 0.5) / cloud});
      const subdiv::Vec3 p = subdiv_charline::apply(s.p, s.nodes, positions);
      for (const subdiv_charline::ProjectionReach& reach : footprint.reach)
        if (!(distance(p, reach.query) > reach.cutoff)) return false;
    }
  }
  for (int a = 0; a <= grid; ++a) {
    for (int b = 0; b <= grid; ++b) {
      const LimitStencil s =
          stencils.stencil({face, static_cast<double>(a) / grid, static_cast<double>(b) / grid});
      const subdiv::Vec3 p = subdiv_charline::apply(s.p, s.nodes, positions);
      for (const subdiv_charline::AreaBall& ball : footprint.area)
        if (!(distance(p, ball.centre) > ball.radius)) return false;
    }
  }
  return true;
}

}  // namespace

std::shared_ptr<const CharlineRecord> solve_and_record(const subdiv::Surface& surface, const VertexIds& ids,
                                                       const bspline_model::CharlineParams& params) {
  auto record = std::make_shared<CharlineRecord>();
  record->solution = solve_charline(surface, params, &record->footprint);
  auto before = std::make_shared<mesh::MeshData>(surface.control_mesh().to_mesh_data());
  const mesh::MeshData& data = *before;
  const Adjacency adjacency(data);
  std::vector<char> read(data.vertex_count(), 0);
  const auto mark = [&read](int32_t v) { read[static_cast<std::size_t>(v)] = 1; };
  const std::vector<char>& near = record->footprint.near_face;
  for (std::size_t f = 0; f < near.size() && f < data.face_count(); ++f)
    if (near[f]) for_patch_vertices(data, adjacency, f, mark);
  for (int v : record->footprint.free_nodes) {
    mark(v);
    for (int32_t g : adjacency.faces_of[static_cast<std::size_t>(v)]) {
      const std::size_t begin = adjacency.offset[static_cast<std::size_t>(g)],
                        size = adjacency.offset[static_cast<std::size_t>(g) + 1] - begin;
      for (std::size_t k = 0; k < size; ++k) {
        if (data.face_vertices[begin + k] != v) continue;
        mark(data.face_vertices[begin + (k + 1) % size]);
        mark(data.face_vertices[begin + (k + size - 1) % size]);
      }
    }
  }
  for (std::size_t v = 0; v < read.size(); ++v)
    if (read[v]) record->read.push_back(static_cast<int32_t>(v));
  record->before = std::move(before);
  record->ids = ids;
  record->params = params;
  return record;
}

bool charline_reusable(const CharlineRecord& record, const mesh::MeshData& now,
                       const subdiv::SurfaceOptions& options) {
  bool any = false;
  const std::vector<char> dirty = dirty_vertices(*record.before, now, any);
  for (int32_t v : record.read)
    if (static_cast<std::size_t>(v) >= now.vertex_count() || dirty[static_cast<std::size_t>(v)]) return false;
  if (!same_bits(subdiv_charline::bounding_diagonal(now.positions), record.footprint.diagonal)) return false;
  if (!any) return true;

  // The faces whose limit patch holds a dirty vertex: every face that
  // shares a vertex with a face of a dirty vertex.
  const Adjacency adjacency(now);
  std::vector<char> ring(now.vertex_count(), 0), face_dirty(now.face_count(), 0);
  for (std::size_t v = 0; v < now.vertex_count(); ++v) {
    if (!dirty[v]) continue;
    for (int32_t g : adjacency.faces_of[v]) {
      const std::size_t gg = static_cast<std::size_t>(g);
      for (std::size_t k = adjacency.offset[gg]; k < adjacency.offset[gg + 1]; ++k)
        ring[static_cast<std::size_t>(now.face_vertices[k])] = 1;
    }
  }
  for (std::size_t v = 0; v < now.vertex_count(); ++v)
    if (ring[v])
      for (int32_t g : adjacency.faces_of[v]) face_dirty[static_cast<std::size_t>(g)] = 1;

  std::vector<char> free_node(now.vertex_count(), 0);
  for (int v : record.footprint.free_nodes) free_node[static_cast<std::size_t>(v)] = 1;
  std::vector<int> faces;
  for (std::size_t f = 0; f < face_dirty.size(); ++f) {
    if (!face_dirty[f]) continue;
    // A patch with a free node moves with every trial of the solve.
    bool touches_free = false;
    for_patch_vertices(now, adjacency, f, [&](int32_t w) { touches_free = touches_free || free_node[static_cast<std::size_t>(w)]; });
    if (touches_free) return false;
    faces.push_back(static_cast<int>(f));
  }
  try {
    const LimitStencils stencils(now, options);
    for (int f : faces)
      if (!stays_out(stencils, f, now.positions, record.footprint)) return false;
  } catch (const Error&) {
    return false;  // the solve itself will say what is wrong
  }
  return true;
}

std::shared_ptr<const CharlineRecord> reapplied_record(const CharlineRecord& record, mesh::MeshData now,
                                                       const VertexIds& ids) {
  auto out = std::make_shared<CharlineRecord>(record);
  out->solution.report.fixed_nodes =
      static_cast<int>(now.vertex_count()) - static_cast<int>(record.footprint.free_nodes.size());
  out->before = std::make_shared<const mesh::MeshData>(std::move(now));
  out->ids = ids;
  return out;
}

}  // namespace linea::model
