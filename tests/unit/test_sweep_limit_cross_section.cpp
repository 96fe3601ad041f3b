// Unit tests of inserted features on the limit surface: cross-sections cut at the directrix, measured after refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/subdiv/surface.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/insertion.h"
#include "support/core_meshes.h"
#include "support/limit_cross_section.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;
using namespace test;  // the cross-section measures (support/limit_cross_section.h)

constexpr int refinement_level = 4;

// A tent of width 0.6 and height 0.4.
std::vector<Vec3> tent() { return {{-0.3, 0, 0}, {-0.15, 0, 0.4}, {0.15, 0, 0.4}, {0.3, 0, 0}}; }

std::vector<int32_t> grid_row(int row, int from, int to, int nx) {
  std::vector<int32_t> path;
  for (int i = from; i <= to; ++i) path.push_back(row * (nx + 1) + i);
  return path;
}

FeatureParams feature(FeatureClass c, std::vector<int32_t> path, std::vector<Vec3> section = tent()) {
  FeatureParams p;
  p.feature_class = c;
  p.section.points = std::move(section);
  p.directrix.vertices = std::move(path);
  return p;
}

InsertionResult insert(subdiv::Surface& surface, const FeatureParams& params) {
  InsertionResult result = insert_feature(surface, params);
  EXPECT_TRUE(result.diagnostics.empty()) << to_string(result.diagnostics.front());
  return result;
}

double distance_to_polyline(const std::vector<Point2>& line, const Point2& p) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double ex = line[i + 1][0] - line[i][0], ey = line[i + 1][1] - line[i][1];
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((p[0] - line[i][0]) * ex + (p[1] - line[i][1]) * ey) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p[0] - line[i][0] - t * ex, p[1] - line[i][1] - t * ey));
  }
  return best;
}

