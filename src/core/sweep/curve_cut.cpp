// Cutting a control mesh along a directrix curve that follows no edge path, so that it runs along edges (SPEC 2.7).
#include "core/sweep/curve_cut.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/subdiv/vec3.h"

namespace linea::sweep {
namespace {

using curves::Vec3;
using subdiv::cross;
using subdiv::dot;

[[noreturn]] void refuse(const std::string& message) {
  throw Error(Status::invalid_argument, "directrix_curve: " + message);
}

uint64_t edge_key(int32_t a, int32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// A place on the curve: a segment and the parameter along it.
struct Cursor {
  std::size_t segment = 0;
  double t = 0.0;
};

bool earlier(const Cursor& a, const Cursor& b) {
  return a.segment < b.segment || (a.segment == b.segment && a.t < b.t);
}

// Where the curve passes an edge (a, b) of `face`: at s along it.
struct Crossing {
  bool found = false;
  int32_t face = -1, a = -1, b = -1;
  double s = 0.0;
  Cursor at;
};

Vec3 unit_face_normal(const mesh::ControlMesh& mesh, int32_t f) {
  const auto& loop = mesh.face(f);
  Vec3 n{0, 0, 0};
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec3& p = mesh.position(loop[k]);
    const Vec3& q = mesh.position(loop[(k + 1) % loop.size()]);
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  const double length = curves::norm(n);
  return length > 0.0 ? curves::scale(n, 1.0 / length) : n;
}

class CurveWalk {
 public:
  CurveWalk(const mesh::ControlMesh& mesh, const curves::Polyline& curve, double tolerance)
      : mesh_(mesh), curve_(curve), tolerance_(tolerance), base_(static_cast<int32_t>(mesh.vertex_count())) {}

  CurveCut run(const CurveEnds& ends);

 private:
  // The first crossing after `from` of the curve with an edge of face f,
  // skipping the edge (skip_a, skip_b) and the edges at `pivot`; kept in
  // `best` when it comes before what `best` holds.
  void first_crossing(int32_t f, int32_t skip_a, int32_t skip_b, int32_t pivot, const Cursor& from,
                      Crossing& best) const;
  // The vertex a crossing puts on the cut: an end of the edge, or a new vertex on it.
  int32_t vertex_at(const Crossing& c);
  int32_t face_across(int32_t f, int32_t a, int32_t b) const;
  void enter(int32_t f);
  void add_to_path(int32_t v);
  mesh::RegionEdit pieces() const;

  const mesh::ControlMesh& mesh_;
  const curves::Polyline& curve_;
  double tolerance_;
  int32_t base_;
  int32_t start_ = -1;
  bool returned_ = false;
  std::vector<int32_t> path_;
  std::unordered_set<int32_t> on_path_;
  std::unordered_set<int32_t> visited_;
  std::vector<int32_t> changed_;  // faces that get a piece or a new vertex, in walk order
  std::unordered_set<int32_t> is_changed_;
  std::unordered_map<int32_t, std::pair<int32_t, int32_t>> split_;  // face -> the two ends of its cut
  std::unordered_map<uint64_t, int32_t> edge_vertex_;               // crossed edge -> its new vertex
  std::vector<Vec3> new_vertices_;
};

void CurveWalk::first_crossing(int32_t f, int32_t skip_a, int32_t skip_b, int32_t pivot, const Cursor& from,
                               Crossing& best) const {
  const auto& loop = mesh_.face(f);
  const std::size_t segments = curve_.segment_count();
  const std::size_t n = curve_.points.size();
  for (std::size_t j = from.segment; j < segments; ++j) {
    if (best.found && best.at.segment < j) return;
    const Vec3& p0 = curve_.points[j];
    const Vec3& p1 = curve_.points[(j + 1) % n];
    bool found_here = false;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
      if (edge_key(a, b) == edge_key(skip_a, skip_b) || a == pivot || b == pivot) continue;
      // The plane through the edge and its faces' mean normal.
      const mesh::EdgeFaces faces = mesh_.edge_faces(a, b);
      Vec3 normal{0, 0, 0};
      for (int32_t i = 0; i < faces.count; ++i) normal = curves::add(normal, unit_face_normal(mesh_, faces.faces[i]));
      const Vec3 along = curves::sub(mesh_.position(b), mesh_.position(a));
      const Vec3 side = cross(along, normal);
      const double side_length = curves::norm(side);
      if (!(side_length > 0.0)) continue;
      const double d0 = dot(curves::sub(p0, mesh_.position(a)), side) / side_length;
      const double d1 = dot(curves::sub(p1, mesh_.position(a)), side) / side_length;
      if ((d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0) || d0 == d1) continue;
      const double t = d0 / (d0 - d1);
      if (j == from.segment && t <= from.t + 1e-12) continue;
      const Vec3 q = curves::lerp(p0, p1, t);
      double s = dot(curves::sub(q, mesh_.position(a)), along) / dot(along, along);
      if (s < -0.05 || s > 1.05) continue;  // past the edge's ends: a neighbour's edge takes it
      s = std::clamp(s, 0.0, 1.0);
      if (curves::distance(q, curves::add_scaled(mesh_.position(a), along, s)) > tolerance_) continue;
      const Cursor at{j, t};
      if (best.found && !earlier(at, best.at)) continue;
      best = {true, f, a, b, s, at};
      found_here = true;
    }
    if (found_here) return;
  }
}

int32_t CurveWalk::vertex_at(const Crossing& c) {
  if (c.s <= cut_vertex_fraction) return c.a;
  if (c.s >= 1.0 - cut_vertex_fraction) return c.b;
  if (mesh_.edge_sharpness(c.a, c.b) > 0.0)
    refuse("the curve crosses the creased edge " + std::to_string(c.a) + "-" + std::to_string(c.b) +
           ", which a cut would split");
  if (!edge_vertex_.emplace(edge_key(c.a, c.b), base_ + static_cast<int32_t>(new_vertices_.size())).second)
    refuse("the curve crosses the edge " + std::to_string(c.a) + "-" + std::to_string(c.b) + " twice");
  const Vec3 along = curves::sub(mesh_.position(c.b), mesh_.position(c.a));
  new_vertices_.push_back(curves::add_scaled(mesh_.position(c.a), along, c.s));
  for (int32_t i = 0; i < 2; ++i) {
    const int32_t f = mesh_.edge_faces(c.a, c.b).faces[static_cast<std::size_t>(i)];
    if (f >= 0 && is_changed_.insert(f).second) changed_.push_back(f);
  }
  return base_ + static_cast<int32_t>(new_vertices_.size()) - 1;
}

int32_t CurveWalk::face_across(int32_t f, int32_t a, int32_t b) const {
  const mesh::EdgeFaces faces = mesh_.edge_faces(a, b);
  if (faces.count < 2)
    refuse("the curve leaves the mesh across the boundary edge " + std::to_string(a) + "-" + std::to_string(b));
  return faces.faces[0] == f ? faces.faces[1] : faces.faces[0];
}

void CurveWalk::enter(int32_t f) {
  if (!visited_.insert(f).second) refuse("the curve crosses face " + std::to_string(f) + " twice");
  if (mesh_.is_hole(f)) refuse("the curve crosses face " + std::to_string(f) + ", a hole");
}

void CurveWalk::add_to_path(int32_t v) {
  if (returned_) refuse("the closed curve passes its start vertex before its end");
  if (curve_.closed && v == start_ && !path_.empty()) {
    returned_ = true;
    return;
  }
  if (!on_path_.insert(v).second) refuse("the curve passes vertex " + std::to_string(v) + " twice");
  path_.push_back(v);
}

mesh::RegionEdit CurveWalk::pieces() const {
  mesh::RegionEdit edit;
  edit.new_vertices = new_vertices_;
  for (int32_t f : changed_) {
    const auto& loop = mesh_.face(f);
    std::vector<int32_t> cut_loop;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      cut_loop.push_back(loop[k]);
      const auto it = edge_vertex_.find(edge_key(loop[k], loop[(k + 1) % loop.size()]));
      if (it != edge_vertex_.end()) cut_loop.push_back(it->second);
    }
    edit.remove_faces.push_back(f);
    const auto split = split_.find(f);
    if (split == split_.end()) {
      edit.new_faces.push_back(std::move(cut_loop));
      continue;
    }
    auto i = static_cast<std::size_t>(std::find(cut_loop.begin(), cut_loop.end(), split->second.first) - cut_loop.begin());
    auto j = static_cast<std::size_t>(std::find(cut_loop.begin(), cut_loop.end(), split->second.second) - cut_loop.begin());
    if (i > j) std::swap(i, j);
    const std::size_t size = cut_loop.size();
    if (j - i == 1 || (i == 0 && j == size - 1)) {  // the cut runs along a piece of the face's edge
      edit.new_faces.push_back(std::move(cut_loop));
      continue;
    }
    edit.new_faces.emplace_back(cut_loop.begin() + static_cast<std::ptrdiff_t>(i),
                                cut_loop.begin() + static_cast<std::ptrdiff_t>(j) + 1);
    std::vector<int32_t> other(cut_loop.begin() + static_cast<std::ptrdiff_t>(j), cut_loop.end());
    other.insert(other.end(), cut_loop.begin(), cut_loop.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    edit.new_faces.push_back(std::move(other));
  }
  return edit;
}

CurveCut CurveWalk::run(const CurveEnds& ends) {
  const Vec3& first = curve_.points.front();
  const Vec3& last = curve_.closed ? first : curve_.points.back();
  start_ = ends.start;
  if (start_ < 0 || curves::distance(mesh_.position(start_), first) > tolerance_)
    refuse("no mesh vertex lies within the tolerance of the curve's start, where a cut would begin");
  const int32_t end = ends.end;
  if (end < 0 || curves::distance(mesh_.position(end), last) > tolerance_)
    refuse("no mesh vertex lies within the tolerance of the curve's end, where a cut would end");
  if (!curve_.closed && end == start_) refuse("the curve starts and ends at the same mesh vertex; mark it closed");

  add_to_path(start_);
  int32_t vertex = start_;                      // the walk stands on a vertex ...
  int32_t face = -1, entry_a = -1, entry_b = -1;  // ... or in a face, entered across an edge
  Cursor at;
  for (;;) {
    Crossing next;
    if (face < 0) {
      for (int32_t f : mesh_.vertex_faces(vertex))
        if (!visited_.count(f)) first_crossing(f, -1, -1, vertex, at, next);
      if (!next.found) {
        if (vertex != end)
          refuse("the cut along the curve ends at vertex " + std::to_string(vertex) + ", not at vertex " +
                 std::to_string(end) + " nearest the curve's end");
        break;
      }
      enter(next.face);
      const int32_t to = vertex_at(next);
      if (to < base_) {
        const auto& loop = mesh_.face(next.face);
        const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), vertex) - loop.begin());
        if (loop[(k + 1) % loop.size()] != to && loop[(k + loop.size() - 1) % loop.size()] != to)
          refuse("the curve runs across face " + std::to_string(next.face) + " from its corner " +
                 std::to_string(vertex) + " to its corner " + std::to_string(to) + " (a diagonal)");
      } else {
        split_[next.face] = {vertex, to};
      }
      add_to_path(to);
      if (to < base_) {
        vertex = to;
      } else {
        face = face_across(next.face, next.a, next.b);
        enter(face);
        entry_a = next.a;
        entry_b = next.b;
      }
    } else {
      first_crossing(face, entry_a, entry_b, -1, at, next);
      const int32_t entry = path_.back();
      if (!next.found) {  // the curve ends in this face: the last piece runs to the end vertex
        const auto& loop = mesh_.face(face);
        if (std::find(loop.begin(), loop.end(), end) == loop.end())
          refuse("the curve ends inside face " + std::to_string(face) + ", of which vertex " + std::to_string(end) +
                 " nearest the curve's end is no corner");
        split_[face] = {entry, end};
        add_to_path(end);
        break;
      }
      const int32_t to = vertex_at(next);
      split_[face] = {entry, to};
      add_to_path(to);
      if (to < base_) {
        vertex = to;
        face = -1;
      } else {
        face = face_across(face, next.a, next.b);
        enter(face);
        entry_a = next.a;
        entry_b = next.b;
      }
    }
    at = next.at;
  }
  if (curve_.closed && !returned_) refuse("the cut along the closed curve does not return to its start");
  if (path_.size() < (curve_.closed ? 3u : 2u)) refuse("the curve crosses too few edges for a cut");
  // Every face cut in two holds a new vertex (the walk leaves a vertex only
  // towards one), so changed_ already lists it.
  CurveCut cut;
  cut.edit = pieces();
  cut.path = path_;
  cut.closed = curve_.closed;
  return cut;
}

}  // namespace

CurveCut cut_along_curve(const mesh::ControlMesh& mesh, const curves::Polyline& curve, double tolerance) {
  if (curve.points.size() < 2) refuse("a curve needs at least 2 points");
  return CurveWalk(mesh, curve, tolerance).run(nearest_curve_ends(mesh, curve));
}

}  // namespace linea::sweep
