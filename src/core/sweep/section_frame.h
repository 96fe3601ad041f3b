// The section's local frame {O', X', Y', Z'} (SPEC 2.5 step 2) and its 2D profile in that frame.
#pragma once

#include <array>
#include <vector>

#include "core/curves/vec3_ops.h"

namespace linea::sweep {

using curves::Vec3;
using Vec2 = std::array<double, 2>;

// How the frame was found; every kind gives finite, orthonormal, right-handed axes.
enum class FrameKind {
  regular,      // SPEC 2.5: chord S0 -> Sm-1 and the best-fit plane's normal
  collinear,    // all points on the chord: the plane is chosen (see section_frame)
  closed_loop,  // S0 == Sm-1 (a boss/pocket loop): centroid and principal axes
  point,        // no points, or all points equal: the world axes
};

struct SectionFrame {
  Vec3 origin{0.0, 0.0, 0.0};  // O'
  Vec3 x_axis{1.0, 0.0, 0.0};  // X': width, from S0 towards Sm-1
  Vec3 y_axis{0.0, 1.0, 0.0};  // Y': height, the side the profile bulges to
  Vec3 z_axis{0.0, 0.0, 1.0};  // Z': the section plane's normal, X' x Y'
  FrameKind kind = FrameKind::point;
};

// Relative tolerance (times the section's bounding-box diagonal) below which
// points count as on the chord (collinear) or the chord as zero (closed loop).
// Looser than round-off on purpose: a plane through nearly collinear points
// is numerically meaningless, and the eigenvectors of such a covariance are noise.
inline constexpr double frame_degeneracy_tolerance = 1e-9;
inline constexpr double frame_collinearity_tolerance = 1e-6;

// SPEC 2.5 step 2 for the control points S0..Sm-1: O' = (S0 + Sm-1) / 2,
// X' = unit(Sm-1 - S0), Z' = the normal of the best-fit plane containing the
// chord (the section plane when it is planar), Y' = Z' x X', with Z' (and so
// Y') flipped so that the profile bulges towards +Y': the signed area between
// the profile and its chord, measured in the (X', Y') plane, is positive
// (ties: the first point farthest from the chord decides). Degenerate
// sections still give a usable frame, never NaN:
// - collinear: the plane is the one containing the line and the world axis
//   least aligned with it (ties prefer z, then y, then x), so a section along
//   x gets Y' = +z, and one along z gets Y' = +y; Y' points to that axis's side;
// - closed loop (`closed`, or S0 == Sm-1; a boss/pocket section): O' = the
//   centroid (a repeated closing point counted once), X' = the principal
//   axis, Z' = the best-fit normal, each signed so that its largest world
//   component is positive (no bulge to orient by: the construction of a
//   boss/pocket will orient Z' by the surface);
// - a single point (or none): O' = that point (or 0) and the world axes.
SectionFrame section_frame(const std::vector<Vec3>& points, bool closed = false);

// Coordinates of p in the frame: x along X', y along Y' (the out-of-plane
// part along Z' is dropped; the section is planar).
Vec2 to_frame(const SectionFrame& frame, const Vec3& p);
// The point at frame coordinates (x, y).
Vec3 from_frame(const SectionFrame& frame, const Vec2& q);

// The section as a 2D profile in its own frame: what later steps scale and
// map onto each directrix frame. For an open section S0 = (-width/2, 0) and
// Sm-1 = (width/2, 0); height is the largest y (>= 0 by the bulge rule). A
// closed loop has width 0 (it has no chord) and its points around O'.
struct SectionProfile {
  SectionFrame frame;
  std::vector<Vec2> points;
  double width = 0.0;   // |Sm-1 - S0| (0 for a closed loop)
  double height = 0.0;  // max y over the points
};

SectionProfile section_profile(const std::vector<Vec3>& points, bool closed = false);

}  // namespace linea::sweep
