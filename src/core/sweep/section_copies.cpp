// The copies of the section placed, scaled and mitred along the directrix (SPEC 2.5 steps 3-5).
#include "core/sweep/section_copies.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/subdiv/vec3.h"

namespace linea::sweep {
namespace {

using curves::add_scaled;
using curves::norm;
using curves::scale;
using curves::sub;
using subdiv::cross;
using subdiv::dot;
using subdiv::normalized;

// The part of `d` in the tangent plane of unit normal `n`, unit length (or zero).
Vec3 tangential(const Vec3& d, const Vec3& n) { return normalized(add_scaled(d, n, -dot(d, n))); }

// Any unit vector perpendicular to `n`, for a directrix edge along the normal.
Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 axis = std::fabs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalized(cross(n, axis));
}

// The stretches s_i along X' that keep the limit surface's width through
// corners (SPEC 2.5 step 5). Across a regular strip Catmull-Clark's limit
// averages neighbouring copies along d with weights (1, 4, 1) / 6, so the
// section end of copy i reaches, across d at v_i, h (s_{i-1} c_{i-1,i} +
// 4 s_i + s_{i+1} c_{i,i+1}) / 6, with c the cosine between neighbouring
// across axes and h the half width. Asking for h at every vertex gives a
// diagonally dominant tridiagonal system (cyclic on a closed d), solved by
// Gauss-Seidel; open ends keep s = 1 (they close onto the surface). The
// plain mitre 1 / cos(phi / 2) keeps the control polygon's width instead,
// and its limit is about 18 % too wide at a right angle.
void solve_limit_stretches(std::vector<DirectrixFrame>& frames, bool closed) {
  const std::size_t n = frames.size();
  if (n < 3) return;
  const std::size_t first = closed ? 0 : 1, last = closed ? n : n - 1;
  for (int sweep = 0; sweep < 60; ++sweep) {
    for (std::size_t i = first; i < last; ++i) {
      const DirectrixFrame& before = frames[(i + n - 1) % n];
      const DirectrixFrame& after = frames[(i + 1) % n];
      const double pull = before.mitre * dot(before.across, frames[i].across) +
                          after.mitre * dot(after.across, frames[i].across);
      frames[i].mitre = std::clamp((6.0 - pull) / 4.0, 1.0 / max_mitre, max_mitre);
    }
  }
}

}  // namespace

std::vector<DirectrixFrame> directrix_frames(const curves::Polyline& directrix,
                                             const std::vector<Vec3>& normals, bool intrusion) {
  const auto& p = directrix.points;
  const std::size_t n = p.size();
  if (normals.size() != n) {
    throw Error(Status::internal_error, "directrix_frames: one normal per directrix vertex needed");
  }
  std::vector<DirectrixFrame> frames(n);
  for (std::size_t i = 0; i < n; ++i) {
    DirectrixFrame& f = frames[i];
    f.origin = p[i];
    // The width axis comes from the surface's own normal, so that S0 lands on
    // the same side of d for an intrusion as for an extrusion: the side the
    // remesh glues it to. Only the height direction flips.
    const Vec3 surface_normal = normalized(normals[i]);
    f.normal = intrusion ? scale(surface_normal, -1.0) : surface_normal;
    const bool has_in = directrix.closed || i > 0;
    const bool has_out = directrix.closed || i + 1 < n;
    const Vec3 in =
        has_in ? tangential(sub(p[i], p[(i + n - 1) % n]), surface_normal) : Vec3{0, 0, 0};
    const Vec3 out =
        has_out ? tangential(sub(p[(i + 1) % n], p[i]), surface_normal) : Vec3{0, 0, 0};
    Vec3 bisector = normalized(curves::add(in, out));
    if (norm(bisector) == 0.0) bisector = norm(out) > 0.0 ? out : in;  // a reversal or an end
    if (norm(bisector) == 0.0) bisector = any_perpendicular(surface_normal);
    f.across = normalized(cross(bisector, surface_normal));
    f.along = cross(f.across, surface_normal);
    f.turn = (norm(in) > 0.0 && norm(out) > 0.0) ? std::acos(std::clamp(dot(in, out), -1.0, 1.0)) : 0.0;
    f.mitre = 1.0;
  }
  solve_limit_stretches(frames, directrix.closed);
  return frames;
}

std::vector<std::vector<Vec3>> place_section_copies(const SectionProfile& profile,
                                                    const std::vector<DirectrixFrame>& frames,
                                                    const std::vector<SectionScale>& scales) {
  if (scales.size() != frames.size()) {
    throw Error(Status::internal_error, "place_section_copies: one scale per frame needed");
  }
  std::vector<std::vector<Vec3>> copies(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const DirectrixFrame& f = frames[i];
    const double width = scales[i].width * f.mitre;
    copies[i].reserve(profile.points.size());
    for (const auto& q : profile.points) {
      copies[i].push_back(add_scaled(add_scaled(f.origin, f.across, q[0] * width), f.normal,
                                     q[1] * scales[i].height));
    }
  }
  return copies;
}

}  // namespace linea::sweep
