// What a sweep feature reads of the surface before it, kept so that an edit of its parameters can be rebuilt locally.
#include "core/model/local_patch.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/sweep/checks.h"
#include "core/sweep/directrix_path.h"
#include "core/sweep/feature_builder.h"

namespace linea::model {

std::shared_ptr<const LocalPatch> capture_patch(const subdiv::Surface& surface, const VertexIds& ids,
                                                const std::vector<int32_t>& directrix) {
  const mesh::ControlMesh& mesh = surface.control_mesh();
  for (int32_t v : directrix)
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertex_count()) return nullptr;
  // Two rings: the faces of the directrix, then the faces of their vertices.
  std::unordered_set<int32_t> ring_vertices, faces;
  for (int32_t v : directrix)
    for (int32_t f : mesh.vertex_faces(v))
      for (int32_t w : mesh.face(f)) ring_vertices.insert(w);
  for (int32_t w : ring_vertices)
    for (int32_t f : mesh.vertex_faces(w)) faces.insert(f);
  std::vector<int32_t> sorted(faces.begin(), faces.end());
  std::sort(sorted.begin(), sorted.end());  // the patch keeps the mesh's face order
  auto patch = std::make_shared<LocalPatch>();
  std::vector<int32_t> global;
  patch->mesh = mesh.extract_faces(sorted, global);
  patch->options = surface.options();
  std::unordered_map<int32_t, int32_t> local;
  for (std::size_t i = 0; i < global.size(); ++i) {
    local.emplace(global[i], static_cast<int32_t>(i));
    patch->read.push_back(ids.id(global[i]));
  }
  for (int32_t v : directrix) {
    const auto it = local.find(v);
    if (it == local.end()) return nullptr;  // an isolated vertex: nothing to build on
    patch->directrix.push_back(it->second);
  }
  return patch;
}

std::optional<PatchBuild> build_on_patch(const LocalPatch& patch, const sweep::FeatureParams& given) {
  sweep::FeatureParams params = given;
  params.directrix.vertices = patch.directrix;
  if (params.insertion_level > 0 || !params.directrix.snap_curve.empty()) return std::nullopt;
  try {
    const subdiv::Surface surface(patch.mesh, patch.options);
    if (!sweep::check_feature(params, surface.control_mesh()).empty()) return std::nullopt;
    const sweep::DirectrixPath path = sweep::normalise_directrix(params.directrix);
    const sweep::FeatureEdit feature =
        sweep::build_feature_edit(surface.control_mesh(), params, surface.vertex_limit_normals(path.vertices));
    const mesh::RegionEdit& edit = feature.edit;
    PatchBuild build;
    // Every list of the edit with its length first, so that no two shapes read alike.
    auto add_list = [&](const std::vector<int32_t>& values) {
      build.shape.push_back(static_cast<int64_t>(values.size()));
      build.shape.insert(build.shape.end(), values.begin(), values.end());
    };
    add_list(edit.remove_faces);
    add_list(edit.remove_vertices);
    build.shape.push_back(static_cast<int64_t>(edit.new_vertices.size()));
    build.shape.push_back(static_cast<int64_t>(edit.new_faces.size()));
    for (const auto& loop : edit.new_faces) add_list(loop);
    for (const auto& crease : edit.new_creases) {
      build.shape.insert(build.shape.end(), {crease.v0, crease.v1});
      int64_t bits = 0;
      static_assert(sizeof(bits) == sizeof(crease.sharpness), "a double is 64 bits");
      std::memcpy(&bits, &crease.sharpness, sizeof(bits));
      build.shape.push_back(bits);
    }
    build.positions = edit.new_vertices;
    return build;
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace linea::model