// The plane x = x0 of a grid in z = 0 cutting a feature that runs along +x.
CuttingPlane across_grid_row(double x0, double y0, double radius = 2.5) {
  return {{x0, y0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, radius};
}

// Every limit point of the cross-section lies within `tolerance` of the
// B-spline of the control polygon, and the height and width agree too.
void expect_matches_bspline(const std::vector<Point2>& limit, const std::vector<Point2>& control,
                            double tolerance, const std::vector<Point2>& base = {}) {
  const std::vector<Point2> expected = uniform_cubic_bspline(control);
  ASSERT_GT(limit.size(), 20u);
  ASSERT_GT(expected.size(), 20u);
  double worst = 0.0;
  for (const auto& p : limit)
    if (p[0] >= expected.front()[0] && p[0] <= expected.back()[0]) worst = std::max(worst, distance_to_polyline(expected, p));
  EXPECT_LT(worst, tolerance);
  const Measure got = measure(limit, base), want = measure(expected, base);
  EXPECT_NEAR(got.height, want.height, tolerance);
  EXPECT_NEAR(got.width, want.width, tolerance);
}

TEST(SweepLimit, ConstantRibCrossSectionIsTheBSplineOfItsPoints) {
  const int nx = 12, ny = 8;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  insert(surface, feature(FeatureClass::rib, grid_row(4, 2, 10, nx)));
  const CuttingPlane plane = across_grid_row(6, 4);
  const std::vector<Point2> control = control_polygon(surface.control_mesh(), plane);
  ASSERT_EQ(control.size(), 4u + 4);  // 2 plane vertices each side, the 4 section points
  const std::vector<Point2> limit = cross_section(limit_mesh(surface, refinement_level), plane);
  const double section_size = 0.6;
  expect_matches_bspline(limit, control, 0.02 * section_size);
  // What the tent promises: 46/48 of its height, and about its width at half height.
  const Measure m = measure(limit);
  EXPECT_NEAR(m.height, 0.4 * 46.0 / 48.0, 0.02 * 0.4);
  EXPECT_GT(m.width, 0.3);
  EXPECT_LT(m.width, 0.6);
}

TEST(SweepLimit, BSplineSectionGrooveCrossSectionIsTheBSplineOfItsControlPolygon) {
  const int nx = 12, ny = 8;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  FeatureParams groove = feature(FeatureClass::groove, grid_row(4, 2, 10, nx),
                                 {{-0.35, 0, 0}, {-0.25, 0, 0.3}, {0, 0, 0.45}, {0.25, 0, 0.3}, {0.35, 0, 0}});
  groove.section.kind = SectionKind::cubic_bspline;
  insert(surface, groove);
  const CuttingPlane plane = across_grid_row(6, 4);
  const std::vector<Point2> control = control_polygon(surface.control_mesh(), plane);
  ASSERT_EQ(control.size(), 5u + 4);
  const std::vector<Point2> limit = cross_section(limit_mesh(surface, refinement_level), plane);
  expect_matches_bspline(limit, control, 0.02 * 0.7);
  // Into the surface: everything at or below the plane.
  for (const auto& p : limit) EXPECT_LE(p[1], 1e-12);
}

// Width measured across the directrix: the half-height width in planes
// normal to each leg and, at the corner, in the bisector plane (by symmetry
// normal to the rounded limit of the directrix there).
TEST(SweepLimit, ConstantRibKeepsItsWidthThroughARightAngle) {
  const int nx = 14, ny = 14;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  std::vector<int32_t> path = grid_row(4, 2, 8, nx);  // along +x to (8, 4) ...
  for (int j = 5; j <= 11; ++j) path.push_back(j * (nx + 1) + 8);  // ... then along +y
  insert(surface, feature(FeatureClass::rib, path));
  const LimitMesh limit = limit_mesh(surface, refinement_level);
  const double straight = measure(cross_section(limit, across_grid_row(4, 4, 1.5))).width;
  const double s = std::sqrt(0.5);
  const CuttingPlane corner{{8, 4, 0}, {s, s, 0}, {-s, s, 0}, {0, 0, 1}, 1.5};
  const double at_corner = measure(cross_section(limit, corner)).width;
  const CuttingPlane second_leg{{8, 9, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 1.5};
  const double after = measure(cross_section(limit, second_leg)).width;
  const CuttingPlane before_corner = across_grid_row(7, 4, 1.5);
  const CuttingPlane after_corner{{8, 5, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 1.5};
  const double near_before = measure(cross_section(limit, before_corner)).width;
  const double near_after = measure(cross_section(limit, after_corner)).width;
  EXPECT_GT(straight, 0.3);
  EXPECT_NEAR(after, straight, 1e-9);  // the two legs are the same rib
  for (double w : {at_corner, near_before, near_after}) EXPECT_NEAR(w, straight, 0.05 * straight);
}

// The rib's limit height along the directrix at each vertex column: the
// B-spline of 46/48 of the copies' heights, which on a linear stretch of sf
// is 46/48 of the section's height times sf by arc length.
std::vector<double> heights_along_row(subdiv::Surface& surface, int row, int from, int to) {
  const LimitMesh limit = limit_mesh(surface, refinement_level);
  std::vector<double> out;
  for (int x = from; x <= to; ++x) out.push_back(measure(cross_section(limit, across_grid_row(x, row, 1.5))).height);
  return out;
}

TEST(SweepLimit, MonotoneAndMixedHeightsFollowArcLength) {
  const int nx = 14, ny = 8;
  const double tent_top = 0.4 * 46.0 / 48.0;
  subdiv::Surface monotone_surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  FeatureParams monotone = feature(FeatureClass::rib, grid_row(4, 2, 12, nx));  // 10 unit edges
  monotone.scaling.behaviour = Behaviour::monotone;
  monotone.scaling.k0 = 0.5;
  monotone.scaling.k1 = 1.5;
  monotone.scaling.scale_width = false;
  insert(monotone_surface, monotone);
  const std::vector<double> rising = heights_along_row(monotone_surface, 4, 4, 10);
  for (std::size_t i = 0; i < rising.size(); ++i) {
    const double sf = 0.5 + (2.0 + i) / 10.0;
    EXPECT_NEAR(rising[i], tent_top * sf, 0.02 * 0.4) << "column " << 4 + i;
  }

  // A handle recess: 0.5 -> 1 over 5 units, then back to 0.5 over 5 (the same
  // law by arc length on both sides, though the second half has more vertices).
  subdiv::Surface mixed_surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  FeatureParams mixed = feature(FeatureClass::groove, grid_row(4, 2, 12, nx));
  mixed.scaling.behaviour = Behaviour::mixed;
  mixed.scaling.portions = {{0, PortionLaw::monotone, 0.5, 1.0}, {5, PortionLaw::monotone, 1.0, 0.5}};
  mixed.scaling.scale_width = false;
  insert(mixed_surface, mixed);
  const std::vector<double> depth = heights_along_row(mixed_surface, 4, 4, 10);
  auto sf = [](double l) { return l <= 5 ? 0.5 + 0.1 * l : 1.0 - 0.1 * (l - 5); };
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const double l = 2.0 + i;  // arc length of column 4 + i from the directrix start (x = 2)
    // The B-spline of the copies' heights: sf itself on the linear stretches, rounded at the peak.
    const double smoothed = (sf(l - 1) + 4 * sf(l) + sf(l + 1)) / 6;
    EXPECT_NEAR(depth[i], tent_top * smoothed, 0.02 * 0.4) << "column " << 4 + i;
    if (std::fabs(l - 5) >= 1) EXPECT_NEAR(depth[i], tent_top * sf(l), 0.02 * 0.4) << "column " << 4 + i;
  }
  // Symmetric about the peak by arc length.
  EXPECT_NEAR(depth[0], depth[6], 1e-9);
  EXPECT_NEAR(depth[2], depth[4], 1e-9);
}

TEST(SweepLimit, BumpAndCavityVanishAtTheirEnds) {
  const int nx = 14, ny = 8;
  for (FeatureClass c : {FeatureClass::bump, FeatureClass::cavity}) {
    subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
    const std::vector<int32_t> path = grid_row(4, 3, 11, nx);
    const InsertionResult done = insert(surface, feature(c, path));
    const double sign = c == FeatureClass::bump ? 1.0 : -1.0;
    std::vector<double> heights(nx + 1);
    const LimitMesh limit = limit_mesh(surface, refinement_level);
    for (int x = 1; x < nx; ++x) {
      const std::vector<Point2> section = cross_section(limit, across_grid_row(x, 4, 1.5));
      double extreme = 0.0;
      for (const auto& p : section) extreme = sign > 0 ? std::max(extreme, p[1]) : std::min(extreme, p[1]);
      heights[x] = sign * extreme;
    }
    const double full = heights[7];
    EXPECT_NEAR(full, 0.4 * 46.0 / 48.0, 0.02 * 0.4);
    // Beyond the ends nothing rises; at the end vertices the feature has
    // shrunk to a small fraction of its height, and it grows towards the middle.
    for (int x : {1, 13}) EXPECT_NEAR(heights[x], 0.0, 1e-12) << x;
    for (int x : {3, 11}) EXPECT_LT(heights[x], 0.3 * full) << x;
    EXPECT_LT(heights[3], heights[4]);
    EXPECT_LT(heights[11], heights[10]);
    // The end vertices themselves stay in the plane (the limit passes near them).
    for (int32_t end : {path.front(), path.back()}) {
      int32_t now = end;
      for (const auto& [from, to] : done.edit.moved_vertices)
        if (from == end) now = to;
      EXPECT_EQ(surface.control_mesh().position(now)[2], 0.0);
    }
  }
}

// Index after an edit of a vertex that existed before it.
int32_t after_edit(const mesh::TopologyEdit& edit, int32_t v) {
  for (const auto& [from, to] : edit.moved_vertices)
    if (from == v) return to;
  return v;
}

std::array<double, 3> limit_point_of(const subdiv::Surface& surface, int32_t v) {
  std::vector<double> all(3 * surface.control_mesh().vertex_count());
  surface.limit_points(0, all.data(), nullptr);
  return {all[3 * v], all[3 * v + 1], all[3 * v + 2]};
}

// The limit height of the section at each directrix vertex, in the plane
// through the vertex normal to the directrix (the meridian-like plane of a
// surface of revolution): `plane_at(i)` gives it.
template <typename PlaneAt>
std::vector<Measure> measures_around(const LimitMesh& limit, std::size_t n, PlaneAt plane_at,
                                     const std::vector<Point2>& base) {
  std::vector<Measure> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(measure(cross_section(limit, plane_at(i)), base));
  return out;
}

// A closed rib round a torus: every copy is a rotated twin, so the limit
// cross-section is the same at every directrix vertex, d(0) (the seam) included.
TEST(SweepLimit, ClosedRibRoundATorusHasNoSeam) {
  const int nu = 12, nv = 8;
  subdiv::Surface surface(to_mesh_data(test::torus(nu, nv)), {});
  FeatureParams rib = feature(FeatureClass::rib, {}, {{-0.2, 0, 0}, {-0.1, 0, 0.15}, {0.1, 0, 0.15}, {0.2, 0, 0}});
  for (int i = 0; i < nu; ++i) rib.directrix.vertices.push_back(i);  // the outer equator
  rib.directrix.closed = true;
  const double pi = std::acos(-1.0);
  const auto plane_at = [&](std::size_t i) {
    const double a = 2 * pi * static_cast<double>(i) / nu;
    const Vec3 out{std::cos(a), std::sin(a), 0};
    return CuttingPlane{curves::scale(out, 4.0), {-std::sin(a), std::cos(a), 0}, {0, 0, 1}, out, 0.9};
  };
  subdiv::Surface plain(surface);
  const std::vector<Point2> base = cross_section(limit_mesh(plain, refinement_level), plane_at(0));
  insert(surface, rib);
  const std::vector<Measure> around = measures_around(limit_mesh(surface, refinement_level), nu, plane_at, base);
  for (const Measure& m : around) {
    EXPECT_NEAR(m.height, around[0].height, 1e-9);
    EXPECT_NEAR(m.width, around[0].width, 1e-4);  // the base is sampled in one plane
  }
  EXPECT_GT(around[0].height, 0.1);
  EXPECT_GT(around[0].width, 0.15);
}

// A rib round a vase of revolution whose bottom pole is an extraordinary
// vertex: in a meridian plane through a directrix vertex the limit is the
// B-spline of the meridian's control polygon, its radii shrunk by the
// periodic B-spline's factor (4 + 2 cos(2 pi / segments)) / 6 round the axis.
TEST(SweepLimit, RibRoundAVaseMatchesTheMeridianBSplineAndLeavesThePoleAlone) {
  const int rings = 9, segments = 16;
  subdiv::Surface surface(to_mesh_data(test::vase_of_revolution(rings, segments)), {});
  const std::array<double, 3> pole_before = limit_point_of(surface, 0);
  subdiv::Surface plain(surface);
  const double section_size = 0.3;
  FeatureParams rib = feature(FeatureClass::rib, {}, {{-0.15, 0, 0}, {-0.07, 0, 0.15}, {0.07, 0, 0.15}, {0.15, 0, 0}});
  const int ring = 5;
  for (int s = 0; s < segments; ++s) rib.directrix.vertices.push_back(1 + (ring - 1) * segments + s);
  rib.directrix.closed = true;
  const InsertionResult done = insert(surface, rib);
  // The pole and its fan are outside the area: same index, same position, same limit point.
  EXPECT_EQ(after_edit(done.edit, 0), 0);
  EXPECT_EQ(surface.control_mesh().position(0)[2], 0.0);
  EXPECT_EQ(surface.control_mesh().valence(0), static_cast<std::size_t>(segments));
  const std::array<double, 3> pole_after = limit_point_of(surface, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(pole_after[c], pole_before[c], 1e-14);

  // The meridian plane y = 0 (x > 0), through directrix vertex 0; across is
  // the meridian's tangent there, up its outward normal.
  const double z0 = 0.5 * ring, r0 = 1.0 + 0.35 * std::sin(0.9 * ring);
  const double slope = 0.35 * 0.9 * std::cos(0.9 * ring) / 0.5;  // about dr/dz of the control profile
  const Vec3 tangent = subdiv::normalized({slope, 0, 1});
  const Vec3 normal{tangent[2], 0, -tangent[0]};
  const CuttingPlane meridian{{r0, 0, z0}, {0, 1, 0}, tangent, normal, 1.3};
  const std::vector<Point2> limit = cross_section(limit_mesh(surface, refinement_level), meridian);
  const double shrink = (4 + 2 * std::cos(2 * std::acos(-1.0) / segments)) / 6;
  std::vector<Point2> control;
  const mesh::ControlMesh& mesh = surface.control_mesh();
  for (int32_t w = 0; w < static_cast<int32_t>(mesh.vertex_count()); ++w) {
    const Vec3& p = mesh.position(w);
    if (std::fabs(p[1]) > 1e-9 || p[0] <= 0 || curves::distance(p, meridian.origin) > meridian.radius) continue;
    control.push_back(in_plane(meridian, {shrink * p[0], 0, p[2]}));
  }
  std::sort(control.begin(), control.end());
  ASSERT_EQ(control.size(), 4u + 4);  // two rings below and above, the 4 section points
  const std::vector<Point2> base = cross_section(limit_mesh(plain, refinement_level), meridian);
  expect_matches_bspline(limit, control, 0.02 * section_size, base);
  // And the seam: the same height in every meridian through a directrix vertex.
  const double pi = std::acos(-1.0);
  const auto plane_at = [&](std::size_t i) {
    const double a = 2 * pi * static_cast<double>(i) / segments, c = std::cos(a), s = std::sin(a);
    return CuttingPlane{{c * r0, s * r0, z0}, {-s, c, 0}, {c * tangent[0], s * tangent[0], tangent[2]},
                        {c * normal[0], s * normal[0], normal[2]}, 1.3};
  };
  const std::vector<Measure> around = measures_around(limit_mesh(surface, refinement_level), segments, plane_at, base);
  for (const Measure& m : around) EXPECT_NEAR(m.height, around[0].height, 1e-9);
  EXPECT_GT(around[0].height, 0.5 * 0.15);  // the rib stands out all round
}

// A ridge of infinitely sharp crease along row 1, far from a rib on row 5:
// after refinement the limit still runs along the ridge's crest (a smooth
// ridge would sag to 2/3 of it), and the rib's cross-section is unchanged.
TEST(SweepLimit, CreasesOutsideTheAreaSurviveRefinement) {
  const int nx = 12, ny = 9;
  mesh::MeshData data = to_mesh_data(test::grid(nx, ny, [](int, int j) { return j == 1 ? 0.5 : 0.0; }));
  for (int i = 0; i < nx; ++i) data.creases.push_back({1 * (nx + 1) + i, 1 * (nx + 1) + i + 1, 10.0});
  subdiv::Surface surface(data, {});
  const int32_t crest = 1 * (nx + 1) + 6;
  const std::array<double, 3> crest_before = limit_point_of(surface, crest);
  ASSERT_NEAR(crest_before[2], 0.5, 1e-12);
  const InsertionResult done = insert(surface, feature(FeatureClass::rib, grid_row(5, 2, 10, nx)));
  const std::array<double, 3> crest_after = limit_point_of(surface, after_edit(done.edit, crest));
  EXPECT_NEAR(crest_after[2], 0.5, 1e-12);
  // At the finest level the crease edges are still infinitely sharp.
  const LimitMesh limit = limit_mesh(surface, refinement_level);
  std::vector<mesh::CreaseEdge> creases;
  surface.level_creases(refinement_level, creases);
  EXPECT_EQ(creases.size(), static_cast<std::size_t>(nx) << refinement_level);
  for (const auto& c : creases) EXPECT_EQ(c.sharpness, 10.0);  // infinitely sharp stays so
  const CuttingPlane plane = across_grid_row(6, 5);
  expect_matches_bspline(cross_section(limit, plane), control_polygon(surface.control_mesh(), plane), 0.02 * 0.6);
}

}  // namespace
}  // namespace linea::sweep
