// Boss and pocket: the region a closed section encloses on the surface, swept along a curve in space (SPEC 2.1).
#pragma once

#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/sweep/feature_builder.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

// The part of the mesh a closed section encloses.
struct SectionRegion {
  // The closed edge loop the section snaps onto, ordered so that the region's
  // faces hold the directed edges loop[k] -> loop[k + 1] (the region lies on
  // the loop's left, seen from the surface's outer side).
  std::vector<int32_t> loop;
  std::vector<int32_t> faces;     // inside the loop
  std::vector<int32_t> interior;  // vertices of those faces not on the loop
};

// Relative snapping tolerance of a boss/pocket section: its points may lie
// this fraction of the section's bounding-box diagonal away from the edge loop.
inline constexpr double section_snap_tolerance = 0.1;

// Snaps the closed section onto an edge loop and finds the side it encloses:
// the side that closes up without reaching the mesh boundary (the smaller
// one on a closed surface; the search stops as soon as one side is done, so
// its cost follows the region). Throws FeatureBuildError on "section" when
// no edge loop follows the section or the loop encloses no region.
SectionRegion section_region(const mesh::ControlMesh& mesh, const SectionParams& section);

// The edit for a boss or pocket whose parameters passed check_feature. The
// loop stays where it is; copy j of the outline (j >= 1, one per point of the
// directrix curve d) is the loop moved by d(j) - d(0) and scaled about its
// centroid by the width factor alpha * sf(t_j) (the normal part of the move
// by the height factor); walls of quads join consecutive copies, and the
// region's faces and interior vertices move onto the last copy (the top of a
// boss, the floor of a pocket), scaled alike. The curve's part along the
// region's normal is mirrored, if needed, to the class's side: out of the
// surface for a boss, into it for a pocket, whichever side it was drawn on.
// Throws FeatureBuildError when the curve ends on the surface or the scale
// collapses the outline.
FeatureEdit build_region_sweep_edit(const mesh::ControlMesh& mesh, const FeatureParams& params,
                                    SectionRegion& region);

}  // namespace linea::sweep
