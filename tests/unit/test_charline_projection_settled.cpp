// Unit tests of the measurement's early Newton stop: the same foot points as a projection run to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/bspline/bspline_surface.h"
#include "core/charline/projection.h"
#include "core/curves/vec3_ops.h"
#include "support/charline_patches.h"

namespace {

using linea::bspline::BSplineSurface;
using linea::charline::project_point_from;
using linea::charline::SurfaceProjection;
using linea::curves::Vec3;

TEST(CharlineProjectionSettled, StopsAtTheSameFootPoints) {
  for (const int degree : {3, 5}) {
    const BSplineSurface surface = linea::test::flat_patch(12, degree, 0.2);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> any(0.1, 0.9);
    std::uniform_real_distribution<double> offset(-0.05, 0.05);
    std::uniform_real_distribution<double> start_shift(-0.02, 0.02);
    int compared = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const double u = any(rng), v = any(rng);
      // Off the surface along its normal (the foot point is (u, v)), or on it.
      const double h = trial % 5 == 0 ? 0.0 : offset(rng);
      const Vec3 query = linea::curves::add_scaled(surface.point(u, v), surface.normal(u, v), h);
      const double u0 = u + start_shift(rng), v0 = v + start_shift(rng);
      const SurfaceProjection full = project_point_from(surface, query, u0, v0);
      const SurfaceProjection settled = project_point_from(surface, query, u0, v0, 1e-12);
      ASSERT_TRUE(full.converged);
      EXPECT_TRUE(settled.converged) << "trial " << trial;
      EXPECT_NEAR(settled.distance, full.distance, 1e-14) << "trial " << trial;
      EXPECT_NEAR(settled.distance, std::abs(h), 1e-12) << "trial " << trial;
      // The squared distance is flat at the foot point: once a step can gain
      // no more than its rounding, (u, v) may still be a few 1e-9 off (here
      // |Pu|, |Pv| ~ 1 and a distance up to 0.05 allow about 2e-8) while the
      // distance is exact.
      EXPECT_NEAR(settled.u, u, 1e-7) << "trial " << trial;
      EXPECT_NEAR(settled.v, v, 1e-7) << "trial " << trial;
      EXPECT_LE(linea::curves::distance(settled.point, surface.point(settled.u, settled.v)), 0.0);
      ++compared;
    }
    EXPECT_EQ(compared, 200);
  }
}

}  // namespace
