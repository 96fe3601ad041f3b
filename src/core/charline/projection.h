// Closest points on a BSplineSurface: Newton on the squared distance, started from a coarse grid.
#pragma once

#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/curves/polyline.h"

namespace linea::charline {

using Vec3 = subdiv::Vec3;

// The surface point closest to a query point and where it is.
struct SurfaceProjection {
  double u = 0.0;
  double v = 0.0;
  Vec3 point{};
  double distance = 0.0;
  // Newton ended at a minimum (its step fell below the tolerance or could
  // not lower the distance), not at the iteration limit or on a degenerate
  // tangent plane.
  bool converged = false;
};

// The closest point to `query`: the best of a grid_size x grid_size grid of
// samples (ends included) is refined by project_point_from. A coarse grid
// suffices for the gently curved patches styling works on; a surface that
// folds back onto itself may need a finer one. The result stays inside the
// domain (a minimum on the boundary is a constrained one). Errors:
// Error(invalid_argument) "query: ..." (not finite) / "grid_size: ..." (< 2).
SurfaceProjection project_point(const bspline::BSplineSurface& surface, const Vec3& query,
                                int grid_size = 12);

// project_point's seed grid of one surface, evaluated once: project() gives
// project_point's result (bit for bit) without re-evaluating the grid, for
// the many points planned on the same surface. Holds a reference to the
// surface, which must outlive it. Errors: Error(invalid_argument)
// "grid_size: ..." (< 2); project(): "query: ..." (not finite).
class ProjectionSeeds {
 public:
  explicit ProjectionSeeds(const bspline::BSplineSurface& surface, int grid_size = 12);
  SurfaceProjection project(const Vec3& query) const;

 private:
  struct Seed {
    double u;
    double v;
    Vec3 point;
  };
  const bspline::BSplineSurface& surface_;
  std::vector<Seed> seeds_;
};

// The bases of one surface point (BSplineSurface::basis_u(u), basis_v(v)):
// they depend on the knots alone, so a projection on a surface with the same
// knots (another control net, e.g. the next adaptive step) that starts
// where an earlier one ended can take them instead of computing them again.
struct PointBases {
  // A new one holds no bases yet (parameters NaN) and its tables are left
  // as they are: a slot is filled by the bases it receives, so making one
  // (one per measured sample) costs no pass over its 480 bytes of tables,
  // which value-initialisation would zero.
  PointBases() {}
  bspline::BSplineSurface::Basis u;
  bspline::BSplineSurface::Basis v;
};

// Newton's method on f(u, v) = |S(u, v) - query|^2 / 2 from (u0, v0) (clamped
// into the domain): the full Hessian where it is positive definite, the
// Gauss-Newton one elsewhere, with step halving so that f never grows.
// Converges quadratically near a regular minimum (about 1e-15 in u, v).
// With settled > 0 Newton stops as soon as a step is below settled times the
// larger domain extent instead of running down to round-off: the distance is
// then exact to far better than that (it is flat at the minimum), at a
// fraction of the evaluations; a step below sqrt(settled) times the extent
// is taken as the last, without the derivatives at its end (the next would
// be about its square); it also stops once the step's predicted
// decrease of the squared distance is below the rounding of the squared
// distance itself (the distance is then settled to the rounding of the
// coordinates, and trials would only halve against round-off). settled = 0
// keeps every round-off step, which the plan needs (its points on knot
// lines must land bit-for-bit).
// `start`, when its parameters are the (clamped) (u0, v0), gives the bases
// of the first evaluation; it must come from a surface with the same knot
// vectors. `end` receives the bases of the result's (u, v) (parameters NaN
// when the last evaluation was elsewhere). The result is the same with or
// without them, bit for bit.
SurfaceProjection project_point_from(const bspline::BSplineSurface& surface, const Vec3& query,
                                     double u0, double v0, double settled = 0.0,
                                     const PointBases* start = nullptr, PointBases* end = nullptr);

// project_point for every point of the polyline, in order.
std::vector<SurfaceProjection> project_polyline(const bspline::BSplineSurface& surface,
                                                const curves::Polyline& polyline);

}  // namespace linea::charline
