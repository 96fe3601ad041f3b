// Support and influence tests of control points against a deformation area in (u, v).
#include "core/fdm/influence.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/bspline/messages.h"
#include "core/error.h"
#include "core/fdm/messages.h"

namespace linea::fdm {

namespace {

void check_threshold(double threshold) {
  if (!std::isfinite(threshold) || threshold < 0.0 || threshold >= 1.0) {
    throw Error(Status::invalid_argument,
                "threshold: " + detail::number(threshold) + " is not in [0, 1)");
  }
}

// `polygon` names the single polygon of the polygon entry points; an area's
// polygons are named "area[K]".
void check_area(const bspline::BSplineSurface& s, const ParamArea& area, bool single) {
  if (area.empty()) throw Error(Status::invalid_argument, "area: no polygon bounds an area");
  for (std::size_t a = 0; a < area.size(); ++a) {
    const std::vector<ParamPoint>& polygon = area[a];
    const std::string name = single ? "polygon" : "area[" + std::to_string(a) + "]";
    if (polygon.size() < 3) {
      throw Error(Status::invalid_argument, name + ": " + std::to_string(polygon.size()) +
                                                " vertices cannot enclose an area (3 or more)");
    }
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const std::string vertex = name + "[" + std::to_string(k) + "]";
      bspline::detail::check_parameter(vertex + ".u", polygon[k][0], s.u_start(), s.u_end());
      bspline::detail::check_parameter(vertex + ".v", polygon[k][1], s.v_start(), s.v_end());
    }
  }
}

// Even-odd rule.
bool inside(const std::vector<ParamPoint>& polygon, const ParamPoint& p) {
  bool in = false;
  for (std::size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++) {
    const ParamPoint& pa = polygon[a];
    const ParamPoint& pb = polygon[b];
    if ((pa[1] > p[1]) != (pb[1] > p[1])) {
      const double u = pa[0] + (p[1] - pa[1]) * (pb[0] - pa[0]) / (pb[1] - pa[1]);
      if (p[0] < u) in = !in;
    }
  }
  return in;
}

}  // namespace

bool inside_area(const ParamArea& area, const ParamPoint& p) {
  bool in = false;
  for (const std::vector<ParamPoint>& polygon : area) in = in != inside(polygon, p);
  return in;
}

namespace {

// Does the segment a-b meet the open box (lo, hi)? Liang–Barsky clipping
// with strict bounds: the box is open because a basis function vanishes on
// the border of its support.
bool segment_meets_open_box(const ParamPoint& a, const ParamPoint& b, const ParamPoint& lo,
                            const ParamPoint& hi) {
  // Both ends at or beyond one side: the clipping below would end with
  // t_min >= t_max (rounding is monotone, so the t of that side stays <= 0
  // or >= 1), without its divisions.
  for (int d = 0; d < 2; ++d) {
    if ((a[d] >= hi[d] && b[d] >= hi[d]) || (a[d] <= lo[d] && b[d] <= lo[d])) return false;
  }
  double t_min = 0.0;
  double t_max = 1.0;
  for (int d = 0; d < 2; ++d) {
    const double delta = b[d] - a[d];
    if (delta == 0.0) {
      if (!(a[d] > lo[d] && a[d] < hi[d])) return false;
      continue;
    }
    double t0 = (lo[d] - a[d]) / delta;
    double t1 = (hi[d] - a[d]) / delta;
    if (t0 > t1) std::swap(t0, t1);
    t_min = std::max(t_min, t0);
    t_max = std::min(t_max, t1);
  }
  const bool point_like = a[0] == b[0] && a[1] == b[1];
  return point_like || t_min < t_max;
}

// An edge crossing the open box has area points on one of its sides inside
// the box (crossing an edge flips the even-odd parity).
bool area_meets_open_box(const ParamArea& area, const ParamPoint& lo, const ParamPoint& hi) {
  if (!(lo[0] < hi[0] && lo[1] < hi[1])) return false;  // an empty support
  for (const std::vector<ParamPoint>& polygon : area) {
    for (std::size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++) {
      if (segment_meets_open_box(polygon[b], polygon[a], lo, hi)) return true;
    }
  }
  // No edge crosses the box: it lies wholly inside or wholly outside.
  return inside_area(area, {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])});
}

// The distinct knot values (span borders) of a knot vector.
std::vector<double> breakpoints(const bspline::KnotVector& knots) {
  std::vector<double> b(knots.knots());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

std::vector<bool> fixed_from_influence(const std::vector<double>& influence, double threshold) {
  std::vector<bool> fixed(influence.size());
  for (std::size_t k = 0; k < influence.size(); ++k) fixed[k] = !(influence[k] > threshold);
  return fixed;
}

}  // namespace

