// The parameters of a recorded character line, as the user gave them (degrees, counts, point lists).
#pragma once

#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/distribution.h"

namespace linea::bspline_model {

using Vec3 = bspline::Vec3;

// The numeric values are those of the C enum linea_charline_tangency.
enum class Tangency : int { none = 0, target = 1, limiting = 2, both = 3 };

// One target line and, optionally, the surface line moved onto it.
struct TargetSpec {
  std::vector<Vec3> points;   // open polyline, at least 2 points
  std::vector<Vec3> initial;  // empty: the target is projected onto the surface
};

// Everything linea_charline_params says, kept in the user's own units so that
// what a history hands back is exactly what was given (the core's feature is
// derived from it by solve_of, the same way for the first application and
// for every regeneration).
struct CharlineParams {
  std::vector<TargetSpec> targets;           // the first is params.target
  std::vector<std::vector<Vec3>> limiting;   // closed: the last point repeats the first
  charline::DistributionLaw law = charline::DistributionLaw::arc_length;
  int target_points = 8;
  int limiting_points = 30;
  Tangency tangency = Tangency::none;
  double relaxation = 0.0;
  double adaptive_epsilon = 1e-4;  // 0 turns the adaptive loop off
  int max_steps = 20;
  bool knots_auto = true;
  bool sliding = false;
  double target_accuracy = 0.0;
  double twist_start = 0.0;  // degrees
  double twist_end = 0.0;    // degrees
};

bool operator==(const TargetSpec& a, const TargetSpec& b);
bool operator==(const CharlineParams& a, const CharlineParams& b);

// What the core's solve takes.
struct CharlineSolve {
  charline::CharacterLineFeature feature;
  charline::AdaptiveOptions options;
  int max_refinements = 2;
};

// Throws Error(invalid_argument) "field: ..." naming the field at fault
// ("targets", "targets[1].points", "limiting[0]", "relaxation", "twist_end", ...)
// when a value is out of its range; the geometry itself is checked by the solve.
void check_params(const CharlineParams& params);

// The core's feature for `params` (assumed checked).
CharlineSolve solve_of(const CharlineParams& params);

}  // namespace linea::bspline_model
