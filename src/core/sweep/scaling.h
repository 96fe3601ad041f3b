// The scaling function sf of a sweep (SPEC 2.2) by arc length, and the section scale it gives.
#pragma once

#include <vector>

#include "core/curves/polyline.h"
#include "core/sweep/feature_params.h"

namespace linea::sweep {

// sf of one behaviour as a piecewise-linear function of the arc length l
// along the directrix (never of a curve parameter):
//   constant  sf = k
//   monotone  sf = k0 + (k1 - k0) * l / L
//   mixed     each portion is constant (its k0) or monotone, linear in arc
//             length from k0 at its start vertex to k1 at its end (the next
//             portion's start, d's last vertex, or d(0) again when closed).
// This is the behaviour's own law; the class rule of bump/cavity (the ends
// vanish) is applied by scale_at_vertices, not here.
class ScaleFunction {
 public:
  // `vertex_lengths` are the cumulative arc lengths of the directrix
  // (curves::cumulative_lengths: one per vertex, plus the total when closed).
  // Throws Error(invalid_argument) for portions the checks would refuse
  // (missing, unordered, not starting at 0, off the path): run check_feature first.
  ScaleFunction(const ScalingParams& scaling, const std::vector<double>& vertex_lengths,
                bool closed);

  double total_length() const { return total_length_; }
  // sf at arc length l from d(0), clamped to [0, L].
  double at_length(double l) const;
  // sf at normalised arc length t = l / L in [0, 1].
  double at(double t) const { return at_length(t * total_length_); }

 private:
  struct Piece {
    double l0, l1;  // arc-length range
    double v0, v1;  // values at its ends
  };
  std::vector<Piece> pieces_;
  double total_length_ = 0.0;
};

// Normalised arc length t_i = l_i / L at each vertex (0 everywhere when L = 0);
// a closed polyline's closing vertex is not repeated.
std::vector<double> arc_length_parameters(const curves::Polyline& directrix);

// sf at each directrix vertex (the closing vertex of a closed d not repeated),
// computed from the vertices' positions. Class rule: bump and cavity vanish at
// both ends, so on an open d their first and last values are forced to 0
// whatever the behaviour gives there (the end sections collapse onto the
// directrix endpoints, SPEC 2.5 step 7) while the interior follows the
// behaviour: a constant bump is k inside and 0 at both ends; a mixed bump
// whose portions start and end at 0 shrinks gradually instead.
std::vector<double> scale_at_vertices(const FeatureParams& params,
                                      const curves::Polyline& directrix);

// The factors one copy of the section is scaled by, along X' (width) and Y' (height).
struct SectionScale {
  double width = 1.0;
  double height = 1.0;
};

// alpha * sf in each dimension sf scales, alpha alone in the others.
SectionScale section_scale(const ScalingParams& scaling, double sf);

// section_scale at every directrix vertex; the vanishing ends of a bump or
// cavity are {0, 0} (a point) even when a dimension is not scaled by sf.
std::vector<SectionScale> section_scales_at_vertices(const FeatureParams& params,
                                                     const curves::Polyline& directrix);

}  // namespace linea::sweep