std::vector<double> max_influence(const bspline::BSplineSurface& surface,
                                  const std::vector<ParamPoint>& samples) {
  std::vector<double> influence(surface.control_points().size(), 0.0);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    bspline::BasisWeights w;
    try {
      w = surface.basis_weights(samples[s][0], samples[s][1]);
    } catch (const Error& e) {
      throw Error(e.status(), "samples[" + std::to_string(s) + "]: " + e.what());
    }
    for (std::size_t m = 0; m < w.indices.size(); ++m) {
      double& value = influence[static_cast<std::size_t>(w.indices[m])];
      value = std::max(value, w.alpha[m]);
    }
  }
  return influence;
}

std::vector<bool> fixed_outside_samples(const bspline::BSplineSurface& surface,
                                        const std::vector<ParamPoint>& samples, double threshold) {
  check_threshold(threshold);
  if (samples.empty()) {
    throw Error(Status::invalid_argument, "samples: an empty area would fix every control point");
  }
  return fixed_from_influence(max_influence(surface, samples), threshold);
}

namespace {

// The bounding box of the area's vertices, widened by far more than the
// rounding of inside()'s edge crossings: a point outside it is outside the
// area (no edge's crossing lies beyond its row's side of the box, and a row
// crosses a closed polygon an even number of times), so the even-odd test
// need not run there.
struct AreaBox {
  ParamPoint lo{};
  ParamPoint hi{};
  bool contains(const ParamPoint& p) const {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1];
  }
};

AreaBox bounding_box(const ParamArea& area) {
  AreaBox box{{area[0][0][0], area[0][0][1]}, {area[0][0][0], area[0][0][1]}};
  for (const std::vector<ParamPoint>& polygon : area) {
    for (const ParamPoint& p : polygon) {
      for (int d = 0; d < 2; ++d) {
        box.lo[d] = std::min(box.lo[d], p[d]);
        box.hi[d] = std::max(box.hi[d], p[d]);
      }
    }
  }
  for (int d = 0; d < 2; ++d) {
    const double margin = 1e-12 * (1.0 + std::max(std::abs(box.lo[d]), std::abs(box.hi[d])));
    box.lo[d] -= margin;
    box.hi[d] += margin;
  }
  return box;
}

// A support (lo, hi) that ends at or before the widened box on one side
// does not meet the area, so area_meets_open_box would say false: every
// vertex lies strictly beyond that side of the box, so each edge's clipping
// ends on the far side (rounding is monotone: the edge's t stays <= 0 or
// >= 1 there), and the support's centre lies on or beyond the box's border,
// past every edge crossing, so outside the area (see AreaBox). Most
// supports of a net lie beside a small area.
bool support_beside_box(const AreaBox& box, const ParamPoint& lo, const ParamPoint& hi) {
  return hi[0] <= box.lo[0] || lo[0] >= box.hi[0] || hi[1] <= box.lo[1] || lo[1] >= box.hi[1];
}

