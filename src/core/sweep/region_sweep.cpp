// Boss and pocket: the region a closed section encloses on the surface, swept along a curve in space (SPEC 2.1).
#include "core/sweep/region_sweep.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/curves/polyline.h"
#include "core/error.h"
#include "core/error_text.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/newell_normal.h"
#include "core/sweep/scaling.h"

namespace linea::sweep {
namespace {

using subdiv::dot;

[[noreturn]] void refuse(const std::string& parameter, const std::string& message) {
  throw FeatureBuildError(DiagnosticCode::feature_not_buildable, parameter, message);
}

uint64_t edge_key(int32_t a, int32_t b) {
  const auto lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
  return (static_cast<uint64_t>(lo) << 32) | hi;
}

// One side of the loop, grown face by face from the faces along it.
struct Side {
  std::deque<int32_t> queue;
  std::unordered_set<int32_t> faces;
  bool reached_boundary = false;
  bool done() const { return queue.empty() || reached_boundary; }
};

// Grows `side` by one face. Returns false when it runs into `other` (the
// loop does not separate the surface).
bool grow(const mesh::ControlMesh& mesh, const std::unordered_set<uint64_t>& loop_edges, Side& side,
          const Side& other) {
  const int32_t f = side.queue.front();
  side.queue.pop_front();
  const auto& loop = mesh.face(f);
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
    if (loop_edges.count(edge_key(a, b))) continue;
    const int32_t next = mesh.face_of_directed_edge(b, a);
    if (next < 0 || mesh.is_hole(next)) {
      side.reached_boundary = true;
      return true;
    }
    if (other.faces.count(next)) return false;
    if (side.faces.insert(next).second) side.queue.push_back(next);
  }
  return true;
}

}  // namespace

SectionRegion section_region(const mesh::ControlMesh& mesh, const SectionParams& section) {
  curves::Polyline outline{section.points, true};
  if (outline.points.size() >= 2 && outline.points.front() == outline.points.back()) outline.points.pop_back();
  const double tolerance = section_snap_tolerance * curves::bounding_box_diagonal(outline.points);
  SnappedPath snapped;
  try {
    snapped = snap_curve_to_edges(mesh, outline, tolerance);
  } catch (const Error& error) {
    refuse("section", "the closed section does not lie on the surface along its edges: " +
                          message_sentence(error.what()) + " (the section's points may be " +
                          std::to_string(tolerance) + " away from the edge loop)");
  }
  if (snapped.vertices.size() < 3) refuse("section", "the closed section snaps onto fewer than 3 mesh vertices");

  const std::vector<int32_t>& loop = snapped.vertices;
  const std::size_t n = loop.size();
  std::unordered_set<uint64_t> loop_edges;
  for (std::size_t k = 0; k < n; ++k) loop_edges.insert(edge_key(loop[k], loop[(k + 1) % n]));
  Side left, right;  // the faces holding loop[k] -> loop[k+1], and those holding the reverse
  for (std::size_t k = 0; k < n; ++k) {
    const int32_t a = loop[k], b = loop[(k + 1) % n];
    const int32_t l = mesh.face_of_directed_edge(a, b), r = mesh.face_of_directed_edge(b, a);
    if (l < 0 || r < 0 || mesh.is_hole(l) || mesh.is_hole(r)) {
      refuse("section", "the section's edge loop runs along the surface's boundary at vertex " + std::to_string(a));
    }
    for (auto [side, f] : {std::pair{&left, l}, std::pair{&right, r}})
      if (side->faces.insert(f).second) side->queue.push_back(f);
  }
  for (int32_t f : left.faces)
    if (right.faces.count(f)) refuse("section", "the section's edge loop does not enclose a region of faces");
  // Grow both sides in turn; the first to close up without meeting the boundary is the region.
  while (!(left.queue.empty() && !left.reached_boundary) && !(right.queue.empty() && !right.reached_boundary)) {
    if (left.reached_boundary && right.reached_boundary) break;
    for (auto [side, other] : {std::pair{&left, &right}, std::pair{&right, &left}}) {
      if (side->done()) continue;
      if (!grow(mesh, loop_edges, *side, *other))
        refuse("section", "the section's edge loop does not separate the surface into an inside and an outside");
    }
  }
  const bool left_inside = left.queue.empty() && !left.reached_boundary;
  const bool right_inside = right.queue.empty() && !right.reached_boundary;
  if (!left_inside && !right_inside)
    refuse("section", "the section's edge loop encloses the surface's boundary on both sides");

  SectionRegion region;
  const Side& inside = left_inside ? left : right;
  region.loop = loop;
  if (!left_inside) std::reverse(region.loop.begin(), region.loop.end());
  region.faces.assign(inside.faces.begin(), inside.faces.end());
  std::sort(region.faces.begin(), region.faces.end());
  const std::unordered_set<int32_t> on_loop(loop.begin(), loop.end());
  std::unordered_set<int32_t> interior;
  for (int32_t f : region.faces)
    for (int32_t v : mesh.face(f))
      if (!on_loop.count(v) && interior.insert(v).second) region.interior.push_back(v);
  std::sort(region.interior.begin(), region.interior.end());
  return region;
}

