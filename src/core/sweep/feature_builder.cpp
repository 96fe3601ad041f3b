// The feature mesh Mf and its gluing into the cut directrix 1-ring, as one local region edit (SPEC 2.5-2.6).
#include "core/sweep/feature_builder.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/error.h"
#include "core/error_text.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/directrix_split.h"
#include "core/sweep/end_snapping.h"
#include "core/sweep/newell_normal.h"
#include "core/sweep/region_sweep.h"
#include "core/sweep/ring_widening.h"
#include "core/sweep/scaling.h"
#include "core/sweep/section_copies.h"
#include "core/sweep/section_frame.h"

namespace linea::sweep {
namespace {

using subdiv::cross;
using subdiv::dot;

// Positions of existing and new vertices while the edit is being built.
class Positions {
 public:
  Positions(const mesh::ControlMesh& mesh, const std::vector<std::array<double, 3>>& added)
      : mesh_(mesh), added_(added), base_(static_cast<int32_t>(mesh.vertex_count())) {}
  const Vec3& operator()(int32_t v) const {
    return v < base_ ? mesh_.position(v) : added_[static_cast<std::size_t>(v - base_)];
  }

 private:
  const mesh::ControlMesh& mesh_;
  const std::vector<std::array<double, 3>>& added_;
  int32_t base_;
};

Vec3 newell_normal(const std::vector<int32_t>& loop, const Positions& at) {
  return sweep::newell_normal(loop.size(), [&](std::size_t k) -> const Vec3& { return at(loop[k]); });
}

// Drops repeated consecutive vertices (a quad next to a collapsed column is a triangle).
std::vector<int32_t> without_repeats(const std::vector<int32_t>& loop) {
  std::vector<int32_t> out;
  for (int32_t v : loop)
    if (out.empty() || out.back() != v) out.push_back(v);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// A quad with one reflex corner k becomes the triangles (k, k+1, k+2), (k, k+2, k+3).
std::vector<std::vector<int32_t>> split_if_concave(const std::vector<int32_t>& loop, const Positions& at) {
  if (loop.size() != 4) return {loop};
  const Vec3 n = newell_normal(loop, at);
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3 in = curves::sub(at(loop[k]), at(loop[(k + 3) % 4]));
    const Vec3 out = curves::sub(at(loop[(k + 1) % 4]), at(loop[k]));
    if (dot(cross(in, out), n) < 0.0) {
      return {{loop[k], loop[(k + 1) % 4], loop[(k + 2) % 4]}, {loop[k], loop[(k + 2) % 4], loop[(k + 3) % 4]}};
    }
  }
  return {loop};
}

}  // namespace

FeatureEdit build_feature_edit(const mesh::ControlMesh& mesh, const FeatureParams& params,
                               const std::vector<Vec3>& normals, RingReach reach) {
  if (sweeps_region(params.feature_class)) {
    SectionRegion region;
    return build_region_sweep_edit(mesh, params, region);
  }
  const DirectrixPath path = normalise_directrix(params.directrix);
  const curves::Polyline polyline = directrix_polyline(path, mesh);
  const std::size_t n = path.vertices.size();
  const SectionProfile profile = section_profile(params.section.points, false);
  const std::size_t m = profile.points.size();
  const std::vector<SectionScale> scales = section_scales_at_vertices(params, polyline);
  const auto frames = directrix_frames(polyline, normals, is_intrusion(params.feature_class));
  const auto copies = place_section_copies(profile, frames, scales);
  auto collapsed = [&](std::size_t i) { return scales[i].width == 0.0 && scales[i].height == 0.0; };
  const bool start_collapses = !path.closed && collapsed(0);
  const bool end_collapses = !path.closed && collapsed(n - 1);
  DirectrixSplit split;
  try {
    split = split_directrix(mesh, path, start_collapses, end_collapses);
  } catch (const Error& error) {
    const std::string text = error.what();
    throw FeatureBuildError(DiagnosticCode::feature_not_buildable, message_parameter(text, "directrix"),
                            message_sentence(text));
  }

  FeatureEdit result;
  result.section_points = m;
  result.directrix_vertices = n;
  mesh::RegionEdit& edit = result.edit;
  const auto base = static_cast<int32_t>(mesh.vertex_count());
  // ids[i][r]: the vertex of row r in column i of Mf.
  std::vector<std::vector<int32_t>> ids(n, std::vector<int32_t>(m));
  for (std::size_t i = 0; i < n; ++i) {
    const SplitVertex& column = split.columns[i];
    if (column.vertex < 0) {  // a vanishing end: the whole section is the endpoint
      std::fill(ids[i].begin(), ids[i].end(), path.vertices[i]);
      continue;
    }
    std::vector<Vec3> points = copies[i];
    points.front() = snap_end_onto_faces(mesh, column.left_faces, points[1], points.front(), frames[i].normal);
    points.back() = snap_end_onto_faces(mesh, column.right_faces, points[m - 2], points.back(), frames[i].normal);
    for (std::size_t r = 0; r < m; ++r) {
      ids[i][r] = base + static_cast<int32_t>(edit.new_vertices.size());
      edit.new_vertices.push_back(points[r]);
    }
    edit.remove_vertices.push_back(column.vertex);
  }
  const Positions at(mesh, edit.new_vertices);

  // The 1-ring: each face takes the section end of its side for every directrix vertex it holds.
  ReplacedFaces ring;
  for (std::size_t i = 0; i < n; ++i) {
    const SplitVertex& column = split.columns[i];
    if (column.vertex < 0) continue;
    for (const auto* side : {&column.left_faces, &column.right_faces}) {
      const int32_t replacement = side == &column.left_faces ? ids[i].front() : ids[i].back();
      for (int32_t f : *side) {
        auto it = ring.emplace(f, mesh.face(f)).first;
        std::replace(it->second.begin(), it->second.end(), column.vertex, replacement);
      }
    }
  }
  int32_t turned = -1;
  for (const auto& [f, loop] : ring) {
    const Vec3 before = newell_normal(mesh.face(f), Positions(mesh, {}));
    if (dot(newell_normal(loop, at), before) <= 0.0) {
      turned = f;
      break;
    }
  }
  // Moved 1-ring vertices: their index in the edit, where they have one.
  std::map<int32_t, int32_t> moved;
  auto renamed = [&](int32_t v) {
    const auto it = moved.find(v);
    return it == moved.end() ? v : it->second;
  };
  if (turned >= 0 && reach == RingReach::one_ring) {
    throw FeatureBuildError(DiagnosticCode::section_wider_than_ring, "section",
                            "the section is wider than the directrix's 1-ring: face " + std::to_string(turned) +
                                " next to the directrix would turn over (use a narrower section, a "
                                "smaller scale, or insert at a coarser level)");
  }
  if (turned >= 0) {
    // The ends go onto the faces of their side out to the farthest ring, and
    // the ring vertices they pass move out of their way (ring_widening.h).
    std::vector<ColumnEnds> ends(n);
    for (std::size_t i = 0; i < n; ++i) {
      const SplitVertex& column = split.columns[i];
      if (column.vertex < 0) continue;
      ends[i] = {ids[i].front(), ids[i].back()};
      const auto& copy = copies[i];
      edit.new_vertices[static_cast<std::size_t>(ids[i].front() - base)] = snap_end_onto_faces(
          mesh, side_rings(mesh, split, column.left_faces, max_influence_rings), copy[1], copy.front(), frames[i].normal);
      edit.new_vertices[static_cast<std::size_t>(ids[i].back() - base)] = snap_end_onto_faces(
          mesh, side_rings(mesh, split, column.right_faces, max_influence_rings), copy[m - 2], copy.back(), frames[i].normal);
    }
    WidenedRing wide = widen_rings(mesh, split, ends, ring, edit.new_vertices);
    for (std::size_t k = 0; k < wide.moved.size(); ++k) {
      moved.emplace(wide.moved[k], base + static_cast<int32_t>(edit.new_vertices.size()));
      edit.new_vertices.push_back(wide.positions[k]);
      edit.remove_vertices.push_back(wide.moved[k]);
    }
    ring = std::move(wide.faces);
    result.influence_rings = wide.rings;
  }
  for (const auto& [f, loop] : ring) {
    edit.remove_faces.push_back(f);
    const bool hole = result.influence_rings >= 2 && mesh.is_hole(f);
    for (auto& piece : split_if_concave(loop, at)) {
      if (hole) edit.new_holes.push_back(static_cast<int32_t>(edit.new_faces.size()));
      edit.new_faces.push_back(std::move(piece));
    }
  }
  result.influence_faces = ring.size();

  // Mf: quads between consecutive columns (wrapping when d is closed).
  const std::size_t spans = path.closed ? n : n - 1;
  for (std::size_t i = 0; i < spans; ++i) {
    const std::size_t j = (i + 1) % n;
    for (std::size_t r = 0; r + 1 < m; ++r) {
      const auto face = without_repeats({ids[j][r], ids[i][r], ids[i][r + 1], ids[j][r + 1]});
      if (face.size() >= 3) edit.new_faces.push_back(face);
    }
  }
  // Full-size open ends close with a fan of triangles to the anchor.
  if (split.start_anchor >= 0)
    for (std::size_t r = 0; r + 1 < m; ++r) edit.new_faces.push_back({split.start_anchor, ids[0][r + 1], ids[0][r]});
  if (split.end_anchor >= 0)
    for (std::size_t r = 0; r + 1 < m; ++r) edit.new_faces.push_back({split.end_anchor, ids[n - 1][r], ids[n - 1][r + 1]});

  // A crisp character line: sharpness on the feature's boundary edges.
  if (params.crease_sharpness > 0.0) {
    const double s = params.crease_sharpness;
    for (std::size_t i = 0; i < spans; ++i) {
      const std::size_t j = (i + 1) % n;
      for (std::size_t r : {std::size_t{0}, m - 1})
        if (ids[i][r] != ids[j][r]) edit.new_creases.push_back({ids[i][r], ids[j][r], s});
    }
    for (const auto& [anchor_vertex, column] : {std::pair{split.start_anchor, std::size_t{0}}, std::pair{split.end_anchor, n - 1}}) {
      if (anchor_vertex < 0) continue;
      edit.new_creases.push_back({anchor_vertex, ids[column].front(), s});
      edit.new_creases.push_back({anchor_vertex, ids[column].back(), s});
    }
  }
  // Creases on ring edges that leave the directrix follow their side.
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t v = split.columns[i].vertex;
    if (v < 0) continue;
    for (int32_t w : mesh.neighbours(v)) {
      if (std::find(path.vertices.begin(), path.vertices.end(), w) != path.vertices.end()) continue;
      const double s = mesh.edge_sharpness(v, w);
      if (s <= 0.0) continue;
      const int32_t f = mesh.face_of_directed_edge(v, w);
      const auto& loop = ring.at(f >= 0 ? f : mesh.face_of_directed_edge(w, v));
      const auto& original = mesh.face(f >= 0 ? f : mesh.face_of_directed_edge(w, v));
      const auto k = std::find(original.begin(), original.end(), v) - original.begin();
      edit.new_creases.push_back({loop[k], renamed(w), s});
    }
  }
  // Creases on the other edges of moved 1-ring vertices move with them.
  for (const auto& [u, id] : moved) {
    for (int32_t w : mesh.neighbours(u)) {
      const double s = mesh.edge_sharpness(u, w);
      if (s <= 0.0 || (moved.count(w) && w < u)) continue;
      const auto on_path = std::find(path.vertices.begin(), path.vertices.end(), w);
      if (on_path != path.vertices.end() && split.columns[static_cast<std::size_t>(on_path - path.vertices.begin())].vertex >= 0)
        continue;  // an edge from the directrix: above
      edit.new_creases.push_back({id, renamed(w), s});
    }
  }
  return result;
}

}  // namespace linea::sweep
