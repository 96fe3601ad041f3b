// Snapping a directrix given as a curve near the surface onto a path of control-mesh edges (SPEC 2.7).
#include "core/sweep/curve_snapping.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace linea::sweep {
namespace {

[[noreturn]] void refuse(const std::string& message) {
  throw Error(Status::invalid_argument, "directrix_curve: " + message);
}

// Dijkstra over edges, visiting only vertices within `tolerance` of `curve`
// and not in `avoid`; the path from `from` to `to`, both included.
std::vector<int32_t> path_in_tube(const mesh::ControlMesh& mesh, const curves::Polyline& curve,
                                  double tolerance, int32_t from, int32_t to,
                                  const std::vector<int32_t>& avoid) {
  std::unordered_map<int32_t, double> cost;
  std::unordered_map<int32_t, int32_t> previous;
  using Entry = std::pair<double, int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  cost[from] = 0.0;
  queue.push({0.0, from});
  while (!queue.empty()) {
    const auto [c, v] = queue.top();
    queue.pop();
    if (c > cost[v]) continue;
    if (v == to) break;
    for (int32_t w : mesh.neighbours(v)) {
      if (w != to && std::find(avoid.begin(), avoid.end(), w) != avoid.end()) continue;
      if (curves::closest_point(curve, mesh.position(w)).distance > tolerance) continue;
      const double next = c + curves::distance(mesh.position(v), mesh.position(w));
      const auto it = cost.find(w);
      if (it == cost.end() || next < it->second) {
        cost[w] = next;
        previous[w] = v;
        queue.push({next, w});
      }
    }
  }
  if (!cost.count(to)) return {};
  std::vector<int32_t> path{to};
  while (path.back() != from) path.push_back(previous[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

// The mesh vertex nearest a point half way round a closed curve, other than
// `start` and within `tolerance`, or -1. The point exactly half way may fall in
// the middle of a long edge of an outline drawn through mesh vertices, so the
// curve's own points on either side of it are tried too.
int32_t half_way_vertex(const mesh::ControlMesh& mesh, const curves::Polyline& curve, int32_t start,
                        double tolerance) {
  const double half = 0.5 * curves::length(curve);
  std::vector<Vec3> candidates{curves::point_at_length(curve, half)};
  double along = 0.0;
  for (std::size_t i = 1; i < curve.points.size(); ++i) {
    const double next = along + curves::distance(curve.points[i - 1], curve.points[i]);
    if (along <= half && half <= next) {
      candidates.push_back(curve.points[i - 1]);
      candidates.push_back(curve.points[i]);
      break;
    }
    along = next;
  }
  int32_t best = -1;
  double best_distance = tolerance;
  for (const Vec3& p : candidates) {
    const int32_t v = mesh.nearest_vertex(p);
    if (v < 0 || v == start) continue;
    const double d = curves::distance(mesh.position(v), p);
    if (d <= best_distance) {
      best = v;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace

std::string curve_snapping_problem(const curves::Polyline& curve, double tolerance) {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return "the snapping tolerance must be a positive number";
  if (curve.points.size() < 2) return "a curve needs at least 2 points";
  for (const auto& p : curve.points)
    if (!curves::is_finite(p)) return "a point of the curve is not finite";
  return {};
}

CurveEnds nearest_curve_ends(const mesh::ControlMesh& mesh, const curves::Polyline& curve) {
  CurveEnds ends;
  if (curve.points.empty()) return ends;
  // The mesh's grid answers from the cells round each end, so snapping and
  // cutting a curve cost what lies along it, not the mesh.
  ends.start = mesh.nearest_vertex(curve.points.front());
  ends.end = curve.closed ? ends.start : mesh.nearest_vertex(curve.points.back());
  return ends;
}

SnappedPath snap_curve_to_edges(const mesh::ControlMesh& mesh, const curves::Polyline& curve,
                                double tolerance) {
  const std::string problem = curve_snapping_problem(curve, tolerance);
  if (!problem.empty()) refuse(problem);
  const CurveEnds ends = nearest_curve_ends(mesh, curve);
  SnappedPath snapped;
  snapped.closed = curve.closed;
  const int32_t start = ends.start;
  if (start < 0 || curves::distance(mesh.position(start), curve.points.front()) > tolerance)
    refuse("no mesh vertex lies within the tolerance of the curve's start");
  if (!curve.closed) {
    const int32_t end = ends.end;
    if (curves::distance(mesh.position(end), curve.points.back()) > tolerance)
      refuse("no mesh vertex lies within the tolerance of the curve's end");
    if (end == start) refuse("the curve starts and ends at the same mesh vertex; mark it closed");
    snapped.vertices = path_in_tube(mesh, curve, tolerance, start, end, {});
  } else {
    // Out to a vertex half way round, then back avoiding the way out.
    const int32_t middle = half_way_vertex(mesh, curve, start, tolerance);
    if (middle < 0) refuse("the closed curve is too small for the mesh or too far from it");
    std::vector<int32_t> out = path_in_tube(mesh, curve, tolerance, start, middle, {});
    std::vector<int32_t> back;
    if (!out.empty()) {
      const std::vector<int32_t> avoid(out.begin() + 1, out.end() - 1);
      back = path_in_tube(mesh, curve, tolerance, middle, start, avoid);
    }
    if (!back.empty()) {
      snapped.vertices = out;
      snapped.vertices.insert(snapped.vertices.end(), back.begin() + 1, back.end() - 1);
    }
  }
  if (snapped.vertices.size() < 2) {
    refuse("no path of mesh edges stays within " + std::to_string(tolerance) + " of the curve");
  }
  for (int32_t v : snapped.vertices)
    snapped.max_distance = std::max(snapped.max_distance, curves::closest_point(curve, mesh.position(v)).distance);
  return snapped;
}

}  // namespace linea::sweep