std::vector<ParamPoint> sample_checked(const bspline::BSplineSurface& surface, const ParamArea& area,
                                       int samples_per_span) {
  if (samples_per_span < 1 || samples_per_span > 1000) {
    throw Error(Status::invalid_argument,
                "samples_per_span: " + std::to_string(samples_per_span) + " is not in 1..1000");
  }
  const std::vector<double> bu = breakpoints(surface.knots_u());
  const std::vector<double> bv = breakpoints(surface.knots_v());
  const int n = samples_per_span;
  std::vector<ParamPoint> samples;
  const AreaBox box = bounding_box(area);
  // Interior: a regular grid in each knot-span cell, kept where inside.
  // inside_area's even-odd test casts a ray from p towards +u; along one
  // row of samples (one v) the edges it crosses, and where, are the same
  // for every sample, so they are found once per row (with inside()'s
  // formula) and each sample counts the crossings beyond it: the same
  // parity, so the same samples.
  const std::size_t per_span = static_cast<std::size_t>(n);
  std::vector<std::vector<double>> crossings((bv.size() - 1) * per_span);
  for (std::size_t b = 0; b + 1 < bv.size(); ++b) {
    for (int s = 0; s < n; ++s) {
      const double v = bv[b] + (bv[b + 1] - bv[b]) * (s + 0.5) / n;
      std::vector<double>& row = crossings[b * per_span + static_cast<std::size_t>(s)];
      for (const std::vector<ParamPoint>& polygon : area) {
        for (std::size_t e = 0, f = polygon.size() - 1; e < polygon.size(); f = e++) {
          const ParamPoint& pa = polygon[e];
          const ParamPoint& pb = polygon[f];
          if ((pa[1] > v) != (pb[1] > v))
            row.push_back(pa[0] + (v - pa[1]) * (pb[0] - pa[0]) / (pb[1] - pa[1]));
        }
      }
    }
  }
  for (std::size_t a = 0; a + 1 < bu.size(); ++a) {
    for (std::size_t b = 0; b + 1 < bv.size(); ++b) {
      for (int r = 0; r < n; ++r) {
        for (int s = 0; s < n; ++s) {
          const ParamPoint p{bu[a] + (bu[a + 1] - bu[a]) * (r + 0.5) / n,
                             bv[b] + (bv[b + 1] - bv[b]) * (s + 0.5) / n};
          if (!box.contains(p)) continue;
          bool in = false;
          for (double u : crossings[b * per_span + static_cast<std::size_t>(s)])
            in = in != (p[0] < u);
          if (in) samples.push_back(p);
        }
      }
    }
  }
  // Edges, at least as densely as the interior of the finest span.
  double min_du = surface.u_end() - surface.u_start();
  double min_dv = surface.v_end() - surface.v_start();
  for (std::size_t a = 0; a + 1 < bu.size(); ++a) min_du = std::min(min_du, bu[a + 1] - bu[a]);
  for (std::size_t b = 0; b + 1 < bv.size(); ++b) min_dv = std::min(min_dv, bv[b + 1] - bv[b]);
  for (const std::vector<ParamPoint>& polygon : area) {
    for (std::size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++) {
      const ParamPoint& p0 = polygon[b];
      const ParamPoint& p1 = polygon[a];
      const double spans =
          std::max(std::abs(p1[0] - p0[0]) / min_du, std::abs(p1[1] - p0[1]) / min_dv);
      const int steps = std::max(1, static_cast<int>(std::ceil(std::min(spans * n, 1e5))));
      for (int t = 0; t < steps; ++t) {
        const double f = static_cast<double>(t) / steps;
        samples.push_back({p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1])});
      }
    }
  }
  return samples;
}

std::vector<bool> fixed_checked(const bspline::BSplineSurface& surface, const ParamArea& area,
                                double threshold, int samples_per_span) {
  if (threshold > 0.0) {
    return fixed_from_influence(
        max_influence(surface, sample_checked(surface, area, samples_per_span)), threshold);
  }
  const bspline::KnotVector& ku = surface.knots_u();
  const bspline::KnotVector& kv = surface.knots_v();
  const int p = surface.degree_u();
  const int q = surface.degree_v();
  const AreaBox box = bounding_box(area);
  std::vector<bool> fixed(surface.control_points().size(), true);
  for (int i = 0; i < surface.count_u(); ++i) {
    for (int j = 0; j < surface.count_v(); ++j) {
      const ParamPoint lo{ku[static_cast<std::size_t>(i)], kv[static_cast<std::size_t>(j)]};
      const ParamPoint hi{ku[static_cast<std::size_t>(i + p + 1)],
                          kv[static_cast<std::size_t>(j + q + 1)]};
      if (support_beside_box(box, lo, hi)) continue;
      if (area_meets_open_box(area, lo, hi))
        fixed[static_cast<std::size_t>(surface.index(i, j))] = false;
    }
  }
  return fixed;
}

}  // namespace

std::vector<ParamPoint> sample_polygon(const bspline::BSplineSurface& surface,
                                       const std::vector<ParamPoint>& polygon,
                                       int samples_per_span) {
  const ParamArea area{polygon};
  check_area(surface, area, true);
  return sample_checked(surface, area, samples_per_span);
}

std::vector<ParamPoint> sample_area(const bspline::BSplineSurface& surface, const ParamArea& area,
                                    int samples_per_span) {
  check_area(surface, area, false);
  return sample_checked(surface, area, samples_per_span);
}



std::vector<bool> fixed_outside_polygon(const bspline::BSplineSurface& surface,
                                        const std::vector<ParamPoint>& polygon, double threshold,
                                        int samples_per_span) {
  check_threshold(threshold);
  const ParamArea area{polygon};
  check_area(surface, area, true);
  return fixed_checked(surface, area, threshold, samples_per_span);
}

std::vector<bool> fixed_outside_area(const bspline::BSplineSurface& surface, const ParamArea& area,
                                     double threshold, int samples_per_span) {
  check_threshold(threshold);
  check_area(surface, area, false);
  return fixed_checked(surface, area, threshold, samples_per_span);
}

}  // namespace linea::fdm
