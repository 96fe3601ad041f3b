// Checking recorded character-line parameters and turning them into the core's feature.
#include "core/bspline_model/charline_params.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace linea::bspline_model {
namespace {

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw Error(Status::invalid_argument, field + ": " + what);
}

void check_points(const std::vector<Vec3>& points, const std::string& field, std::size_t min_count,
                  const std::string& what) {
  if (points.size() < min_count) bad(field, what);
  for (std::size_t k = 0; k < points.size(); ++k)
    for (double x : points[k])
      if (!std::isfinite(x)) bad(field + "[" + std::to_string(k) + "]", "must be finite");
}

bool target_tangency(Tangency t) { return t == Tangency::target || t == Tangency::both; }

void check_twist(double degrees, const char* field, bool tangency) {
  if (!std::isfinite(degrees) || degrees <= -90.0 || degrees >= 90.0)
    bad(field, "must be a finite angle in (-90, 90) degrees");
  if (degrees != 0.0 && !tangency) bad(field, "turning the tangent plane needs tangency on the target");
}

curves::Polyline polyline(const std::vector<Vec3>& points) {
  curves::Polyline line;
  line.points = points;
  return line;
}

}  // namespace

bool operator==(const TargetSpec& a, const TargetSpec& b) {
  return a.points == b.points && a.initial == b.initial;
}

bool operator==(const CharlineParams& a, const CharlineParams& b) {
  return a.targets == b.targets && a.limiting == b.limiting && a.law == b.law &&
         a.target_points == b.target_points && a.limiting_points == b.limiting_points &&
         a.tangency == b.tangency && a.relaxation == b.relaxation &&
         a.adaptive_epsilon == b.adaptive_epsilon && a.max_steps == b.max_steps &&
         a.knots_auto == b.knots_auto && a.sliding == b.sliding &&
         a.target_accuracy == b.target_accuracy && a.twist_start == b.twist_start &&
         a.twist_end == b.twist_end;
}

void check_params(const CharlineParams& p) {
  if (p.targets.empty()) bad("targets", "a character line needs a target line");
  if (p.targets.size() > 1001) bad("targets", "at most 1001 target lines");
  for (std::size_t k = 0; k < p.targets.size(); ++k) {
    const std::string name = "targets[" + std::to_string(k) + "]";
    check_points(p.targets[k].points, name + ".points", 2, "a target line needs at least 2 points");
    if (!p.targets[k].initial.empty())
      check_points(p.targets[k].initial, name + ".initial", 2, "an initial line needs at least 2 points");
  }
  if (p.limiting.empty()) bad("limiting", "a character line needs a limiting line");
  if (p.limiting.size() > 1001) bad("limiting", "at most 1001 limiting lines");
  for (std::size_t k = 0; k < p.limiting.size(); ++k)
    check_points(p.limiting[k], "limiting[" + std::to_string(k) + "]", 4,
                 "a closed limiting line needs at least 3 points and the repeated first point");
  if (p.target_points < 2 || p.target_points > 100000) bad("target_points", "must be in 2..100000");
  if (p.limiting_points < 3 || p.limiting_points > 100000) bad("limiting_points", "must be in 3..100000");
  if (!std::isfinite(p.relaxation) || p.relaxation < 0.0 || p.relaxation >= 0.5)
    bad("relaxation", "must be in [0, 0.5)");
  if (!std::isfinite(p.adaptive_epsilon) || p.adaptive_epsilon < 0.0)
    bad("adaptive_epsilon", "must be a finite number >= 0");
  if (p.max_steps < 0 || p.max_steps > 1000) bad("max_steps", "must be in 0..1000");
  if (!std::isfinite(p.target_accuracy) || p.target_accuracy < 0.0)
    bad("target_accuracy", "must be a finite number >= 0 (0: use target_points)");
  check_twist(p.twist_start, "twist_start", target_tangency(p.tangency));
  check_twist(p.twist_end, "twist_end", target_tangency(p.tangency));
}

CharlineSolve solve_of(const CharlineParams& p) {
  const double radians = std::acos(-1.0) / 180.0;
  charline::TargetLine settings;
  settings.law = p.law;
  settings.count = p.target_points;
  settings.accuracy = p.target_accuracy;
  settings.condition = target_tangency(p.tangency) ? charline::Condition::position_tangency
                                                   : charline::Condition::position;
  settings.relaxation = p.relaxation;
  settings.sliding = p.sliding;
  settings.twist_start = p.twist_start * radians;
  settings.twist_end = p.twist_end * radians;

  CharlineSolve s;
  for (const TargetSpec& t : p.targets) {
    charline::TargetLine line = settings;
    line.target = polyline(t.points);
    if (!t.initial.empty()) line.initial = polyline(t.initial);
    s.feature.targets.push_back(std::move(line));
  }
  charline::LimitingLine limiting;
  limiting.law = p.law;
  limiting.count = p.limiting_points;
  limiting.tangency = p.tangency == Tangency::limiting || p.tangency == Tangency::both;
  for (std::size_t k = 0; k < p.limiting.size(); ++k) {
    charline::LimitingLine line = limiting;
    line.line = polyline(p.limiting[k]);
    if (k == 0)
      s.feature.limiting = std::move(line);
    else
      s.feature.extra_limiting.push_back(std::move(line));
  }
  if (p.adaptive_epsilon > 0.0) {
    s.options.epsilon_max = p.adaptive_epsilon;
    s.options.max_steps = p.max_steps;
  } else {
    s.options.max_steps = 0;
  }
  s.max_refinements = p.knots_auto ? 2 : 0;
  return s;
}

}  // namespace linea::bspline_model
