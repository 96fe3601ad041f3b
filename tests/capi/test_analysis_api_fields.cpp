// C API tests of surface interrogation: principal curvatures against analytic surfaces, fields,
// light lines, deviation and statistics, on subdivision and B-spline surfaces.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "support/capi_bsplines.h"
#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::BSplineGuard;
using linea::test::create;
using linea::test::SurfaceGuard;

const double pi = std::acos(-1.0);

std::string message() { return linea_last_error_message(); }

std::size_t vertex_count(linea_surface s, int32_t level) {
  size_t count = 0;
  EXPECT_EQ(linea_surface_level_counts(s, level, &count, nullptr, nullptr), LINEA_OK);
  return count;
}

linea_field_options field_options(linea_field field) {
  linea_field_options o;
  EXPECT_EQ(linea_field_options_init(&o), LINEA_OK);
  o.field = field;
  return o;
}

// Principal curvatures of the height field z = f(x, y) from its derivatives
// (Monge patch, normal upwards): k1 >= k2.
struct Principal {
  double k1, k2;
};
Principal monge(double fx, double fy, double fxx, double fxy, double fyy) {
  const double w = 1 + fx * fx + fy * fy;
  const double gaussian = (fxx * fyy - fxy * fxy) / (w * w);
  const double mean = ((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) /
                      (2 * std::pow(w, 1.5));
  const double d = std::sqrt(std::max(0.0, mean * mean - gaussian));
  return {mean + d, mean - d};
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// ---- B-spline principal curvatures: exact surfaces, tolerance 1e-9 -------------------------

TEST(BSplineCurvatureApi, SphereOctantIsUmbilicWithCurvatureOneOverR) {
  const double r = 2.5;
  BSplineGuard g{linea::test::sphere_octant(r)};
  for (double u : {0.0, 0.2, 0.5, 0.8})
    for (double v : {0.0, 0.3, 0.7, 1.0}) {
      double k1 = 0, k2 = 0, d1[3], d2[3], n[3], p[3], gaussian = 0, mean = 0;
      ASSERT_EQ(linea_bspline_curvature(g.s, u, v, &k1, &k2, d1, d2), LINEA_OK) << message();
      ASSERT_EQ(linea_bspline_evaluate(g.s, u, v, p, nullptr, nullptr, n, &gaussian, &mean),
                LINEA_OK);
      EXPECT_NEAR(gaussian, 1 / (r * r), 1e-12) << u << ", " << v;
      EXPECT_NEAR(mean, 1 / r, 1e-12) << u << ", " << v;
      // k = H ± sqrt(H² − K): at an umbilic the square root turns round-off of
      // 1e-16 into 1e-8, hence the looser tolerance of the principal values.
      EXPECT_NEAR(k1, 1 / r, 1e-7) << u << ", " << v;
      EXPECT_NEAR(k2, 1 / r, 1e-7) << u << ", " << v;
      // Any orthonormal tangent pair is principal at an umbilic.
      EXPECT_NEAR(dot3(d1, d1), 1.0, 1e-9);
      EXPECT_NEAR(dot3(d2, d2), 1.0, 1e-9);
      EXPECT_NEAR(dot3(d1, d2), 0.0, 1e-9);
      EXPECT_NEAR(dot3(d1, n), 0.0, 1e-9);
      EXPECT_NEAR(dot3(d2, n), 0.0, 1e-9);
    }
}

TEST(BSplineCurvatureApi, CylinderBendsAlongTheCircleOnly) {
  const double r = 1.5;
  BSplineGuard g{linea::test::quarter_cylinder(r, 2.0)};
  for (double u : {0.1, 0.5, 0.9})
    for (double v : {0.0, 0.5, 1.0}) {
      double k1 = 0, k2 = 0, d1[3], d2[3], p[3];
      ASSERT_EQ(linea_bspline_curvature(g.s, u, v, &k1, &k2, d1, d2), LINEA_OK) << message();
      ASSERT_EQ(linea_bspline_evaluate(g.s, u, v, p, nullptr, nullptr, nullptr, nullptr, nullptr),
                LINEA_OK);
      EXPECT_NEAR(k1, 0.0, 1e-9);
      EXPECT_NEAR(k2, -1 / r, 1e-9);
      EXPECT_NEAR(std::abs(d1[2]), 1.0, 1e-9);  // along the axis
      const double tangent[3] = {-p[1] / r, p[0] / r, 0.0};
      EXPECT_NEAR(std::abs(dot3(d2, tangent)), 1.0, 1e-9);  // along the circle
    }
}

TEST(BSplineCurvatureApi, SaddleMatchesTheMongeFormulas) {
  BSplineGuard g{linea::test::saddle()};
  for (double u : {0.1, 0.5, 0.75})
    for (double v : {0.2, 0.5, 0.9}) {
      const double x = 2 * u - 1, y = 2 * v - 1;
      const Principal expected = monge(2 * x, -2 * y, 2, 0, -2);
      double k1 = 0, k2 = 0;
      ASSERT_EQ(linea_bspline_curvature(g.s, u, v, &k1, &k2, nullptr, nullptr), LINEA_OK);
      EXPECT_NEAR(k1, expected.k1, 1e-9) << x << ", " << y;
      EXPECT_NEAR(k2, expected.k2, 1e-9) << x << ", " << y;
    }
  double k1 = 0, d1[3], d2[3];
  ASSERT_EQ(linea_bspline_curvature(g.s, 0.5, 0.5, &k1, nullptr, d1, d2), LINEA_OK);
  EXPECT_NEAR(k1, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(d1[0]), 1.0, 1e-12);  // z = x^2 bends up along x
  EXPECT_NEAR(std::abs(d2[1]), 1.0, 1e-12);
}

// ---- Subdivision principal curvatures -------------------------------------------------------

// Height grids reproduce quadratics exactly (up to a constant): interior
// vertices of a refined level match the analytic surface to 1e-6.
TEST(LimitPrincipalApi, SaddleAndParabolicCylinderGrids) {
  const int n = 8;
  struct Shape {
    const char* name;
    double a, b;  // z = a x^2 + b y^2
  };
  for (const Shape shape : {Shape{"saddle", 0.1, -0.08}, Shape{"cylinder", 0.12, 0.0}}) {
    SurfaceGuard g{create(linea::test::grid(n, n, [&](int i, int j) {
      const double x = i - n / 2, y = j - n / 2;
      return shape.a * x * x + shape.b * y * y;
    }))};
    ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
    const std::size_t count = vertex_count(g.s, 2);
    std::vector<double> p(3 * count), k1(count), k2(count), d1(3 * count), d2(3 * count);
    ASSERT_EQ(linea_surface_limit_points(g.s, 2, p.data(), nullptr, count), LINEA_OK);
    ASSERT_EQ(linea_surface_limit_principal(g.s, 2, k1.data(), k2.data(), d1.data(), d2.data(),
                                            count),
              LINEA_OK)
        << message();
    int checked = 0, on_axis = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const double px = p[3 * i], py = p[3 * i + 1];
      if (px < 2.0 || px > n - 2.0 || py < 2.0 || py > n - 2.0) continue;
      const double x = px - n / 2, y = py - n / 2;
      const Principal e = monge(2 * shape.a * x, 2 * shape.b * y, 2 * shape.a, 0, 2 * shape.b);
      EXPECT_NEAR(k1[i], e.k1, 1e-6) << shape.name << " at " << x << ", " << y;
      EXPECT_NEAR(k2[i], e.k2, 1e-6) << shape.name << " at " << x << ", " << y;
      ++checked;
      if (std::abs(y) < 1e-9) {
        // On y = 0 the x section bends most (a > 0 > b, or b = 0): direction1 is its tangent.
        const double fx = 2 * shape.a * x, len = std::sqrt(1 + fx * fx);
        const double tangent[3] = {1 / len, 0.0, fx / len};
        EXPECT_NEAR(std::abs(dot3(&d1[3 * i], tangent)), 1.0, 1e-6) << shape.name;
        EXPECT_NEAR(std::abs(d2[3 * i + 1]), 1.0, 1e-6) << shape.name;
        ++on_axis;
      }
    }
    EXPECT_GT(checked, 100) << shape.name;
    EXPECT_GT(on_axis, 5) << shape.name;
  }
}

// A Catmull-Clark sphere only approximates a sphere: at the limit points of
// a refined 16 x 32 UV sphere away from the poles both principal curvatures
// are within 2% of -1/rho (outward normals), rho the point's distance to the centre.
TEST(LimitPrincipalApi, RefinedSphereIsNearlyUmbilic) {
  SurfaceGuard g{create(linea::test::uv_sphere(16, 32))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const std::size_t count = vertex_count(g.s, 2);
  std::vector<double> p(3 * count), k1(count), k2(count);
  ASSERT_EQ(linea_surface_limit_points(g.s, 2, p.data(), nullptr, count), LINEA_OK);
  ASSERT_EQ(linea_surface_limit_principal(g.s, 2, k1.data(), k2.data(), nullptr, nullptr, count),
            LINEA_OK);
  int checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double rho = std::sqrt(dot3(&p[3 * i], &p[3 * i]));
    if (std::abs(p[3 * i + 2]) > 0.7 * rho) continue;
    EXPECT_NEAR(k1[i] * rho, -1.0, 0.02) << "vertex " << i;
    EXPECT_NEAR(k2[i] * rho, -1.0, 0.02) << "vertex " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(LimitPrincipalApi, AgreesWithGaussianAndMean) {
  SurfaceGuard g{create(linea::test::torus(8, 6))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::size_t count = vertex_count(g.s, 1);
  std::vector<double> k1(count), k2(count), gaussian(count), mean(count);
  ASSERT_EQ(linea_surface_limit_principal(g.s, 1, k1.data(), k2.data(), nullptr, nullptr, count),
            LINEA_OK);
  ASSERT_EQ(linea_surface_limit_curvature(g.s, 1, gaussian.data(), mean.data(), count), LINEA_OK);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_GE(k1[i], k2[i]);
    EXPECT_NEAR(k1[i] * k2[i], gaussian[i], 1e-9);
    EXPECT_NEAR((k1[i] + k2[i]) / 2, mean[i], 1e-12);
  }
}

// ---- Fields ---------------------------------------------------------------------------------

TEST(FieldOptionsApi, Defaults) {
  linea_field_options o;
  std::memset(&o, 0xab, sizeof(o));
  ASSERT_EQ(linea_field_options_init(&o), LINEA_OK);
  EXPECT_EQ(o.struct_size, sizeof(o));
  EXPECT_EQ(o.field, LINEA_FIELD_GAUSSIAN);
  EXPECT_EQ(o.light_direction[0], 0.0);
  EXPECT_EQ(o.light_direction[2], 1.0);
  EXPECT_EQ(o.light_point[1], 0.0);
  EXPECT_EQ(o.eye[0], 3.0);
  EXPECT_EQ(o.eye[1], -4.0);
  EXPECT_EQ(o.reference, nullptr);
  EXPECT_EQ(o.reference_level, -1);
}

TEST(FieldValuesApi, SurfaceCurvatureFieldsMatchTheCurvatureCall) {
  SurfaceGuard g{create(linea::test::torus(8, 6))};
  ASSERT_EQ(linea_surface_refine(g.s, 1), LINEA_OK);
  const std::size_t n = vertex_count(g.s, 1);
  std::vector<double> gaussian(n), mean(n), fk(n), fh(n);
  ASSERT_EQ(linea_surface_limit_curvature(g.s, 1, gaussian.data(), mean.data(), n), LINEA_OK);
  linea_field_options o = field_options(LINEA_FIELD_GAUSSIAN);
  ASSERT_EQ(linea_surface_field_values(g.s, 1, &o, fk.data(), n), LINEA_OK) << message();
  o.field = LINEA_FIELD_MEAN;
  ASSERT_EQ(linea_surface_field_values(g.s, 1, &o, fh.data(), n), LINEA_OK) << message();
  EXPECT_EQ(fk, gaussian);
  EXPECT_EQ(fh, mean);
}

TEST(FieldValuesApi, LightFieldsOfAPlane) {
  // The flat grid's limit points are its vertices (0..4, 0..3, 0); normals +z.
  SurfaceGuard g{create(linea::test::flat_grid(4, 3))};
  const std::size_t n = vertex_count(g.s, 0);
  std::vector<double> p(3 * n), values(n);
  ASSERT_EQ(linea_surface_limit_points(g.s, 0, p.data(), nullptr, n), LINEA_OK);
  linea_field_options o = field_options(LINEA_FIELD_ISOPHOTE);
  o.light_direction[0] = 1.0;  // B = (1, 0, 1): 45 degrees to the normal
  ASSERT_EQ(linea_surface_field_values(g.s, 0, &o, values.data(), n), LINEA_OK) << message();
  for (double v : values) EXPECT_NEAR(v, std::sqrt(0.5), 1e-12);
  // Highlight with B = x, A = 0: <B x N, A - Q> = <-y, -Q> = Q.y.
  o = field_options(LINEA_FIELD_HIGHLIGHT);
  o.light_direction[0] = 2.0;
  o.light_direction[2] = 0.0;
  ASSERT_EQ(linea_surface_field_values(g.s, 0, &o, values.data(), n), LINEA_OK) << message();
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(values[i], p[3 * i + 1], 1e-12);
  // Silhouette from an eye at height 2 above (2, 1.5): cos of the angle to the eye.
  o = field_options(LINEA_FIELD_SILHOUETTE);
  o.eye[0] = 2.0;
  o.eye[1] = 1.5;
  o.eye[2] = 2.0;
  ASSERT_EQ(linea_surface_field_values(g.s, 0, &o, values.data(), n), LINEA_OK) << message();
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = 2.0 - p[3 * i], dy = 1.5 - p[3 * i + 1];
    EXPECT_NEAR(values[i], 2.0 / std::sqrt(dx * dx + dy * dy + 4.0), 1e-12);
  }
}

TEST(FieldValuesApi, BSplineGridIsExact) {
  const double r = 2.0;
  BSplineGuard g{linea::test::sphere_octant(r)};
  const int32_t su = 5, sv = 4;
  std::vector<double> values(su * sv);
  linea_field_options o = field_options(LINEA_FIELD_GAUSSIAN);
  ASSERT_EQ(linea_bspline_field_values(g.s, &o, su, sv, values.data(), values.size()), LINEA_OK)
      << message();
  // Sample (a, b) at u = a / 4, v = b / 3; the pole row (a = 4) is degenerate: 0.
  for (int a = 0; a < su; ++a)
    for (int b = 0; b < sv; ++b)
      EXPECT_NEAR(values[a * sv + b], a == su - 1 ? 0.0 : 1 / (r * r), 1e-9) << a << ", " << b;
  // Isophotes against B = z: the inward normal gives -cos of the polar angle.
  o = field_options(LINEA_FIELD_ISOPHOTE);
  ASSERT_EQ(linea_bspline_field_values(g.s, &o, su, sv, values.data(), values.size()), LINEA_OK);
  for (int a = 0; a < su; ++a)
    for (int b = 0; b < sv; ++b) {
      double p[3];
      ASSERT_EQ(linea_bspline_evaluate(g.s, a / 4.0, b / 3.0, p, nullptr, nullptr, nullptr,
                                       nullptr, nullptr),
                LINEA_OK);
      EXPECT_NEAR(values[a * sv + b], -p[2] / r, 1e-9) << a << ", " << b;
    }
}

// ---- Light lines ----------------------------------------------------------------------------

struct Polylines {
  std::vector<double> points;
  std::vector<int32_t> sizes, closed;
};

template <typename Call>
Polylines read_polylines(Call call) {
  size_t point_count = 0, line_count = 0;
  EXPECT_EQ(call(&point_count, &line_count, nullptr, 0, nullptr, nullptr, 0), LINEA_OK)
      << message();
  Polylines out;
  out.points.assign(3 * point_count, 0.0);
  out.sizes.assign(line_count, 0);
  out.closed.assign(line_count, 0);
  size_t again_points = 0, again_lines = 0;
  EXPECT_EQ(call(&again_points, &again_lines, out.points.data(), point_count, out.sizes.data(),
                 out.closed.data(), line_count),
            LINEA_OK)
      << message();
  EXPECT_EQ(again_points, point_count);
  EXPECT_EQ(again_lines, line_count);
  std::size_t total = 0;
  for (int32_t s : out.sizes) total += static_cast<std::size_t>(s);
  EXPECT_EQ(total, point_count);
  return out;
}

double polar_angle(const double* p) {
  return std::acos(p[2] / std::sqrt(dot3(p, p)));
}

// Isophotes of a sphere against B = z are circles of latitude: the curve
// <N, B> = cos(theta) sits at polar angle theta.
TEST(LightLinesApi, SubdivisionSphereIsophotesAreCirclesAtTheirAngle) {
  SurfaceGuard g{create(linea::test::uv_sphere(16, 32))};
  ASSERT_EQ(linea_surface_refine(g.s, 2), LINEA_OK);
  const linea_field_options o = field_options(LINEA_FIELD_ISOPHOTE);
  for (double degrees : {40.0, 70.0, 90.0, 120.0}) {
    const double theta = degrees * pi / 180;
    const Polylines lines = read_polylines([&](auto... args) {
      return linea_surface_light_lines(g.s, 2, &o, std::cos(theta), args...);
    });
    ASSERT_EQ(lines.sizes.size(), 1u) << degrees;
    EXPECT_EQ(lines.closed[0], 1) << degrees;  // a closed circle
    EXPECT_GT(lines.sizes[0], 64) << degrees;
    // Tolerance: the Catmull-Clark sphere's normals deviate from radial by < 0.01 rad.
    for (int32_t k = 0; k < lines.sizes[0]; ++k)
      EXPECT_NEAR(polar_angle(&lines.points[3 * k]), theta, 0.01) << degrees << " point " << k;
  }
}

TEST(LightLinesApi, BSplineSphereIsophotesAreArcsAtTheirAngle) {
  const double r = 3.0;
  BSplineGuard g{linea::test::sphere_octant(r)};
  linea_field_options o = field_options(LINEA_FIELD_ISOPHOTE);
  o.light_direction[2] = -1.0;  // the octant's normals point inwards
  for (double degrees : {20.0, 45.0, 80.0}) {
    const double theta = degrees * pi / 180;
    const Polylines lines = read_polylines([&](auto... args) {
      return linea_bspline_light_lines(g.s, &o, 64, std::cos(theta), args...);
    });
    ASSERT_EQ(lines.sizes.size(), 1u) << degrees;
    EXPECT_EQ(lines.closed[0], 0);  // a quarter circle, from the xz to the yz plane
    const int32_t m = lines.sizes[0];
    ASSERT_GT(m, 10);
    // Tolerance: chords between exact samples 1/64 of a quarter circle apart.
    for (int32_t k = 0; k < m; ++k) {
      EXPECT_NEAR(polar_angle(&lines.points[3 * k]), theta, 2e-3) << degrees << " point " << k;
      EXPECT_NEAR(std::sqrt(dot3(&lines.points[3 * k], &lines.points[3 * k])), r, 2e-3 * r);
    }
    const double* first = &lines.points[0];
    const double* last = &lines.points[3 * (m - 1)];
    EXPECT_NEAR(std::min(std::abs(first[1]), std::abs(last[1])), 0.0, 1e-9);  // ends on y = 0
    EXPECT_NEAR(std::min(std::abs(first[0]), std::abs(last[0])), 0.0, 1e-9);  // and on x = 0
  }
}

TEST(LightLinesApi, HighlightLineOfAPlaneIsItsTrace) {
  // Highlight with B = x through A = (0, 1.5, 0): zero where Q.y = 1.5.
  SurfaceGuard g{create(linea::test::flat_grid(4, 3))};
  linea_field_options o = field_options(LINEA_FIELD_HIGHLIGHT);
  o.light_direction[0] = 1.0;
  o.light_direction[2] = 0.0;
  o.light_point[1] = 1.5;
  const Polylines lines = read_polylines([&](auto... args) {
    return linea_surface_light_lines(g.s, 0, &o, 0.0, args...);
  });
  ASSERT_EQ(lines.sizes.size(), 1u);
  EXPECT_EQ(lines.closed[0], 0);
  for (int32_t k = 0; k < lines.sizes[0]; ++k) EXPECT_NEAR(lines.points[3 * k + 1], 1.5, 1e-12);
}

// ---- Deviation ------------------------------------------------------------------------------

TEST(DeviationApi, ItselfIsZeroAndATranslatedPlaneIsTheTranslation) {
  SurfaceGuard a{create(linea::test::flat_grid(5, 4))};
  linea::test::TestMesh moved = linea::test::flat_grid(5, 4);
  for (std::size_t i = 2; i < moved.positions.size(); i += 3) moved.positions[i] += 0.3;
  SurfaceGuard b{create(moved)};
  ASSERT_EQ(linea_surface_refine(a.s, 1), LINEA_OK);
  ASSERT_EQ(linea_surface_refine(b.s, 2), LINEA_OK);
  const std::size_t n = vertex_count(a.s, 1);
  std::vector<double> d(n, 7.0);
  ASSERT_EQ(linea_surface_deviation(a.s, 1, a.s, -1, d.data(), n), LINEA_OK) << message();
  for (double x : d) EXPECT_NEAR(x, 0.0, 1e-12);
  ASSERT_EQ(linea_surface_deviation(a.s, 1, b.s, 1, d.data(), n), LINEA_OK) << message();
  for (double x : d) EXPECT_NEAR(x, 0.3, 1e-12);
  // The same as a field.
  linea_field_options o = field_options(LINEA_FIELD_DEVIATION);
  o.reference = b.s;
  std::vector<double> field(n);
  ASSERT_EQ(linea_surface_field_values(a.s, 1, &o, field.data(), n), LINEA_OK) << message();
  for (double x : field) EXPECT_NEAR(x, 0.3, 1e-12);
}

TEST(DeviationApi, SphereToACloneAfterRefinementIsSmall) {
  SurfaceGuard a{create(linea::test::uv_sphere(8, 16))};
  linea_surface clone = nullptr;
  ASSERT_EQ(linea_surface_clone(a.s, &clone), LINEA_OK);
  SurfaceGuard b{clone};
  ASSERT_EQ(linea_surface_refine(a.s, 1), LINEA_OK);
  ASSERT_EQ(linea_surface_refine(b.s, 3), LINEA_OK);
  const std::size_t n = vertex_count(a.s, 1);
  std::vector<double> d(n);
  ASSERT_EQ(linea_surface_deviation(a.s, 1, b.s, 3, d.data(), n), LINEA_OK) << message();
  // Same limit surface: only the reference's flat faces stand between them.
  for (double x : d) EXPECT_LT(x, 5e-3);
}

// ---- Statistics -----------------------------------------------------------------------------

TEST(FieldStatisticsApi, SurfaceRegionMatchesHandValues) {
  // Highlight with B = x, A = 0 on the flat grid is the y coordinate (see above).
  SurfaceGuard g{create(linea::test::flat_grid(4, 3))};
  linea_field_options o = field_options(LINEA_FIELD_HIGHLIGHT);
  o.light_direction[0] = 1.0;
  o.light_direction[2] = 0.0;
  // Vertex (i, j) has index 5 j + i and y = j: vertices 0 (y 0), 6 (y 1), 12 (y 2), 19 (y 3).
  const int32_t region[] = {0, 6, 12, 19};
  linea_field_statistics st{};
  st.struct_size = sizeof(st);
  ASSERT_EQ(linea_surface_field_statistics(g.s, 0, &o, region, 4, &st), LINEA_OK) << message();
  EXPECT_EQ(st.count, 4u);
  EXPECT_NEAR(st.min, 0.0, 1e-12);
  EXPECT_NEAR(st.max, 3.0, 1e-12);
  EXPECT_NEAR(st.mean, 1.5, 1e-12);
  EXPECT_NEAR(st.rms, std::sqrt(14.0 / 4.0), 1e-12);
  // All 20 vertices: y = 0..3, five each.
  ASSERT_EQ(linea_surface_field_statistics(g.s, 0, &o, nullptr, 0, &st), LINEA_OK) << message();
  EXPECT_EQ(st.count, 20u);
  EXPECT_NEAR(st.mean, 1.5, 1e-12);
  EXPECT_NEAR(st.rms, std::sqrt(5.0 * 14.0 / 20.0), 1e-12);
}

TEST(FieldStatisticsApi, BSplineRectangleMatchesHandValues) {
  // Highlight with B = x, A = 0 on the plane (2u, 4v, 0) is y = 4v.
  BSplineGuard g{linea::test::plane_patch(2.0, 4.0)};
  linea_field_options o = field_options(LINEA_FIELD_HIGHLIGHT);
  o.light_direction[0] = 1.0;
  o.light_direction[2] = 0.0;
  linea_field_statistics st{};
  st.struct_size = sizeof(st);
  // v in {0.25, 0.5, 0.75}: y in {1, 2, 3}, three u samples each.
  ASSERT_EQ(linea_bspline_field_statistics(g.s, &o, 0.0, 1.0, 0.25, 0.75, 3, &st), LINEA_OK)
      << message();
  EXPECT_EQ(st.count, 9u);
  EXPECT_NEAR(st.min, 1.0, 1e-12);
  EXPECT_NEAR(st.max, 3.0, 1e-12);
  EXPECT_NEAR(st.mean, 2.0, 1e-12);
  EXPECT_NEAR(st.rms, std::sqrt(14.0 / 3.0), 1e-12);
  // Gaussian curvature of the sphere octant away from the pole: constant 1/r^2.
  BSplineGuard sphere{linea::test::sphere_octant(2.0)};
  o = field_options(LINEA_FIELD_GAUSSIAN);
  ASSERT_EQ(linea_bspline_field_statistics(sphere.s, &o, 0.0, 0.9, 0.0, 1.0, 7, &st), LINEA_OK);
  EXPECT_NEAR(st.min, 0.25, 1e-9);
  EXPECT_NEAR(st.max, 0.25, 1e-9);
  EXPECT_NEAR(st.rms, 0.25, 1e-9);
}

}  // namespace
