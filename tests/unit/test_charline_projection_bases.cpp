// Unit tests of kept surface bases in projections and measurements: the same results bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/projection.h"
#include "core/curves/polyline.h"
#include "core/curves/vec3_ops.h"
#include "support/charline_patches.h"

namespace {

using linea::bspline::BSplineSurface;
using linea::charline::LineDeviation;
using linea::charline::PlannedLine;
using linea::charline::PointBases;
using linea::charline::project_point_from;
using linea::charline::SurfaceProjection;
using linea::curves::Vec3;

// The same knots with every control point moved a little: what one
// adaptive step does to the net.
BSplineSurface moved(const BSplineSurface& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-0.01, 0.01);
  std::vector<Vec3> points = s.control_points();
  for (Vec3& p : points) p = {p[0] + shift(rng), p[1] + shift(rng), p[2] + 3.0 * shift(rng)};
  return s.with_control_points(points);
}

void expect_same(const SurfaceProjection& a, const SurfaceProjection& b) {
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.point, b.point);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.converged, b.converged);
}

void expect_same(const BSplineSurface::Basis& a, const BSplineSurface::Basis& b, int degree) {
  EXPECT_EQ(a.span, b.span);
  EXPECT_EQ(a.parameter, b.parameter);
  for (std::size_t k = 0; k < 3; ++k) {
    for (int j = 0; j <= degree; ++j)
      EXPECT_EQ(a.n[k][static_cast<std::size_t>(j)], b.n[k][static_cast<std::size_t>(j)]);
  }
}

TEST(CharlineProjectionBases, KeptBasesGiveTheSameProjection) {
  for (const int degree : {3, 5}) {
    const BSplineSurface before = linea::test::flat_patch(12, degree, 0.2);
    const BSplineSurface after = moved(before, 7);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> any(0.05, 0.95);
    std::uniform_real_distribution<double> offset(-0.05, 0.05);
    int reused = 0;
    for (int trial = 0; trial < 150; ++trial) {
      const double u = any(rng), v = any(rng);
      const Vec3 query = linea::curves::add_scaled(before.point(u, v), before.normal(u, v),
                                                   offset(rng));
      const double settled = trial % 2 == 0 ? 1e-12 : 0.0;
      PointBases end;
      const SurfaceProjection first =
          project_point_from(before, query, u + 0.01, v - 0.01, settled, nullptr, &end);
      expect_same(first, project_point_from(before, query, u + 0.01, v - 0.01, settled));
      // `end` holds the bases of the result's (u, v), or none.
      if (end.u.parameter == first.u && end.v.parameter == first.v) {
        expect_same(end.u, before.basis_u(first.u), degree);
        expect_same(end.v, before.basis_v(first.v), degree);
        ++reused;
      } else {
        EXPECT_TRUE(std::isnan(end.u.parameter));
      }
      // The next surface, started at the foot point: with its kept bases
      // and without, the same projection.
      PointBases with_end, without_end;
      const SurfaceProjection with =
          project_point_from(after, query, first.u, first.v, settled, &end, &with_end);
      const SurfaceProjection without =
          project_point_from(after, query, first.u, first.v, settled, nullptr, &without_end);
      expect_same(with, without);
      if (std::isnan(without_end.u.parameter)) {
        EXPECT_TRUE(std::isnan(with_end.u.parameter));
      } else {
        expect_same(with_end.u, without_end.u, degree);
        expect_same(with_end.v, without_end.v, degree);
      }
      // Bases of another point are not taken for this start.
      expect_same(project_point_from(after, query, first.u - 0.04, first.v, settled, &end),
                  project_point_from(after, query, first.u - 0.04, first.v, settled));
    }
    EXPECT_GT(reused, 90);  // most end on a full step (the rest on round-off halvings)
  }
}

// A straight line across the patch with constraint points at fractions 0,
// 0.3, 0.6 and 1 (S(u, v) = (u, v, z) on the flat patch, so (u, v) = (x, y)).
PlannedLine straight_line() {
  PlannedLine line;
  line.name = "target 0";
  line.geometry.points = {{0.2, 0.3, 0.05}, {0.8, 0.7, 0.05}};
  for (const double f : {0.0, 0.3, 0.6, 1.0}) {
    linea::charline::PlannedPoint p;
    p.fraction = f;
    p.u = 0.2 + 0.6 * f;
    p.v = 0.3 + 0.4 * f;
    p.target = {p.u, p.v, 0.05};
    line.points.push_back(p);
  }
  return line;
}

void expect_same(const LineDeviation& a, const LineDeviation& b) {
  EXPECT_EQ(a.max_distance, b.max_distance);
  EXPECT_EQ(a.worst_fraction, b.worst_fraction);
  ASSERT_EQ(a.intervals.size(), b.intervals.size());
  for (std::size_t i = 0; i < a.intervals.size(); ++i) {
    EXPECT_EQ(a.intervals[i].max_distance, b.intervals[i].max_distance);
    EXPECT_EQ(a.intervals[i].worst_fraction, b.intervals[i].worst_fraction);
  }
  ASSERT_EQ(a.feet.size(), b.feet.size());
  for (std::size_t i = 0; i < a.feet.size(); ++i) {
    EXPECT_EQ(a.feet[i].fraction, b.feet[i].fraction);
    EXPECT_EQ(a.feet[i].u, b.feet[i].u);
    EXPECT_EQ(a.feet[i].v, b.feet[i].v);
  }
}

