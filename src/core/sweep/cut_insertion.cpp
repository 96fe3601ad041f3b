// A feature along a directrix curve cut into the control mesh: the cut and the feature as one local edit (SPEC 2.7).
#include "core/sweep/cut_insertion.h"

#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/error_text.h"
#include "core/sweep/checks.h"
#include "core/sweep/curve_cut.h"
#include "core/sweep/directrix_path.h"

namespace linea::sweep {
namespace {

// Rings of faces around the crossed ones the local copy holds: the feature's
// 1-ring lies in the first, the surface normals at its directrix vertices
// (and a feature widened to its 2-ring) see the second, and the third keeps
// every vertex of those with all its faces. A widening that needs more rings
// meets the copy's boundary and is refused (the finer levels are tried).
constexpr int patch_rings = 3;

std::vector<int32_t> faces_around(const mesh::ControlMesh& mesh, const std::vector<int32_t>& crossed) {
  std::vector<int32_t> patch = crossed;
  std::unordered_set<int32_t> in_patch(crossed.begin(), crossed.end());
  std::size_t ring_begin = 0;
  for (int ring = 0; ring < patch_rings; ++ring) {
    const std::size_t ring_end = patch.size();
    for (std::size_t i = ring_begin; i < ring_end; ++i)
      for (int32_t v : mesh.face(patch[i]))
        for (int32_t f : mesh.vertex_faces(v))
          if (in_patch.insert(f).second) patch.push_back(f);
    ring_begin = ring_end;
  }
  return patch;
}

Diagnostic cut_refusal(const std::string& error_text) {
  return {DiagnosticCode::feature_not_buildable, "directrix_curve", message_sentence(error_text)};
}

}  // namespace

CutFeature build_cut_feature(const subdiv::Surface& surface, const FeatureParams& params, RingReach reach) {
  CutFeature out;
  const mesh::ControlMesh& mesh = surface.control_mesh();
  CurveCut cut;
  try {
    cut = cut_along_curve(mesh, {params.directrix.snap_curve, params.directrix.closed}, params.directrix.snap_tolerance);
  } catch (const Error& error) {
    out.refused.push_back(cut_refusal(error.what()));
    return out;
  }

  // The local copy: the patch's faces, the crossed ones replaced by their pieces.
  const std::vector<int32_t> patch = faces_around(mesh, cut.edit.remove_faces);
  std::vector<int32_t> global;
  const mesh::MeshData extracted = mesh.extract_faces(patch, global);
  const auto patch_vertices = static_cast<int32_t>(global.size());
  const auto mesh_vertices = static_cast<int32_t>(mesh.vertex_count());
  std::unordered_map<int32_t, int32_t> local;
  for (int32_t i = 0; i < patch_vertices; ++i) local.emplace(global[static_cast<std::size_t>(i)], i);
  auto to_local = [&](int32_t v) { return v < mesh_vertices ? local.at(v) : patch_vertices + (v - mesh_vertices); };

  mesh::MeshData copy;
  copy.positions = extracted.positions;
  for (const auto& p : cut.edit.new_vertices) copy.positions.insert(copy.positions.end(), p.begin(), p.end());
  const std::unordered_set<int32_t> crossed(cut.edit.remove_faces.begin(), cut.edit.remove_faces.end());
  const std::unordered_set<int32_t> holes(extracted.holes.begin(), extracted.holes.end());
  std::vector<int32_t> origin;  // the control-mesh face each face of the copy is, or -1 for a piece of the cut
  std::size_t at = 0;
  for (std::size_t i = 0; i < patch.size(); ++i) {
    const auto size = static_cast<std::size_t>(extracted.face_sizes[i]);
    if (!crossed.count(patch[i])) {
      if (holes.count(static_cast<int32_t>(i))) copy.holes.push_back(static_cast<int32_t>(copy.face_sizes.size()));
      copy.face_sizes.push_back(static_cast<int32_t>(size));
      copy.face_vertices.insert(copy.face_vertices.end(), extracted.face_vertices.begin() + static_cast<std::ptrdiff_t>(at),
                                extracted.face_vertices.begin() + static_cast<std::ptrdiff_t>(at + size));
      origin.push_back(patch[i]);
    }
    at += size;
  }
  for (const auto& piece : cut.edit.new_faces) {
    copy.face_sizes.push_back(static_cast<int32_t>(piece.size()));
    for (int32_t v : piece) copy.face_vertices.push_back(to_local(v));
    origin.push_back(-1);
  }
  copy.creases = extracted.creases;  // the cut splits no creased edge
  copy.corners = extracted.corners;

  FeatureParams along = params;
  along.directrix.snap_curve.clear();
  along.directrix.closed = cut.closed;
  for (int32_t v : cut.path) along.directrix.vertices.push_back(to_local(v));
  FeatureEdit built;
  try {
    const subdiv::Surface copied(copy, surface.options());
    out.refused = check_feature(along, copied.control_mesh());
    if (!out.refused.empty()) return out;
    const DirectrixPath path = normalise_directrix(along.directrix);
    built = build_feature_edit(copied.control_mesh(), along, copied.vertex_limit_normals(path.vertices), reach);
  } catch (const FeatureBuildError& error) {
    out.refused.push_back(error.diagnostic());
    return out;
  } catch (const Error& error) {  // the copy is no manifold mesh of its own
    out.refused.push_back(cut_refusal(error.what()));
    return out;
  }

  // The cut followed by the feature, as one edit of the control mesh.
  const mesh::RegionEdit& feature = built.edit;
  mesh::RegionEdit& edit = out.feature.edit;
  const auto copy_vertices = static_cast<int32_t>(copy.vertex_count());
  const std::unordered_set<int32_t> removed(feature.remove_vertices.begin(), feature.remove_vertices.end());
  const std::unordered_set<int32_t> replaced(feature.remove_faces.begin(), feature.remove_faces.end());
  std::vector<int32_t> to_mesh(static_cast<std::size_t>(copy_vertices) + feature.new_vertices.size(), -1);
  for (int32_t i = 0; i < patch_vertices; ++i) to_mesh[static_cast<std::size_t>(i)] = global[static_cast<std::size_t>(i)];
  auto add_vertex = [&](int32_t copy_index, const mesh::Point3& p) {
    to_mesh[static_cast<std::size_t>(copy_index)] = mesh_vertices + static_cast<int32_t>(edit.new_vertices.size());
    edit.new_vertices.push_back(p);
  };
  for (std::size_t t = 0; t < cut.edit.new_vertices.size(); ++t) {
    const int32_t copy_index = patch_vertices + static_cast<int32_t>(t);
    if (!removed.count(copy_index)) add_vertex(copy_index, cut.edit.new_vertices[t]);
  }
  for (std::size_t u = 0; u < feature.new_vertices.size(); ++u)
    add_vertex(copy_vertices + static_cast<int32_t>(u), feature.new_vertices[u]);
  auto mapped = [&](int32_t v) {
    const int32_t m = to_mesh[static_cast<std::size_t>(v)];
    if (m < 0) throw Error(Status::internal_error, "directrix_curve: a face of the feature uses a vertex the cut removed");
    return m;
  };
  for (int32_t v : feature.remove_vertices)
    if (v < patch_vertices) edit.remove_vertices.push_back(global[static_cast<std::size_t>(v)]);
  edit.remove_faces = cut.edit.remove_faces;
  for (int32_t f : feature.remove_faces)
    if (origin[static_cast<std::size_t>(f)] >= 0) edit.remove_faces.push_back(origin[static_cast<std::size_t>(f)]);
  const std::vector<int32_t>& face_sizes = copy.face_sizes;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    const auto size = static_cast<std::size_t>(face_sizes[f]);
    if (origin[f] < 0 && !replaced.count(static_cast<int32_t>(f))) {
      std::vector<int32_t> loop;
      for (std::size_t k = 0; k < size; ++k) loop.push_back(mapped(copy.face_vertices[offset + k]));
      edit.new_faces.push_back(std::move(loop));
    }
    offset += size;
  }
  const auto first_feature_face = static_cast<int32_t>(edit.new_faces.size());
  for (const auto& face : feature.new_faces) {
    std::vector<int32_t> loop;
    for (int32_t v : face) loop.push_back(mapped(v));
    edit.new_faces.push_back(std::move(loop));
  }
  for (int32_t h : feature.new_holes) edit.new_holes.push_back(first_feature_face + h);
  for (const auto& c : feature.new_creases) edit.new_creases.push_back({mapped(c.v0), mapped(c.v1), c.sharpness});
  out.feature.influence_faces = edit.remove_faces.size();
  out.feature.influence_rings = built.influence_rings;
  out.feature.section_points = built.section_points;
  out.feature.directrix_vertices = built.directrix_vertices;
  out.directrix = cut.path;
  return out;
}

}  // namespace linea::sweep
