// Builds OpenSubdiv topology refiners from Linea's control mesh arrays.
#include "core/subdiv/osd_topology.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <mutex>

#include <vector>

#include "core/error.h"

namespace linea::subdiv {
namespace {

using OpenSubdiv::Sdc::Options;
using OpenSubdiv::Sdc::SchemeType;

SchemeType scheme_type(mesh::Scheme scheme) {
  switch (scheme) {
    case mesh::Scheme::loop: return OpenSubdiv::Sdc::SCHEME_LOOP;
    case mesh::Scheme::bilinear: return OpenSubdiv::Sdc::SCHEME_BILINEAR;
    case mesh::Scheme::catmull_clark: break;
  }
  return OpenSubdiv::Sdc::SCHEME_CATMARK;
}

Options::VtxBoundaryInterpolation boundary_rule(mesh::BoundaryInterpolation boundary) {
  switch (boundary) {
    case mesh::BoundaryInterpolation::none: return Options::VTX_BOUNDARY_NONE;
    case mesh::BoundaryInterpolation::edge_only: return Options::VTX_BOUNDARY_EDGE_ONLY;
    case mesh::BoundaryInterpolation::edge_and_corner: break;
  }
  return Options::VTX_BOUNDARY_EDGE_AND_CORNER;
}

// OpenSubdiv prints warnings to stdout by default (e.g. from Bfr's local
// refinement around valence-2 vertices). A library inside a host's process
// must not write to the host's terminal, so they are silenced once.
void ignore_warning(const char*) {}

void silence_opensubdiv_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { Far::SetWarningCallback(ignore_warning); });
}

}  // namespace

std::unique_ptr<Far::TopologyRefiner> make_topology_refiner(const mesh::MeshData& data,
                                                            const SurfaceOptions& options) {
  silence_opensubdiv_warnings();
  std::vector<int> crease_pairs;
  std::vector<float> crease_weights;
  for (const auto& crease : data.creases) {
    crease_pairs.push_back(crease.v0);
    crease_pairs.push_back(crease.v1);
    crease_weights.push_back(static_cast<float>(crease.sharpness));
  }
  std::vector<int> corner_vertices;
  std::vector<float> corner_weights;
  for (const auto& corner : data.corners) {
    corner_vertices.push_back(corner.vertex);
    corner_weights.push_back(static_cast<float>(corner.sharpness));
  }

  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(data.vertex_count());
  descriptor.numFaces = static_cast<int>(data.face_count());
  descriptor.numVertsPerFace = data.face_sizes.data();
  descriptor.vertIndicesPerFace = data.face_vertices.data();
  descriptor.numCreases = static_cast<int>(crease_weights.size());
  descriptor.creaseVertexIndexPairs = crease_pairs.data();
  descriptor.creaseWeights = crease_weights.data();
  descriptor.numCorners = static_cast<int>(corner_weights.size());
  descriptor.cornerVertexIndices = corner_vertices.data();
  descriptor.cornerWeights = corner_weights.data();
  descriptor.numHoles = static_cast<int>(data.holes.size());
  descriptor.holeIndices = data.holes.data();

  Options sdc_options;
  sdc_options.SetVtxBoundaryInterpolation(boundary_rule(options.boundary));
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(descriptor, Factory::Options(scheme_type(options.scheme), sdc_options)));
  if (!refiner) {
    throw Error(Status::invalid_mesh, "mesh: OpenSubdiv could not build its topology from it");
  }
  return refiner;
}

}  // namespace linea::subdiv