FeatureEdit build_region_sweep_edit(const mesh::ControlMesh& mesh, const FeatureParams& params,
                                    SectionRegion& region) {
  region = section_region(mesh, params.section);
  const std::vector<int32_t>& loop = region.loop;
  const std::size_t m = loop.size();
  std::vector<Vec3> outline;
  for (int32_t v : loop) outline.push_back(mesh.position(v));
  const Vec3 normal = subdiv::normalized(newell_normal(outline));
  Vec3 centroid{0, 0, 0};
  for (const Vec3& p : outline) centroid = curves::add_scaled(centroid, p, 1.0 / static_cast<double>(m));

  const curves::Polyline curve = directrix_curve_polyline(params.directrix);
  const std::size_t n = curve.points.size();
  std::vector<Vec3> moves(n);
  for (std::size_t j = 0; j < n; ++j) moves[j] = curves::sub(curve.points[j], curve.points.front());
  const double rise = dot(moves.back(), normal);
  if (std::fabs(rise) <= 1e-9 * std::max(1.0, curves::length(curve))) {
    refuse("directrix.curve", std::string("the curve of ") + (is_intrusion(params.feature_class) ? "a pocket" : "a boss") +
                                  " must leave the surface, but its last point is level with its first "
                                  "along the surface normal");
  }
  const double side = is_intrusion(params.feature_class) ? -1.0 : 1.0;
  const bool mirror = rise * side < 0.0;
  const std::vector<SectionScale> scales = section_scales_at_vertices(params, curve);
  // The similarity taking the outline on the surface to copy j.
  auto place = [&](std::size_t j, const Vec3& p) {
    const double along = dot(moves[j], normal);
    const Vec3 across = curves::add_scaled(moves[j], normal, -along);
    const double lift = (mirror ? -along : along) * scales[j].height;
    const Vec3 offset = curves::add_scaled(across, normal, lift);
    return curves::add(curves::add(centroid, offset), curves::scale(curves::sub(p, centroid), scales[j].width));
  };
  for (std::size_t j = 1; j < n; ++j) {
    if (!(scales[j].width > 0.0)) {
      refuse("scaling", "the width factor is 0 at point " + std::to_string(j) +
                            " of the directrix curve, where the outline would collapse to a point");
    }
  }

  FeatureEdit result;
  result.section_points = m;
  result.directrix_vertices = n;
  mesh::RegionEdit& edit = result.edit;
  const auto base = static_cast<int32_t>(mesh.vertex_count());
  auto add_vertex = [&](const Vec3& p) {
    edit.new_vertices.push_back(p);
    return base + static_cast<int32_t>(edit.new_vertices.size() - 1);
  };
  // ids[j][k]: vertex k of copy j; copy 0 is the loop itself.
  std::vector<std::vector<int32_t>> ids(n, loop);
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t k = 0; k < m; ++k) ids[j][k] = add_vertex(place(j, outline[k]));
  std::unordered_map<int32_t, int32_t> top;  // old vertex of the region -> its vertex on the last copy
  for (std::size_t k = 0; k < m; ++k) top[loop[k]] = ids[n - 1][k];
  for (int32_t v : region.interior) top[v] = add_vertex(place(n - 1, mesh.position(v)));

  edit.remove_faces = region.faces;
  edit.remove_vertices = region.interior;
  for (std::size_t j = 0; j + 1 < n; ++j)
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t l = (k + 1) % m;
      edit.new_faces.push_back({ids[j][k], ids[j][l], ids[j + 1][l], ids[j + 1][k]});
    }
  for (int32_t f : region.faces) {
    std::vector<int32_t> moved = mesh.face(f);
    for (int32_t& v : moved) v = top.at(v);
    edit.new_faces.push_back(std::move(moved));
    // Creases inside the region move with it.
    const auto& old = mesh.face(f);
    for (std::size_t k = 0; k < old.size(); ++k) {
      const int32_t a = old[k], b = old[(k + 1) % old.size()];
      const double s = mesh.edge_sharpness(a, b);
      // Once per edge: from the face holding a -> b with a < b, or from the only region face on it.
      const bool twin_inside =
          std::binary_search(region.faces.begin(), region.faces.end(), mesh.face_of_directed_edge(b, a));
      if (s > 0.0 && (a < b || !twin_inside)) edit.new_creases.push_back({top.at(a), top.at(b), s});
    }
  }
  // A crisp outline: sharpness where the walls meet the surface and the top.
  if (params.crease_sharpness > 0.0) {
    for (std::size_t j : {std::size_t{0}, n - 1})
      for (std::size_t k = 0; k < m; ++k)
        edit.new_creases.push_back({ids[j][k], ids[j][(k + 1) % m], params.crease_sharpness});
  }
  result.influence_faces = region.faces.size();
  return result;
}

}  // namespace linea::sweep
