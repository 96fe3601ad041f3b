// Closest points on a BSplineSurface: Newton on the squared distance, started from a coarse grid.
#include "core/charline/projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "core/charline/solve_footprint.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::charline {

namespace {

using curves::dot;
using curves::norm;
using curves::sub;

// A basis of these knots at its parameter: its span holds the parameter (a
// guard against bases of another surface, whose spans could lie outside
// this net).
bool fits(const bspline::BSplineSurface::Basis& b, const bspline::KnotVector& knots) {
  if (b.span < knots.degree() || b.span >= knots.control_count()) return false;
  const auto s = static_cast<std::size_t>(b.span);
  return knots[s] <= b.parameter && b.parameter <= knots[s + 1];
}

}  // namespace

SurfaceProjection project_point_from(const bspline::BSplineSurface& surface, const Vec3& query,
                                     double u0, double v0, double settled,
                                     const PointBases* start, PointBases* end) {
  if (!curves::is_finite(query)) {
    throw Error(Status::invalid_argument, "query: the point is not finite");
  }
  const double u_lo = surface.u_start(), u_hi = surface.u_end();
  const double v_lo = surface.v_start(), v_hi = surface.v_end();
  const double span = std::max(u_hi - u_lo, v_hi - v_lo);
  double u = std::isfinite(u0) ? std::clamp(u0, u_lo, u_hi) : u_lo;
  double v = std::isfinite(v0) ? std::clamp(v0, v_lo, v_hi) : v_lo;
  // `sp` is the evaluation at the current (u, v): the first trial of every
  // step is evaluated with its derivatives (evaluate()'s position and
  // point() are the same sums, bit for bit), so when the full step is taken,
  // as it is near a minimum, the next step needs no evaluation of its own;
  // the halvings, rarely needed, take point() alone.
  // Every evaluation with derivatives goes through the bases of its (u, v)
  // (the same sums as evaluate(u, v)). `bases` are those of `sp`: `start`,
  // or one of two slots (the first is `end` itself, so that the result's
  // bases are usually in place already); a trial takes the other slot.
  PointBases local[2];
  PointBases* const slots[2] = {end != nullptr ? end : &local[0], &local[1]};
  const PointBases* bases = nullptr;
  const auto bases_into = [&surface, &slots, &bases](double eu, double ev) {
    PointBases* b = bases == slots[0] ? slots[1] : slots[0];
    // Newton's steps are short: the current point's spans are tried first.
    surface.basis_u(eu, b->u, bases != nullptr ? bases->u.span : -1);
    surface.basis_v(ev, b->v, bases != nullptr ? bases->v.span : -1);
    if (SolveFootprint* f = observed_footprint()) f->note_spans(surface, b->u.span, b->v.span);
    return b;
  };
  const auto evaluate_into = [&surface, &bases_into](double eu, double ev) {
    PointBases* b = bases_into(eu, ev);
    return std::make_pair(surface.evaluate(b->u, b->v), b);
  };
  // The longest step taken as the last (see below): the step after it
  // would be about its square times the curvature's scale (in parameters),
  // so about `settled` where that scale is 1, and the distance it would
  // change is of the second order in it (flat at the minimum).
  const double trusted = std::sqrt(settled);
  bspline::SurfacePoint sp;
  if (start != nullptr && start != end && start->u.parameter == u &&
      start->v.parameter == v && fits(start->u, surface.knots_u()) &&
      fits(start->v, surface.knots_v())) {
    bases = start;
    if (SolveFootprint* f = observed_footprint()) f->note_spans(surface, start->u.span, start->v.span);
    sp = surface.evaluate(start->u, start->v);
  } else {
    std::tie(sp, bases) = evaluate_into(u, v);
  }
  Vec3 at = sp.position;
  double f = 0.0;
  {
    const Vec3 r0 = sub(at, query);
    f = dot(r0, r0);
  }
  bool converged = false;
  bool stale = false;  // sp is not yet evaluated at a point reached by halving
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (stale) {
      std::tie(sp, bases) = evaluate_into(u, v);
      stale = false;
    }
    const Vec3 r = sub(sp.position, query);
    const double gu = dot(sp.du, r), gv = dot(sp.dv, r);
    double h00 = dot(sp.du, sp.du) + dot(sp.duu, r);
    double h01 = dot(sp.du, sp.dv) + dot(sp.duv, r);
    double h11 = dot(sp.dv, sp.dv) + dot(sp.dvv, r);
    double det = h00 * h11 - h01 * h01;
    if (!(h00 > 0.0) || !(det > 1e-14 * (h00 * h00 + h11 * h11))) {
      // Far from a regular minimum the true Hessian may be indefinite; the
      // Gauss-Newton one (the first fundamental form) always points downhill.
      h00 = dot(sp.du, sp.du);
      h01 = dot(sp.du, sp.dv);
      h11 = dot(sp.dv, sp.dv);
      det = h00 * h11 - h01 * h01;
      if (!(det > 0.0)) break;  // degenerate tangent plane: keep what we have
    }
    const double step_u = -(h11 * gu - h01 * gv) / det;
    const double step_v = -(h00 * gv - h01 * gu) / det;
    // Quadratic convergence: what this step would still change is below
    // the tolerance, and trying it (halving while rounding makes f look
    // larger) costs several evaluations.
    if (std::abs(step_u) + std::abs(step_v) < settled * span) {
      converged = true;
      break;
    }
    if (settled > 0.0) {
      // The step's predicted decrease of f = |S - query|^2 (-g . step, g
      // the gradient of f / 2) against the rounding of f itself: S is a
      // convex combination of control points, exact to a few ulps of the
      // coordinates, so f is exact to about 2 |S - query| ulp(coordinates).
      // Below that the distance can change by no more than the rounding of
      // the coordinates, and trials only compare round-off (then halve
      // down to nothing): the distance is settled.
      const double decrease = -(gu * step_u + gv * step_v);
      const double coordinates =
          std::max({std::abs(at[0]), std::abs(at[1]), std::abs(at[2]), std::abs(query[0]),
                    std::abs(query[1]), std::abs(query[2])});
      if (decrease <= 32.0 * std::numeric_limits<double>::epsilon() * coordinates * std::sqrt(f)) {
        converged = true;
        break;
      }
    }
    // A step this short is quadratic convergence's last (see `trusted`). It
    // is taken (if it does not raise the distance) without the derivatives
    // at its end, which only a next step would read; its bases are still
    // made, for a caller that keeps them.
    const bool last = settled > 0.0 && std::abs(step_u) + std::abs(step_v) < trusted * span;
    double scale = 1.0;
    bool moved = false;
    bool taken_as_last = false;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const double un = std::clamp(u + scale * step_u, u_lo, u_hi);
      const double vn = std::clamp(v + scale * step_v, v_lo, v_hi);
      bspline::SurfacePoint trial;
      const PointBases* trial_bases = nullptr;
      if (halving == 0 && last) {
        trial_bases = bases_into(un, vn);
        trial.position = surface.position(trial_bases->u, trial_bases->v);
      } else if (halving == 0) {
        std::tie(trial, trial_bases) = evaluate_into(un, vn);
      } else {
        if (SolveFootprint* f = observed_footprint()) f->note_point(surface, un, vn);
        trial.position = surface.point(un, vn);
      }
      const Vec3 rn = sub(trial.position, query);
      const double fn = dot(rn, rn);
      if (fn <= f) {
        const double change = std::abs(un - u) + std::abs(vn - v);
        u = un;
        v = vn;
        f = fn;
        at = trial.position;
        moved = change > 1e-16 * span;
        if (halving == 0) {
          sp = trial;  // (the position alone when the step was the last)
          bases = trial_bases;
          taken_as_last = last;
        } else {
          stale = true;
        }
        break;
      }
    }
    if (taken_as_last) {
      converged = true;
      break;
    }
    if (!moved || std::abs(scale * step_u) + std::abs(scale * step_v) < 1e-15 * span) {
      converged = true;
      break;
    }
  }
  if (end != nullptr) {
    if (stale) {
      *end = PointBases{};  // the last evaluation was not at (u, v)
    } else if (bases != end) {
      *end = *bases;
    }
  }
  SurfaceProjection result;
  result.u = u;
  result.v = v;
  result.point = at;
  result.distance = norm(sub(result.point, query));
  result.converged = converged;
  return result;
}

