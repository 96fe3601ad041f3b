// Unit tests of the sampled fields: field_value of every kind by hand, limit-surface fields and
// meshes, exact B-spline fields and their fallback at a pole.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/analysis/field_values.h"
#include "core/analysis/limit_curvature.h"
#include "core/bspline/bspline_surface.h"
#include "core/bspline/tessellation.h"
#include "core/subdiv/surface.h"
#include "support/core_meshes.h"

namespace linea::analysis {
namespace {

FieldSpec spec_of(FieldKind kind) {
  FieldSpec spec;
  spec.kind = kind;
  return spec;
}

TEST(FieldValue, EveryKindByHand) {
  const Vec3 q{1.0, 2.0, 0.0}, n{0.0, 0.0, 1.0};
  EXPECT_EQ(field_value(spec_of(FieldKind::gaussian), q, n, 0.25, -0.5), 0.25);
  EXPECT_EQ(field_value(spec_of(FieldKind::mean), q, n, 0.25, -0.5), -0.5);
  FieldSpec iso = spec_of(FieldKind::isophote);
  iso.line.direction = {0.0, 3.0, 3.0};  // 45 degrees to n
  EXPECT_NEAR(field_value(iso, q, n, 0, 0), std::sqrt(0.5), 1e-15);
  // Highlight: B = x, A = (0, 5, 3): <x cross z, A - Q> = <-y, (-1, 3, 3)> = -3.
  FieldSpec highlight = spec_of(FieldKind::highlight);
  highlight.line = {{0.0, 5.0, 3.0}, {2.0, 0.0, 0.0}};
  EXPECT_NEAR(field_value(highlight, q, n, 0, 0), -3.0, 1e-15);
  // Silhouette from an eye straight above: 1; from an eye in the tangent plane: 0.
  FieldSpec silhouette = spec_of(FieldKind::silhouette);
  silhouette.eye = {1.0, 2.0, 7.0};
  EXPECT_NEAR(field_value(silhouette, q, n, 0, 0), 1.0, 1e-15);
  silhouette.eye = {4.0, 6.0, 0.0};
  EXPECT_NEAR(field_value(silhouette, q, n, 0, 0), 0.0, 1e-15);
  silhouette.eye = q;  // no direction to the eye
  EXPECT_EQ(field_value(silhouette, q, n, 0, 0), 0.0);
  // Reflection: eye above Q's neighbour; the ray reflected at Q meets a line through its path.
  FieldSpec reflection = spec_of(FieldKind::reflection);
  reflection.eye = {0.0, 2.0, 1.0};
  reflection.line = {{2.0, 0.0, 1.0}, {0.0, 1.0, 0.0}};  // the reflected ray passes (2, 2, 1)
  EXPECT_NEAR(field_value(reflection, q, n, 0, 0), 0.0, 1e-15);
  reflection.line.point = {2.0, 0.0, 1.5};  // moved up by 0.5, off the ray
  EXPECT_GT(std::abs(field_value(reflection, q, n, 0, 0)), 0.1);
}

TEST(LimitFields, PlaneMeshAndValues) {
  const subdiv::Surface s(test::to_mesh_data(test::flat_grid(4, 3)), {});
  const mesh::MeshData m = limit_level_mesh(s, 0);
  EXPECT_EQ(m.face_sizes.size(), 12u);
  ASSERT_EQ(m.vertex_count(), 20u);
  for (std::size_t v = 0; v < 20; ++v) EXPECT_NEAR(m.positions[3 * v + 2], 0.0, 1e-15);
  FieldSpec iso = spec_of(FieldKind::isophote);
  for (double value : limit_field_values(s, 0, iso)) EXPECT_NEAR(value, 1.0, 1e-12);
  for (double value : limit_field_values(s, 0, spec_of(FieldKind::gaussian)))
    EXPECT_NEAR(value, 0.0, 1e-12);
}

TEST(LimitFields, CurvatureKindsAreTheVertexSamples) {
  subdiv::Surface s(test::to_mesh_data(test::torus(8, 6)), {});
  s.refine(1);
  const auto samples = LimitCurvature(s, 1).at_vertices();
  const auto k = limit_field_values(s, 1, spec_of(FieldKind::gaussian));
  const auto h = limit_field_values(s, 1, spec_of(FieldKind::mean));
  ASSERT_EQ(k.size(), samples.size());
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_EQ(k[i], samples[i].gaussian);
    EXPECT_EQ(h[i], samples[i].mean);
  }
}

// The cylinder x^2 + z^2 = 4 as a rational quadratic arc in (x, z) times a line in y.
bspline::BSplineSurface half_cylinder() {
  const double s = std::sqrt(0.5);
  std::vector<bspline::Vec3> points;
  std::vector<double> weights;
  const double arc[3][2] = {{2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      points.push_back({arc[i][0], 3.0 * j, arc[i][1]});
      weights.push_back(i == 1 ? s : 1.0);
    }
  return bspline::BSplineSurface::uniform(2, 1, 3, 2, points, weights);
}

TEST(BSplineFields, ExactValuesOnATessellation) {
  const bspline::BSplineSurface s = half_cylinder();
  const bspline::SurfaceSampling grid = bspline::tessellate(s, 9, 3);
  const auto h = bspline_field_values(s, spec_of(FieldKind::mean), grid);
  const auto k = bspline_field_values(s, spec_of(FieldKind::gaussian), grid);
  ASSERT_EQ(h.size(), 27u);
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_NEAR(std::abs(h[i]), 0.25, 1e-12);  // |H| = 1 / (2 r)
    EXPECT_NEAR(k[i], 0.0, 1e-12);
  }
}

TEST(BSplineFields, APoleFallsBackToTheNeighbouringNormal) {
  // A triangle-like patch: the whole u = 0 edge collapses into one point.
  const std::vector<bspline::Vec3> points{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const bspline::BSplineSurface s = bspline::BSplineSurface::uniform(1, 1, 2, 2, points);
  ASSERT_FALSE(s.try_normal(0.0, 0.0).has_value());
  FieldSpec iso = spec_of(FieldKind::isophote);
  EXPECT_NEAR(std::abs(bspline_field_value(s, iso, 0.0, 0.0)), 1.0, 1e-9);  // the plane's normal
  EXPECT_EQ(bspline_field_value(s, spec_of(FieldKind::gaussian), 0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace linea::analysis
