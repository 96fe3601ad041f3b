// Unit tests of a B-spline history's character line re-applied without a solve when the surface before it is unchanged.
#include <gtest/gtest.h>

#include <cstring>

#include "core/bspline_model/bspline_model.h"
#include "support/charline_patches.h"

namespace linea::bspline_model {
namespace {

using bspline::BSplineSurface;

BSplineSurface plate() { return test::flat_patch(10, 3); }

CharlineParams ridge(double lift) {
  CharlineParams p;
  p.targets.push_back({{{0.4, 0.5, lift}, {0.6, 0.5, lift}}, {}});
  curves::Polyline circle = test::circle(0.5, 0.5, 0.3, 16);
  circle.points.push_back(circle.points.front());
  p.limiting.push_back(circle.points);
  p.target_points = 4;
  p.limiting_points = 12;
  p.adaptive_epsilon = 0.0;
  p.knots_auto = false;
  return p;
}

bool identical(const BSplineSurface& a, const BSplineSurface& b) {
  return a.count_u() == b.count_u() && a.count_v() == b.count_v() && a.knots_u().knots() == b.knots_u().knots() &&
         a.knots_v().knots() == b.knots_v().knots() &&
         std::memcmp(a.control_points().data(), b.control_points().data(),
                     a.control_points().size() * sizeof(Vec3)) == 0;
}

TEST(BSplineModelCharlineReuse, SwappingTwoMovesBeforeALineReappliesItBitForBit) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.move_control_point(s, 0, 9, {0.0, 1.0, 0.2});
  model.move_control_point(s, 9, 0, {1.0, 0.0, 0.2});
  model.apply_charline(s, ridge(0.05));
  const BSplineSurface applied = s;

  // The two moves commute: the surface before the line is the same bits.
  model.reorder(s, 0, 1);
  EXPECT_EQ(model.last_charline_solves(), 0u);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(s, applied));
  BSplineSurface fresh = plate();
  BSplineModel scratch;
  scratch.move_control_point(fresh, 9, 0, {1.0, 0.0, 0.2});
  scratch.move_control_point(fresh, 0, 9, {0.0, 1.0, 0.2});
  scratch.apply_charline(fresh, ridge(0.05));
  EXPECT_TRUE(identical(s, fresh));
  model.undo(s);
  EXPECT_EQ(model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(s, applied));
}

TEST(BSplineModelCharlineReuse, AChangedSurfaceBeforeTheLineSolvesItAgain) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.move_control_point(s, 0, 9, {0.0, 1.0, 0.2});
  model.apply_charline(s, ridge(0.05));
  const BSplineSurface applied = s;
  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
  BSplineSurface fresh = plate();
  BSplineModel scratch;
  scratch.apply_charline(fresh, ridge(0.05));
  EXPECT_TRUE(identical(s, fresh));
  model.undo(s);
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_TRUE(identical(s, applied));
  // An edit of the line itself is always solved.
  ASSERT_TRUE(model.set_params(s, 1, ridge(0.07)).empty());
  EXPECT_EQ(model.last_charline_solves(), 1u);
  EXPECT_EQ(model.last_charline_reuses(), 0u);
}

}  // namespace
}  // namespace linea::bspline_model
