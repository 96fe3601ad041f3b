// What a sweep feature reads of the surface before it, kept so that an edit of its parameters can be rebuilt locally.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/model/vertex_ids.h"
#include "core/subdiv/surface.h"
#include "core/sweep/feature_params.h"

namespace linea::model {

// The faces within two rings of the directrix, as they were before the
// feature: everything its construction reads (the 1-ring it cuts, and the
// faces the limit normals at the directrix depend on). O(size of the
// feature), independent of the mesh.
struct LocalPatch {
  mesh::MeshData mesh;
  subdiv::SurfaceOptions options;
  std::vector<int32_t> directrix;  // the directrix in patch indices
  std::vector<VertexId> read;      // persistent ids of the patch's vertices
};

// The patch of a vertex-path feature about to be inserted into `surface`
// along `directrix` (current indices), or nullptr when there is none to take
// (a vertex beyond the mesh: the insertion will refuse it anyway).
std::shared_ptr<const LocalPatch> capture_patch(const subdiv::Surface& surface, const VertexIds& ids,
                                                const std::vector<int32_t>& directrix);

// The feature built on its patch: the shape of the edit (for telling a
// change of positions only from a change of topology) and the positions of
// the vertices it adds, in edit order.
struct PatchBuild {
  std::vector<int64_t> shape;
  std::vector<mesh::Point3> positions;
};

// nullopt when the parameters do not pass the checks or cannot be built on
// the patch (the full regeneration then reports why).
std::optional<PatchBuild> build_on_patch(const LocalPatch& patch, const sweep::FeatureParams& params);

}  // namespace linea::model
