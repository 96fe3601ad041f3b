// The directrix's checks: a vertex path along interior mesh edges, or a curve in space for
// boss/pocket.
#include <string>
#include <unordered_map>

#include "core/curves/polyline.h"
#include "core/sweep/checks_detail.h"
#include "core/sweep/directrix_path.h"

namespace linea::sweep::detail {
namespace {

enum class Border { none, boundary, hole };

// Where the surface ends: mesh boundaries, and faces tagged as holes
// (OpenSubdiv leaves those out of the limit surface, so their edges are a border too).
class Borders {
 public:
  explicit Borders(const mesh::ControlMesh& mesh) : mesh_(mesh) {}

  Border of_edge(int32_t a, int32_t b) const {
    const mesh::EdgeFaces faces = mesh_.edge_faces(a, b);
    if (faces.count == 1) return Border::boundary;
    for (int32_t side = 0; side < faces.count && side < 2; ++side)
      if (mesh_.is_hole(faces.faces[side])) return Border::hole;
    return Border::none;
  }

  Border of_vertex(int32_t v) const {
    if (mesh_.is_boundary_vertex(v)) return Border::boundary;
    for (int32_t f : mesh_.vertex_faces(v))
      if (mesh_.is_hole(f)) return Border::hole;
    return Border::none;
  }

