// Builds OpenSubdiv topology refiners from Linea's control mesh.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>

#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface_options.h"

namespace linea::subdiv {

namespace Far = OpenSubdiv::Far;

// An unrefined refiner over the arrays (creases, corners and holes included).
// Throws linea::Error when OpenSubdiv rejects the topology.
std::unique_ptr<Far::TopologyRefiner> make_topology_refiner(const mesh::MeshData& data,
                                                            const SurfaceOptions& options);

}  // namespace linea::subdiv
