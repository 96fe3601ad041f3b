// The copies of the section placed, scaled and mitred along the directrix (SPEC 2.5 steps 3-5).
#pragma once

#include <vector>

#include "core/curves/polyline.h"
#include "core/sweep/scaling.h"
#include "core/sweep/section_frame.h"

namespace linea::sweep {

// The frame of the surface at one directrix vertex: {v_i, T_i, N_i, T_i x N_i}.
struct DirectrixFrame {
  Vec3 origin;   // v_i
  Vec3 across;   // T_i = b_i x N_i (N_i the surface normal), unit, tangent: the section's X'
  Vec3 normal;   // N_i, unit (negated for intrusions): the section's Y'
  Vec3 along;    // T_i x N_i (N_i the surface normal): the section plane's normal Z'
  double turn;   // phi_i: angle between the incoming and outgoing edges in the tangent plane
  // The stretch along X' that keeps the limit surface's width through
  // corners: 1 on a straight stretch and at open ends, about 1.146 at an
  // isolated right angle (see directrix_frames), capped at max_mitre.
  double mitre;
};

// The largest stretch applied (and 1 / max_mitre the smallest), so that
// sharp reversals keep the copies inside the directrix's neighbourhood.
inline constexpr double max_mitre = 2.0;

// Frames at every directrix vertex (the closing vertex of a closed d not
// repeated). `normals` are the surface normals at those vertices; b_i is the
// unit bisector of the incoming and outgoing edge directions projected on
// the tangent plane (the single edge's direction at an open end). The
// stretches s_i solve, along the whole of d, for the width of the limit
// surface: each section end's limit lies half the width from d's limit.
std::vector<DirectrixFrame> directrix_frames(const curves::Polyline& directrix,
                                             const std::vector<Vec3>& normals, bool intrusion);

// Copy i of the section: the profile scaled by scales[i] (width also by the
// frame's mitre) with O' on v_i, X' on T_i and Y' on N_i. S0 lies on the
// -T side (left of d's direction seen from +N), Sm-1 on the +T side.
std::vector<std::vector<Vec3>> place_section_copies(const SectionProfile& profile,
                                                    const std::vector<DirectrixFrame>& frames,
                                                    const std::vector<SectionScale>& scales);

}  // namespace linea::sweep