TEST(CharlineProjectionBases, MeasurementWithKeptBasesIsTheSame) {
  const BSplineSurface first = linea::test::flat_patch(20, 5, 0.1);
  const BSplineSurface second = moved(first, 3);
  PlannedLine line = straight_line();
  std::vector<PointBases> bases;
  const LineDeviation a = linea::charline::measure_deviation(first, line, 16, nullptr, nullptr, &bases);
  expect_same(a, linea::charline::measure_deviation(first, line, 16));
  ASSERT_EQ(bases.size(), a.feet.size());
  // An inserted point splits one interval: its samples start from
  // interpolated foot points, the others exactly at theirs.
  linea::charline::PlannedPoint extra = line.points[1];
  extra.fraction = 0.45;
  extra.u = 0.2 + 0.6 * 0.45;
  extra.v = 0.3 + 0.4 * 0.45;
  line.points.insert(line.points.begin() + 2, extra);
  std::vector<PointBases> next;
  const LineDeviation b =
      linea::charline::measure_deviation(second, line, 16, &a, &bases, &next);
  expect_same(b, linea::charline::measure_deviation(second, line, 16, &a));
  EXPECT_EQ(next.size(), b.feet.size());
  EXPECT_GT(b.max_distance, 0.0);
}

// Every sample's foot point projected on its own, from the start the
// measurement documents: between the two constraint points, or (with
// `previous`, whose samples have the same fractions) at the previous
// sample's foot point.
std::vector<SurfaceProjection> projected_one_by_one(const BSplineSurface& s, const PlannedLine& line,
                                                    int samples, const LineDeviation* previous) {
  std::vector<SurfaceProjection> result;
  const double length = linea::curves::cumulative_lengths(line.geometry).back();
  for (std::size_t a = 0; a + 1 < line.points.size(); ++a) {
    const auto& p = line.points[a];
    const auto& q = line.points[a + 1];
    for (int k = 0; k <= samples; ++k) {
      const double t = static_cast<double>(k) / samples;
      const double fraction = p.fraction + t * (q.fraction - p.fraction);
      double u0 = p.u + t * (q.u - p.u), v0 = p.v + t * (q.v - p.v);
      if (previous != nullptr) {
        const auto at = std::find_if(previous->feet.begin(), previous->feet.end(),
                                     [fraction](const auto& f) { return f.fraction == fraction; });
        EXPECT_NE(at, previous->feet.end());
        if (at == previous->feet.end()) return result;
        u0 = at->u;
        v0 = at->v;
      }
      const Vec3 query = linea::curves::point_at_length(line.geometry, fraction * length);
      result.push_back(project_point_from(s, query, u0, v0, 1e-12));
      EXPECT_TRUE(result.back().converged);
    }
  }
  return result;
}

// The last sample of an interval and the first of the next are the same
// point: the measurement takes its projection once, with the same foot
// points as projections of every sample on their own.
TEST(CharlineProjectionBases, SharedSamplesOfNeighbourIntervalsAreProjectedAlike) {
  const BSplineSurface first = linea::test::flat_patch(20, 5, 0.1);
  const BSplineSurface second = moved(first, 5);
  const PlannedLine line = straight_line();
  std::vector<PointBases> bases;
  const LineDeviation a =
      linea::charline::measure_deviation(first, line, 16, nullptr, nullptr, &bases);
  std::vector<PointBases> next;
  const LineDeviation b = linea::charline::measure_deviation(second, line, 16, &a, &bases, &next);
  int shared = 0;
  for (const auto& [measured, s, previous] :
       {std::tuple{&a, &first, static_cast<const LineDeviation*>(nullptr)},
        std::tuple{&b, &second, &a}}) {
    const std::vector<SurfaceProjection> alone = projected_one_by_one(*s, line, 16, previous);
    ASSERT_EQ(alone.size(), measured->feet.size());
    for (std::size_t i = 0; i < alone.size(); ++i) {
      EXPECT_EQ(measured->feet[i].u, alone[i].u) << i;
      EXPECT_EQ(measured->feet[i].v, alone[i].v) << i;
      if (i > 0 && measured->feet[i].fraction == measured->feet[i - 1].fraction) ++shared;
    }
  }
  EXPECT_EQ(shared, 4);  // two shared samples in each of the two measurements
  // The kept bases of a shared sample are those of its foot point.
  ASSERT_EQ(next.size(), b.feet.size());
  for (std::size_t i = 0; i < next.size(); ++i) {
    const BSplineSurface::Basis u = second.basis_u(b.feet[i].u);
    const BSplineSurface::Basis v = second.basis_v(b.feet[i].v);
    if (std::isnan(next[i].u.parameter)) continue;  // its last evaluation was elsewhere
    expect_same(next[i].u, u, 5);
    expect_same(next[i].v, v, 5);
  }
}

}  // namespace
