// Unit tests of a B-spline history's character line re-applied without a solve when an edit does
// not reach what its solve read.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/bspline/knot_insertion.h"
#include "core/bspline_model/bspline_model.h"
#include "core/bspline_model/entry_application.h"
#include "core/charline/footprint_check.h"
#include "core/error.h"
#include "support/charline_patches.h"

namespace linea::bspline_model {
namespace {

using bspline::BSplineSurface;

// A flat 24 x 24 plate over [0, 1]² with two corners raised and lowered: the
// net's bounding box is [0, 1]² x [-0.5, 0.5], so lines that lift the middle
// by a few hundredths keep its diagonal.
BSplineSurface plate() {
  const BSplineSurface flat = test::flat_patch(24, 3);
  std::vector<Vec3> points = flat.control_points();
  points[static_cast<std::size_t>(flat.index(0, 0))][2] = 0.5;
  points[static_cast<std::size_t>(flat.index(23, 23))][2] = -0.5;
  return flat.with_control_points(std::move(points));
}

// A short ridge across the middle of a circle of radius 0.12 about (cu, 0.5).
CharlineParams ridge(double cu, double lift) {
  CharlineParams p;
  p.targets.push_back({{{cu - 0.05, 0.5, lift}, {cu + 0.05, 0.5, lift}}, {}});
  curves::Polyline circle = test::circle(cu, 0.5, 0.12, 16);
  circle.points.push_back(circle.points.front());
  p.limiting.push_back(circle.points);
  p.target_points = 4;
  p.limiting_points = 12;
  p.adaptive_epsilon = 0.0;
  p.knots_auto = false;
  return p;
}

constexpr double kLeft = 0.22, kRight = 0.78;

bool identical(const BSplineSurface& a, const BSplineSurface& b) {
  return a.count_u() == b.count_u() && a.count_v() == b.count_v() &&
         a.knots_u().knots() == b.knots_u().knots() && a.knots_v().knots() == b.knots_v().knots() &&
         std::memcmp(a.control_points().data(), b.control_points().data(),
                     a.control_points().size() * sizeof(Vec3)) == 0;
}

// Applies the model's active entries one by one, with a solve for every
// line, to the base: building the edited history from scratch.
BSplineSurface from_scratch(const BSplineModel& model) {
  BSplineSurface s = *model.base();
  for (std::size_t k = 0; k < model.size(); ++k) {
    Entry entry = model.entry(k);
    apply_or_fail(s, entry);
  }
  return s;
}

// The plate with both ridges, the left one first.
struct TwoLines {
  BSplineSurface s = plate();
  BSplineModel model;
  TwoLines() {
    model.apply_charline(s, ridge(kLeft, 0.05));
    model.apply_charline(s, ridge(kRight, 0.05));
  }
};

TEST(BSplineModelCharlineLocality, EditingTheFirstOfTwoFarLinesReappliesTheSecond) {
  TwoLines t;
  ASSERT_TRUE(t.model.set_params(t.s, 0, ridge(kLeft, 0.08)).empty());
  EXPECT_EQ(t.model.last_charline_solves(), 1u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
  const BSplineSurface edited = t.s;

  t.model.undo(t.s);
  EXPECT_EQ(t.model.last_charline_solves(), 1u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
  t.model.redo(t.s);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, edited));
}

TEST(BSplineModelCharlineLocality, SuppressingOrDeletingTheFirstLineReappliesTheSecond) {
  TwoLines t;
  t.model.set_suppressed(t.s, 0, true);
  EXPECT_EQ(t.model.last_charline_solves(), 0u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
  // Restored, the first line is solved; the second keeps its result.
  t.model.set_suppressed(t.s, 0, false);
  EXPECT_EQ(t.model.last_charline_solves(), 1u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));

  t.model.remove(t.s, 0);
  EXPECT_EQ(t.model.last_charline_solves(), 0u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
  t.model.undo(t.s);
  EXPECT_EQ(t.model.last_charline_solves(), 1u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
}

// The second line with the adaptive loop, and with tangency along its
// target or sliding points: more searches, trial surfaces and rounds, the
// same rule.
TEST(BSplineModelCharlineLocality, AnAdaptiveLineWithTangencyOrSlidingIsReappliedToo) {
  for (const bool sliding : {false, true}) {
    CharlineParams right = ridge(kRight, 0.05);
    right.adaptive_epsilon = 1e-6;
    right.tangency = sliding ? Tangency::none : Tangency::target;
    right.relaxation = 0.2;
    right.sliding = sliding;
    right.target_points = 3;
    right.targets[0].points = {
        {kRight - 0.06, 0.48, 0.04}, {kRight, 0.53, 0.06}, {kRight + 0.06, 0.49, 0.04}};
    BSplineSurface s = plate();
    BSplineModel model;
    model.apply_charline(s, ridge(kLeft, 0.05));
    model.apply_charline(s, right);
    ASSERT_NE(model.applied(1).footprint, nullptr);
    ASSERT_TRUE(model.applied(1).footprint->complete);
    EXPECT_GT(model.applied(1).report.constraints_added, 0);  // the adaptive loop added points
    ASSERT_TRUE(model.set_params(s, 0, ridge(kLeft, 0.03)).empty());
    EXPECT_EQ(model.last_charline_solves(), 1u) << sliding;
    EXPECT_EQ(model.last_charline_reuses(), 1u) << sliding;
    EXPECT_TRUE(identical(s, from_scratch(model))) << sliding;
    model.set_suppressed(s, 0, true);
    EXPECT_EQ(model.last_charline_reuses(), 1u) << sliding;
    EXPECT_TRUE(identical(s, from_scratch(model))) << sliding;
  }
}

// A move before both lines, suppressed: where it lies decides which line
// keeps its result.
struct MoveThenTwoLines {
  BSplineSurface s = plate();
  BSplineModel model;
  MoveThenTwoLines(int i, int j, const Vec3& position) {
    model.move_control_point(s, i, j, position);
    model.apply_charline(s, ridge(kLeft, 0.05));
    model.apply_charline(s, ridge(kRight, 0.05));
    model.set_suppressed(s, 0, true);
  }
};

TEST(BSplineModelCharlineLocality, AFarMoveReappliesBothLines) {
  // Row 2, column 21: the corner of u small, v large, inside the bounding box.
  const Vec3 far = plate().control_point(2, 21);
  MoveThenTwoLines t(2, 21, {far[0], far[1], 0.2});
  EXPECT_EQ(t.model.last_charline_solves(), 0u);
  EXPECT_EQ(t.model.last_charline_reuses(), 2u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
  t.model.undo(t.s);
  EXPECT_EQ(t.model.last_charline_reuses(), 2u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
}

TEST(BSplineModelCharlineLocality, AMoveInsideTheSecondLinesAreaSolvesItAgain) {
  // (0.78, 0.5) is about control point (18, 12): free in the right line's area.
  const Vec3 inside = plate().control_point(18, 12);
  MoveThenTwoLines t(18, 12, {inside[0], inside[1], 0.01});
  EXPECT_EQ(t.model.last_charline_solves(), 1u);
  EXPECT_EQ(t.model.last_charline_reuses(), 1u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
}

TEST(BSplineModelCharlineLocality, AMoveThatChangesTheDiagonalSolvesBothAgain) {
  // Far from both areas, but above the bounding box: every tolerance scales
  // with the diagonal.
  const Vec3 far = plate().control_point(2, 21);
  MoveThenTwoLines t(2, 21, {far[0], far[1], 0.7});
  EXPECT_EQ(t.model.last_charline_solves(), 2u);
  EXPECT_EQ(t.model.last_charline_reuses(), 0u);
  EXPECT_TRUE(identical(t.s, from_scratch(t.model)));
}

// Random interleavings of edits, suppressions, deletions, moves near and
// far, reorders, undo and redo: after every operation the surface equals
// building the history from scratch, bit for bit, and some lines are
// re-applied without a solve along the way.
TEST(BSplineModelCharlineLocality, RandomOperationsEqualBuildingTheHistoryFromScratch) {
  std::mt19937 random(5);
  const auto pick = [&random](int n) {
    return std::uniform_int_distribution<int>(0, n - 1)(random);
  };
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, ridge(kLeft, 0.05));
  model.apply_charline(s, ridge(kRight, 0.05));
  std::size_t reuses = 0, solves = 0;
  for (int step = 0; step < 80; ++step) {
    const int n = static_cast<int>(model.size());
    switch (pick(8)) {
      case 0: {  // a line's lift
        std::vector<std::size_t> lines;
        for (std::size_t k = 0; k < model.size(); ++k)
          if (model.entry(k).kind == EntryKind::character_line) lines.push_back(k);
        if (lines.empty()) break;
        const std::size_t k = lines[static_cast<std::size_t>(pick(static_cast<int>(lines.size())))];
        const double cu = model.entry(k).params.targets[0].points[0][0] + 0.05;
        model.set_params(s, k, ridge(cu, 0.02 + 0.01 * pick(6)));
        break;
      }
      case 1:  // a move anywhere, mostly within the bounding box, put anywhere in the history
        if (s.count_u() == 24) {
          const int i = 1 + pick(22), j = 1 + pick(22);
          const Vec3 at = plate().control_point(i, j);
          model.move_control_point(s, i, j, {at[0], at[1], 0.01 * (pick(9) - 4)});
          try {
            model.reorder(s, model.size() - 1, static_cast<std::size_t>(pick(n + 1)));
          } catch (const Error&) {
          }
        }
        break;
      case 2:
        if (n > 0) {
          const std::size_t k = static_cast<std::size_t>(pick(n));
          model.set_suppressed(s, k, !model.entry(k).suppressed);
        }
        break;
      case 3:
        if (n > 2) model.remove(s, static_cast<std::size_t>(pick(n)));
        break;
      case 4:
        if (n > 1) {
          try {
            model.reorder(s, static_cast<std::size_t>(pick(n)), static_cast<std::size_t>(pick(n)));
          } catch (const Error&) {
          }
        }
        break;
      case 5:
        if (model.undo_count() > 0) model.undo(s);
        break;
      case 6:
        if (model.redo_count() > 0) model.redo(s);
        break;
      default: {  // the left or right line again, when the history has lost one
        bool left = false, right = false;
        for (std::size_t k = 0; k < model.size(); ++k) {
          if (model.entry(k).kind != EntryKind::character_line) continue;
          (model.entry(k).params.targets[0].points[0][0] < 0.5 ? left : right) = true;
        }
        if (!left) model.apply_charline(s, ridge(kLeft, 0.05));
        if (!right) model.apply_charline(s, ridge(kRight, 0.05));
        break;
      }
    }
    reuses += model.last_charline_reuses();
    solves += model.last_charline_solves();
    ASSERT_TRUE(identical(s, from_scratch(model))) << "step " << step;
  }
  EXPECT_GT(reuses, 0u);
  EXPECT_GT(solves, 0u);
}

// The footprint itself: what the solve of the right line read, checked
// against surfaces that differ from the one it was solved on.
struct RightLine {
  BSplineSurface before = plate();
  BSplineSurface after = before;
  Applied applied;
  RightLine() {
    Entry e;
    e.params = ridge(kRight, 0.05);
    applied = apply_strictly(after, e);
  }
  BSplineSurface moved(int i, int j, double dz) const {
    std::vector<Vec3> points = before.control_points();
    points[static_cast<std::size_t>(before.index(i, j))][2] += dz;
    return before.with_control_points(std::move(points));
  }
};

TEST(BSplineModelCharlineLocality, TheFootprintReadsTheAreaAndItsRingAndNothingFar) {
  RightLine r;
  ASSERT_NE(r.applied.footprint, nullptr);
  const charline::SolveFootprint& f = *r.applied.footprint;
  ASSERT_TRUE(f.complete);
  EXPECT_FALSE(f.searches.empty());
  EXPECT_EQ(f.seeds.size(),
            144u);  // the 12 x 12 seed grid, searched by every projection of the plan
  EXPECT_TRUE(charline::footprint_holds(f, r.before, r.before));
  // Far points: the left half of the plate.
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 24; j += 5) {
      if (i == 0 && j == 0) continue;  // a bounding-box corner
      EXPECT_TRUE(charline::footprint_holds(f, r.before, r.moved(i, j, 0.01))) << i << ", " << j;
    }
  }
  // Every free node and every fixed end of one of their bars is read: the
  // point nearest the area's centre among them.
  EXPECT_TRUE(f.reads_node(r.before.index(18, 12)));
  ASSERT_FALSE(f.read_nodes.empty());
  for (int k : f.read_nodes)
    EXPECT_FALSE(charline::footprint_holds(f, r.before, r.moved(k / 24, k % 24, 0.01))) << k;
  // A bounding-box corner.
  EXPECT_FALSE(charline::footprint_holds(f, r.before, r.moved(0, 0, 0.01)));
  // A knot inserted far from the line: another net, solved again.
  const BSplineSurface refined = bspline::refine_knots(r.before, bspline::Direction::u, {0.05});
  EXPECT_FALSE(charline::footprint_holds(f, r.before, refined));
}

TEST(BSplineModelCharlineLocality, WhereTheFootprintHoldsASolveGivesTheSameBits) {
  RightLine r;
  // Every point of two far rows moved at once, and a point just outside
  // what the solve read: the fresh solve there equals the recorded result.
  std::vector<BSplineSurface> nows;
  {
    std::vector<Vec3> points = r.before.control_points();
    for (int j = 1; j < 24; ++j)
      points[static_cast<std::size_t>(r.before.index(1, j))][2] = 0.02 * j / 24;
    for (int j = 0; j < 24; ++j) points[static_cast<std::size_t>(r.before.index(4, j))][2] = -0.03;
    nows.push_back(r.before.with_control_points(std::move(points)));
  }
  const charline::SolveFootprint& f = *r.applied.footprint;
  int nearest_unread = -1;  // the unread point of row 12 nearest the area
  for (int i = 17; i >= 0 && nearest_unread < 0; --i) {
    const BSplineSurface candidate = r.moved(i, 12, 0.01);
    if (charline::footprint_holds(f, r.before, candidate)) {
      nearest_unread = i;
      nows.push_back(candidate);
    }
  }
  ASSERT_GE(nearest_unread, 8);
  for (const BSplineSurface& now : nows) {
    ASSERT_TRUE(charline::footprint_holds(f, r.before, now));
    BSplineSurface fresh = now;
    Entry e;
    e.params = ridge(kRight, 0.05);
    const Applied solved = apply_strictly(fresh, e);
    std::vector<Vec3> expected = now.control_points();
    for (int k : r.applied.change.indices)
      expected[static_cast<std::size_t>(k)] = r.after.control_points()[static_cast<std::size_t>(k)];
    EXPECT_EQ(solved.change.indices, r.applied.change.indices);
    EXPECT_TRUE(identical(fresh, now.with_control_points(expected)));
  }
  EXPECT_FALSE(charline::footprint_holds(f, r.before, r.moved(nearest_unread + 1, 12, 0.01)));
}

// The check on a footprint noted by hand: a cell read, one seed search.
TEST(BSplineModelCharlineLocality, ACellOrASeedTheSolveReadMakesTheCheckFail) {
  const BSplineSurface before = plate();
  charline::SolveFootprint f(before);
  // Span (10, 10) reads the control points (7..10) x (7..10).
  f.note_spans(before, 10, 10);
  // The seed at (0.9, 0.9) was the nearest of a query 0.01 above it; the seed
  // at (0.1, 0.9) lay far from it.
  const Vec3 query = {0.9, 0.9, 0.01};
  f.note_seed(before, 0.9, 0.9);
  f.note_seed(before, 0.1, 0.9);
  f.note_search(before, query, 0.0001, 0.9, 0.9);
  f.finish(std::vector<bool>(before.control_points().size(), true), fdm::BarNetwork(24, 24));
  ASSERT_TRUE(f.complete);
  const auto moved = [&](int i, int j, double dz) {
    std::vector<Vec3> points = before.control_points();
    points[static_cast<std::size_t>(before.index(i, j))][2] += dz;
    return before.with_control_points(std::move(points));
  };
  EXPECT_FALSE(charline::footprint_holds(f, before, moved(7, 10, 0.01)));
  EXPECT_FALSE(charline::footprint_holds(f, before, moved(10, 7, 0.01)));
  EXPECT_TRUE(charline::footprint_holds(f, before, moved(6, 10, 0.01)));
  EXPECT_TRUE(charline::footprint_holds(f, before, moved(11, 10, 0.01)));
  // (2, 20) moves the far seed, which stays far.
  EXPECT_TRUE(charline::footprint_holds(f, before, moved(2, 20, 0.01)));
  // (20, 20) moves the nearest seed itself.
  EXPECT_FALSE(charline::footprint_holds(f, before, moved(20, 20, 0.001)));

  // A search 0.3 above the seed at (0.1, 0.9) whose nearest seed lay a
  // little nearer than that one: lowering the seed keeps it farther,
  // lifting it brings it nearer than the nearest.
  const Vec3 above = {0.1, 0.9, 0.3};
  const Vec3 seed = before.point(0.1, 0.9);
  const double d2 = (seed[0] - above[0]) * (seed[0] - above[0]) +
                    (seed[1] - above[1]) * (seed[1] - above[1]) +
                    (seed[2] - above[2]) * (seed[2] - above[2]);
  charline::SolveFootprint g(before);
  g.note_seed(before, 0.1, 0.9);
  g.note_seed(before, 0.9, 0.9);
  g.note_search(before, above, 0.99 * d2, 0.9, 0.9);
  g.finish(std::vector<bool>(before.control_points().size(), true), fdm::BarNetwork(24, 24));
  EXPECT_TRUE(charline::footprint_holds(g, before, moved(2, 20, -0.01)));
  EXPECT_FALSE(charline::footprint_holds(g, before, moved(2, 20, 0.3)));
}

}  // namespace
}  // namespace linea::bspline_model
