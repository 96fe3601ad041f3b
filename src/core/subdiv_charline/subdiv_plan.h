// The character-line feature on a control mesh: constraint points on the limit surface, area, fixed nodes.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/charline/character_line.h"
#include "core/curves/polyline.h"
#include "core/mesh/mesh_data.h"
#include "core/subdiv_charline/limit_projection.h"
#include "core/subdiv_charline/limit_stencils.h"
#include "core/subdiv_charline/solve_footprint.h"

namespace linea::subdiv_charline {

// A constraint point: where on the original limit surface, where it must go.
struct SubdivPoint {
  double fraction = 0.0;  // arc-length fraction along the line
  FacePoint where;
  Vec3 target{};
  bool tangency = false;
  Vec3 normal{};  // of the tangency plane
};

struct SubdivLine {
  std::string name;  // "target 0", "limiting"
  bool limiting = false;
  curves::Polyline geometry;
  std::optional<curves::Polyline> initial;
  std::vector<SubdivPoint> points;  // sorted by fraction
};

// One limiting line's region: inside the projected limiting polygon seen
// along its mean normal (Newell's), and within the polygon's radius of its
// mean plane, which keeps the far side of a closed or folded surface out.
struct AreaPolygon {
  Vec3 centre{}, normal{}, axis_u{}, axis_v{};
  double radius = 0.0;
  std::vector<std::array<double, 2>> polygon;  // in (axis_u, axis_v) coordinates
  bool contains(const Vec3& point) const;
};

// The deformation area: inside an odd number of the limiting lines'
// regions (even-odd rule: a line inside another cuts a hole, disjoint
// lines bound separate areas).
struct AreaTest {
  std::vector<AreaPolygon> parts;  // limiting, then extra_limiting in order
  bool contains(const Vec3& point) const;
};

struct SubdivPlan {
  std::vector<SubdivLine> lines;  // the targets, then the limiting lines
  AreaTest area;
  std::vector<bool> fixed;        // per control vertex
  double diagonal = 0.0;          // of the original control mesh's bounding box
};

// The surface the feature is planned on: stencils, and the projector over
// the original positions.
struct LimitModel {
  LimitModel(const mesh::MeshData& data, const subdiv::SurfaceOptions& options);
  mesh::MeshData data;
  LimitStencils stencils;
  LimitProjector original;
};

// Validates `feature` (its topology and border_rows do not apply to a mesh
// and must stay at their defaults) and plans it: the points of every line
// projected onto the original limit surface, the area, and the fixed
// nodes: a control vertex stays free when its limit-stencil weight exceeds
// feature.influence_threshold at some sample of the area (0 = the binary
// support test). Errors: Error(invalid_argument) with the B-spline
// variant's parameter names ("targets[K].target: ...", "limiting.line: ..."
// also when a point is farther than 5% of the diagonal from the limit
// surface, "limiting.count: ...", the same for "extra_limiting[K].line" /
// ".count", "force_density: ...", ...).
// With `footprint`, the diagonal, a ball round each limiting line's region
// and the faces with a support-test sample in the area are added to it.
SubdivPlan plan_subdiv_feature(const LimitModel& model, const charline::CharacterLineFeature& feature,
                               SolveFootprint* footprint = nullptr);

// The diagonal of the bounding box of `positions` (3 doubles per point).
double bounding_diagonal(const std::vector<double>& positions);

// The constraint point at `fraction` of `line`, found like the planned ones.
SubdivPoint plan_subdiv_point(const LimitModel& model, const SubdivLine& line, double fraction,
                              bool tangency);

// The original limit surface's point under the line at `fraction`: the
// target itself for a target line, the projection for a limiting line.
Vec3 line_reference(const LimitModel& model, const SubdivLine& line, double fraction);

}  // namespace linea::subdiv_charline
