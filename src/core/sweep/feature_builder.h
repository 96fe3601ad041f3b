// The feature mesh Mf and its gluing into the cut directrix 1-ring, as one local region edit (SPEC 2.5-2.6).
#pragma once

#include <string>
#include <vector>

#include "core/error.h"

#include "core/mesh/control_mesh.h"
#include "core/mesh/region_edit.h"
#include "core/sweep/diagnostic.h"
#include "core/sweep/feature_params.h"
#include "core/sweep/ring_widening.h"

namespace linea::sweep {

struct FeatureEdit {
  mesh::RegionEdit edit;
  std::size_t influence_faces = 0;     // faces of the influence area that are replaced
  int32_t influence_rings = 1;         // 1: the directrix 1-ring; k: widened to the k-ring
  std::size_t section_points = 0;      // m: rows of Mf
  std::size_t directrix_vertices = 0;  // n: columns of Mf
};

// A feature the construction cannot build, as the diagnostic a stylist sees.
class FeatureBuildError : public Error {
 public:
  FeatureBuildError(DiagnosticCode code, const std::string& parameter, const std::string& message)
      : Error(Status::invalid_argument, parameter + ": " + message), diagnostic_{code, parameter, message} {}
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

// Builds the edit for a feature whose parameters passed check_feature (boss
// and pocket: build_region_sweep_edit, region_sweep.h). For a rib, groove,
// bump or cavity: `normals` are the surface normals at the directrix vertices
// (in the order of the normalised path). The m x n feature mesh replaces the
// directrix: each directrix vertex is split into the snapped section ends
// (the left and right sides of its fan take one each), the section copies
// become quads between them, full-size open ends close with a fan of
// triangles to the anchor Pa, vanishing ends collapse onto the endpoint, and
// a 1-ring quad made concave is split in two triangles. When the section
// is wider than the 1-ring (a face of the ring would turn over) and `reach`
// is widened, the influence area widens ring by ring (ring_widening.h):
// the ends land on the faces beyond the 1-ring and the ring vertices they
// pass move outward, with the same topology. Throws FeatureBuildError when the
// section is wider than the ring allowed (section_wider_than_ring, naming
// `section`) or the cut cannot be made (an end on the boundary, no anchor),
// naming the directrix vertex.
FeatureEdit build_feature_edit(const mesh::ControlMesh& mesh, const FeatureParams& params,
                               const std::vector<Vec3>& normals, RingReach reach = RingReach::one_ring);

}  // namespace linea::sweep
