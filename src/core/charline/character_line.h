// The character-line feature: target and limiting lines as FDM constraints and fixed nodes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/distribution.h"
#include "core/curves/polyline.h"
#include "core/fdm/bar_network.h"
#include "core/fdm/constraints.h"
#include "core/fdm/influence.h"

namespace linea::charline {

enum class Condition {
  position,           // P(u, v) = target point
  position_tangency,  // and the tangent plane contains the target's tangent (seed §4.2.1)
};

// Where a sliding line's parametric point settled in a previous solve.
struct SlidPoint {
  double fraction = 0.0;  // arc-length fraction along the target
  double u = 0.0;
  double v = 0.0;
};

// A 3D line the deformed surface must contain.
struct TargetLine {
  curves::Polyline target;  // open
  // Which surface points move onto the target, paired by arc-length
  // fraction; without it the target's points are projected onto the surface.
  std::optional<curves::Polyline> initial;
  DistributionLaw law = DistributionLaw::arc_length;
  int count = 8;
  // > 0: the count follows from this accuracy instead (distribute_to_accuracy:
  // intervals are bisected until every chord is within accuracy x the control
  // net's bounding-box diagonal of the target); 0: `count` points.
  double accuracy = 0.0;
  Condition condition = Condition::position;
  // No tangency on the first and last `relaxation` fraction of the points
  // (seed Fig. 6: a smooth blend where the line runs out), in [0, 0.5).
  double relaxation = 0.0;
  // Sliding parametric points (SPEC §3.5): the surface must pass through each
  // target point, anywhere; the point's (u, v) is only where the search
  // starts. Each point is held on the plane through its target with the
  // original surface normal at (u, v), and apply_sliding_character_line
  // re-projects the targets onto the deformed surface between solves.
  bool sliding = false;
  // Where the previous solve put a sliding line (sorted by fraction): its
  // parametric points are interpolated from here instead of found by
  // projection. Filled by apply_sliding_character_line; empty by default.
  std::vector<SlidPoint> slid;
  // Tangent-plane evolution law (SPEC §3.5): the tangency plane's normal is
  // rotated about the line's tangent by an angle (radians, in (-pi/2, pi/2))
  // that varies linearly in arc length from twist_start at the first point to
  // twist_end at the last. Needs Condition::position_tangency.
  double twist_start = 0.0;
  double twist_end = 0.0;
};

// A closed line on (or near) the surface bounding the deformation area: its
// points stay where they are on the original surface. With several limiting
// lines the area is the region inside an odd number of them (even-odd rule):
// a line inside another cuts a hole, disjoint lines bound separate areas.
struct LimitingLine {
  curves::Polyline line;  // closed (or open with the last point equal to the first)
  DistributionLaw law = DistributionLaw::arc_length;
  int count = 30;
  bool tangency = false;  // also keep the original tangent plane
};

struct CharacterLineFeature {
  std::vector<TargetLine> targets;
  LimitingLine limiting;                    // the first limiting line
  std::vector<LimitingLine> extra_limiting;  // more limiting lines (holes, other areas)
  fdm::Topology topology = fdm::Topology::grid;
  double force_density = 1.0;
  // fdm::fixed_outside_polygon's threshold: 0 = the exact support test.
  double influence_threshold = 0.0;
  int border_rows = 0;  // also fix this many rows at the net's border (0 = none)
};

// One constraint point of a line: where on the surface (u, v), where it
// must go (target), and the line's direction there.
struct PlannedPoint {
  double fraction = 0.0;  // arc-length fraction along the line
  double u = 0.0;
  double v = 0.0;
  Vec3 target{};
  Vec3 tangent{};
  bool tangency = false;
  Vec3 normal{};  // the tangency plane's normal (only when tangency), twist included
  // Sliding lines: the original surface's unit normal at (u, v); the point is
  // held on the plane through `target` with this normal.
  Vec3 slide_normal{};
};

// A line with its constraint points sorted by fraction.
struct PlannedLine {
  std::string name;  // "target 0", "limiting", "limiting 1" (extra_limiting[0]), ...
  bool limiting = false;
  curves::Polyline geometry;                // what the deformed surface must contain
  std::optional<curves::Polyline> initial;  // target lines only
  Condition condition = Condition::position;
  bool sliding = false;          // TargetLine::sliding
  std::vector<SlidPoint> slid;   // TargetLine::slid
  double twist_start = 0.0;      // TargetLine::twist_start, radians
  double twist_end = 0.0;        // TargetLine::twist_end, radians
  std::vector<PlannedPoint> points;
};

// Everything the solve needs, validated.
struct FeaturePlan {
  std::vector<PlannedLine> lines;  // the targets in order, then the limiting lines
  fdm::ParamArea area;             // every limiting line's (u, v) polygon, in order
  std::vector<bool> fixed;            // per control point
};

// Validates the feature against the surface and plans it. Errors (nothing
// is changed, the inputs are const): Error(invalid_argument) naming the
// parameter: "targets: ..." (none), "targets[K].target: ..." (fewer than 2
// points, non-finite, zero length, or a constraint point outside the
// area: inside an odd number of the limiting lines), "targets[K].initial: ...", "targets[K].count: ...",
// "targets[K].accuracy: ..." (not finite, < 0, or needing more than
// max_accuracy_points), "targets[K].twist_start: ..." / "twist_end: ..."
// (not finite, |angle| >= pi/2, or a twist without tangency),
// "targets[K].slid: ..." (not sorted by fraction or not finite),
// "targets[K].relaxation: ...", "limiting.line: ..." (not closed, fewer than
// 3 points, non-finite, zero length), "limiting.count: ...", the same for
// "extra_limiting[K].line: ..." / "extra_limiting[K].count: ...",
// "influence_threshold: ...", "border_rows: ...", "force_density: ...".
FeaturePlan plan_feature(const bspline::BSplineSurface& surface,
                         const CharacterLineFeature& feature);

// The most points an accuracy may ask for on one line.
constexpr int max_accuracy_points = 100000;

// The twist angle of `line` at arc-length fraction `fraction` (linear law).
double twist_at(const PlannedLine& line, double fraction);

class ProjectionSeeds;

// The constraint point of `line` at arc-length fraction `fraction`, found
// the same way plan_feature finds the others (used by the adaptive loop).
// `seeds`, when given, is the projection seed grid of `surface` (kept by
// callers that plan many points on it; the result is the same).
PlannedPoint plan_point(const bspline::BSplineSurface& surface, const PlannedLine& line,
                        double fraction, bool tangency, const ProjectionSeeds* seeds = nullptr);

// The bar network with the plan's fixed nodes.
fdm::BarNetwork build_network(const bspline::BSplineSurface& surface,
                              const CharacterLineFeature& feature, const FeaturePlan& plan);

// Every planned point as constraints, named "target 0, point 3": a position
// (on_plane through the target with slide_normal for a sliding line), plus a
// tangency where the point has one.
fdm::ConstraintSet build_constraints(const FeaturePlan& plan);

// Even-odd rule point-in-polygon in (u, v).
bool inside_polygon(const std::vector<fdm::ParamPoint>& polygon, double u, double v);

}  // namespace linea::charline