 private:
  const mesh::ControlMesh& mesh_;
};

const char* border_text(Border border) {
  return border == Border::hole ? "the border of a hole in the surface"
                                : "the boundary of the surface";
}

std::string vertex_text(int32_t v) {
  return "vertex " + std::to_string(v);
}

void check_length(const FeatureParams& params, const DirectrixPath& path, Diagnostics& out) {
  const std::size_t n = path.vertices.size();
  const bool vanishing = vanishes_at_ends(params.feature_class);
  const std::size_t minimum = path.closed || vanishing ? 3 : 2;
  if (n >= minimum) return;
  std::string message;
  if (path.closed) {
    message = "a closed directrix needs at least 3 vertices";
  } else if (vanishing) {
    message = a_class(params.feature_class) +
              " vanishes at both ends, so its directrix needs at least 3 vertices "
              "(an interior one carries the section)";
  } else {
    message = "the directrix needs at least 2 vertices";
  }
  out.push_back({DiagnosticCode::directrix_too_short, "directrix",
                 message + "; it has " + std::to_string(n)});
}

// For bump/cavity (a vertex path) and boss/pocket (a curve) alike.
void check_open_for_class(const FeatureParams& params, bool closed, Diagnostics& out) {
  if (!closed) return;
  const std::string feature = a_class(params.feature_class);
  if (vanishes_at_ends(params.feature_class)) {
    out.push_back({DiagnosticCode::vanishing_needs_open_directrix, "directrix",
                   feature + " vanishes at both of its ends, so its directrix must be open, "
                             "but it is closed"});
  } else if (sweeps_region(params.feature_class)) {
    out.push_back({DiagnosticCode::swept_region_needs_open_directrix, "directrix",
                   feature + " is swept along an open curve in space, but its directrix "
                             "curve is closed"});
  }
}

DirectrixShape check_vertex_path(const FeatureParams& params, const mesh::ControlMesh& mesh,
                                 Diagnostics& out) {
  const DirectrixPath path = normalise_directrix(params.directrix);
  const std::vector<int32_t>& vertices = path.vertices;
  const std::size_t n = vertices.size();
  check_length(params, path, out);
  check_open_for_class(params, path.closed, out);

  const std::size_t vertex_count = mesh.vertex_count();
  std::vector<bool> usable(n, false);  // in range and not a repeat
  std::unordered_map<int32_t, std::size_t> first_seen;
  for (std::size_t i = 0; i < n; ++i) {
    const int32_t v = vertices[i];
    if (v < 0 || static_cast<std::size_t>(v) >= vertex_count) {
      out.push_back({DiagnosticCode::directrix_vertex_out_of_range, indexed("directrix", i),
                     "the directrix refers to vertex " + std::to_string(v) +
                         ", but the mesh has vertices 0 to " +
                         std::to_string(static_cast<long long>(vertex_count) - 1)});
      continue;
    }
    const auto [it, inserted] = first_seen.emplace(v, i);
    if (!inserted) {
      out.push_back({DiagnosticCode::directrix_repeats_vertex, indexed("directrix", i),
                     "the directrix passes through " + vertex_text(v) + " twice (at positions " +
                         std::to_string(it->second) + " and " + std::to_string(i) +
                         "); only a closed directrix may come back, to its first vertex"});
      continue;
    }
    usable[i] = true;
  }

  // Edge e joins positions e and e + 1 (the closing edge wraps to 0).
  const Borders borders(mesh);
  const std::size_t edge_count = n < 2 ? 0 : (path.closed && n >= 3 ? n : n - 1);
  std::vector<bool> edge_on_border(n, false);
  for (std::size_t e = 0; e < edge_count; ++e) {
    const std::size_t next = (e + 1) % n;
    if (!usable[e] || !usable[next]) continue;
    const int32_t a = vertices[e], b = vertices[next];
    if (!mesh.has_edge(a, b)) {
      const bool closing = next == 0;
      out.push_back({DiagnosticCode::directrix_not_connected,
                     closing ? std::string("directrix") : indexed("directrix", next),
                     closing ? "the directrix is closed, but its last vertex " + std::to_string(a) +
                                   " and its first vertex " + std::to_string(b) +
                                   " are not joined by an edge"
                             : "the directrix jumps from " + vertex_text(a) + " to " +
                                   vertex_text(b) + ", which are not joined by an edge"});
      continue;
    }
    const Border border = borders.of_edge(a, b);
    if (border != Border::none) {
      edge_on_border[e] = true;
      out.push_back({DiagnosticCode::directrix_on_boundary, indexed("directrix", e),
                     "the directrix runs along " + std::string(border_text(border)) + " from " +
                         vertex_text(a) + " to " + vertex_text(b) +
                         "; it must stay inside the surface"});
    }
  }

  // Interior vertices (all of them when closed) may not touch the border
  // either; a vertex whose directrix edge was already reported is not repeated.
  const std::size_t first = path.closed ? 0 : 1;
  const std::size_t last = path.closed ? n : (n >= 1 ? n - 1 : 0);
  for (std::size_t i = first; i < last; ++i) {
    if (!usable[i]) continue;
    const std::size_t previous_edge = (i + n - 1) % n;
    if (edge_on_border[i] || edge_on_border[previous_edge]) continue;
    const Border border =
        borders.of_vertex(vertices[i]);
    if (border != Border::none) {
      out.push_back({DiagnosticCode::directrix_on_boundary, indexed("directrix", i),
                     "the directrix passes through " + vertex_text(vertices[i]) +
                         ", which lies on " + border_text(border) +
                         "; only its ends may touch the boundary"});
    }
  }
  return {n, path.closed, n >= 2};
}

DirectrixShape check_space_curve(const FeatureParams& params, const CheckTolerances& tolerances,
                                 Diagnostics& out) {
  const std::vector<Vec3>& curve = params.directrix.curve;
  bool finite = true;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (!curves::is_finite(curve[i])) {
      out.push_back({DiagnosticCode::non_finite_value, indexed("directrix.curve", i),
                     "point " + std::to_string(i) +
                         " of the directrix curve has a coordinate that is not a finite number"});
      finite = false;
    }
  }
  const curves::Polyline polyline = directrix_curve_polyline(params.directrix);
  if (!finite) return {polyline.size(), polyline.closed, false};

  const std::string feature = a_class(params.feature_class);
  const double same = tolerances.coincidence * curves::bounding_box_diagonal(curve);
  const std::size_t distinct = curves::distinct_point_count(curve, same);
  if (distinct < 2) {
    out.push_back({DiagnosticCode::directrix_too_short, "directrix.curve",
                   feature +
                       " is swept along a curve in space with at least 2 distinct "
                       "points; it has " +
                       std::to_string(distinct)});
  }
  check_open_for_class(params, polyline.closed, out);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    if (curves::distance(polyline.points[i], polyline.points[i - 1]) <= same && distinct >= 2) {
      out.push_back(
          {DiagnosticCode::directrix_repeats_vertex, indexed("directrix.curve", i),
           "point " + std::to_string(i) + " of the directrix curve repeats the point before it"});
    }
  }
  return {polyline.size(), polyline.closed, distinct >= 2};
}

}  // namespace

DirectrixShape check_directrix(const FeatureParams& params, const mesh::ControlMesh& mesh,
                               const CheckTolerances& tolerances, Diagnostics& out) {
  if (sweeps_region(params.feature_class)) return check_space_curve(params, tolerances, out);
  return check_vertex_path(params, mesh, out);
}

}  // namespace linea::sweep::detail