ProjectionSeeds::ProjectionSeeds(const bspline::BSplineSurface& surface, int grid_size)
    : surface_(surface) {
  if (grid_size < 2) {
    throw Error(Status::invalid_argument, "grid_size: must be at least 2");
  }
  seeds_.reserve(static_cast<std::size_t>(grid_size) * static_cast<std::size_t>(grid_size));
  for (int a = 0; a < grid_size; ++a) {
    const double u =
        surface.u_start() + (surface.u_end() - surface.u_start()) * a / (grid_size - 1);
    for (int b = 0; b < grid_size; ++b) {
      const double v =
          surface.v_start() + (surface.v_end() - surface.v_start()) * b / (grid_size - 1);
      if (SolveFootprint* f = observed_footprint()) f->note_seed(surface, u, v);
      seeds_.push_back({u, v, surface.point(u, v)});
    }
  }
}

SurfaceProjection ProjectionSeeds::project(const Vec3& query) const {
  if (!curves::is_finite(query)) {
    throw Error(Status::invalid_argument, "query: the point is not finite");
  }
  double best = std::numeric_limits<double>::infinity();
  double best_u = surface_.u_start(), best_v = surface_.v_start();
  for (const Seed& seed : seeds_) {
    const Vec3 r = sub(seed.point, query);
    const double f = dot(r, r);
    if (f < best) {
      best = f;
      best_u = seed.u;
      best_v = seed.v;
    }
  }
  if (SolveFootprint* f = observed_footprint()) f->note_search(surface_, query, best, best_u, best_v);
  return project_point_from(surface_, query, best_u, best_v);
}

SurfaceProjection project_point(const bspline::BSplineSurface& surface, const Vec3& query,
                                int grid_size) {
  if (!curves::is_finite(query)) {
    throw Error(Status::invalid_argument, "query: the point is not finite");
  }
  return ProjectionSeeds(surface, grid_size).project(query);
}

std::vector<SurfaceProjection> project_polyline(const bspline::BSplineSurface& surface,
                                                const curves::Polyline& polyline) {
  std::vector<SurfaceProjection> result;
  result.reserve(polyline.points.size());
  for (const Vec3& p : polyline.points) result.push_back(project_point(surface, p));
  return result;
}

}  // namespace linea::charline
