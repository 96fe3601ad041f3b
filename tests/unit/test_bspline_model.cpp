// Unit tests of the B-spline feature model: regeneration equals a fresh build, undo/redo bit-identity, model files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <random>
#include <string>

#include "core/bspline/knot_insertion.h"
#include "core/bspline_model/bspline_model.h"
#include "core/bspline_model/model_file.h"
#include "core/error.h"
#include "support/charline_patches.h"

namespace linea::bspline_model {
namespace {

using bspline::BSplineSurface;

constexpr int net = 10;

BSplineSurface plate() { return test::flat_patch(net, 3); }

// A short lifted line inside a circle of radius 0.3 about (cx, cy): a cheap solve.
CharlineParams ridge(double lift, double cx = 0.5, double cy = 0.5) {
  CharlineParams p;
  p.targets.push_back({{{cx - 0.1, cy, lift}, {cx + 0.1, cy, lift}}, {}});
  curves::Polyline circle = test::circle(cx, cy, 0.3, 16);
  circle.points.push_back(circle.points.front());
  p.limiting.push_back(circle.points);
  p.target_points = 4;
  p.limiting_points = 12;
  p.adaptive_epsilon = 0.0;
  p.knots_auto = false;
  return p;
}

// The surface as exact bytes.
struct Snapshot {
  int count_u = 0, count_v = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<Vec3> points;
  bool operator==(const Snapshot& o) const {
    return count_u == o.count_u && count_v == o.count_v && knots_u == o.knots_u && knots_v == o.knots_v &&
           points.size() == o.points.size() &&
           std::memcmp(points.data(), o.points.data(), points.size() * sizeof(Vec3)) == 0;
  }
};

Snapshot snapshot(const BSplineSurface& s) {
  return {s.count_u(), s.count_v(), s.knots_u().knots(), s.knots_v().knots(), s.control_points()};
}

void expect_close(const BSplineSurface& a, const BSplineSurface& b) {
  ASSERT_EQ(a.count_u(), b.count_u());
  ASSERT_EQ(a.count_v(), b.count_v());
  for (std::size_t k = 0; k < a.control_points().size(); ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.control_points()[k][c], b.control_points()[k][c], 1e-12) << k;
}

TEST(BSplineModel, RecordingStartsAtTheFirstChange) {
  BSplineSurface s = plate();
  BSplineModel model;
  EXPECT_FALSE(model.recording());
  const Snapshot before = snapshot(s);
  model.apply_charline(s, ridge(0.05));
  ASSERT_TRUE(model.recording());
  EXPECT_TRUE(snapshot(*model.base()) == before);
  ASSERT_EQ(model.size(), 1u);
  EXPECT_EQ(model.entry(0).id, 1);
  EXPECT_EQ(model.applied(0).state, EntryState::active);
  // The entry keeps only the control points it moved, with their old positions.
  const NetChange& change = model.applied(0).change;
  EXPECT_FALSE(change.before_net);
  EXPECT_GT(change.indices.size(), 0u);
  EXPECT_LT(change.indices.size(), static_cast<std::size_t>(net * net));
  for (std::size_t k = 0; k < change.indices.size(); ++k)
    EXPECT_EQ(change.before[k], before.points[static_cast<std::size_t>(change.indices[k])]);
  EXPECT_NEAR(s.point(0.5, 0.5)[2], 0.05, 0.01);
}

TEST(BSplineModel, ARefusedCharacterLineChangesNothing) {
  BSplineSurface s = plate();
  BSplineModel model;
  CharlineParams outside = ridge(0.05);
  outside.targets[0].points = {{0.02, 0.02, 0.05}, {0.05, 0.02, 0.05}};  // outside the circle
  EXPECT_THROW(model.apply_charline(s, outside), Error);
  EXPECT_FALSE(model.recording());
  EXPECT_EQ(model.size(), 0u);
  EXPECT_TRUE(snapshot(s) == snapshot(plate()));
}

TEST(BSplineModel, EditRegeneratesLikeAFreshBuild) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, ridge(0.05));
  model.move_control_point(s, 1, 8, {0.1, 0.9, 0.2});
  model.apply_charline(s, ridge(-0.03, 0.45, 0.55));
  ASSERT_TRUE(model.set_params(s, 0, ridge(0.08)).empty());

  BSplineSurface fresh = plate();
  BSplineModel scratch;
  scratch.apply_charline(fresh, ridge(0.08));
  scratch.move_control_point(fresh, 1, 8, {0.1, 0.9, 0.2});
  scratch.apply_charline(fresh, ridge(-0.03, 0.45, 0.55));
  expect_close(s, fresh);
  EXPECT_TRUE(snapshot(s) == snapshot(fresh));
  EXPECT_TRUE(model.entry(0).params == ridge(0.08));
}

TEST(BSplineModel, ARefusedEditChangesNothing) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, ridge(0.05));
  model.move_control_point(s, 2, 2, {0.2, 0.2, 0.1});
  const Snapshot before = snapshot(s);
  CharlineParams outside = ridge(0.05);
  outside.targets[0].points = {{0.02, 0.02, 0.05}, {0.05, 0.02, 0.05}};
  const std::vector<sweep::Diagnostic> found = model.set_params(s, 0, outside);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].message.find("outside"), std::string::npos) << found[0].message;
  EXPECT_TRUE(snapshot(s) == before);
  EXPECT_TRUE(model.entry(0).params == ridge(0.05));
  EXPECT_EQ(model.undo_count(), 2u);
  EXPECT_THROW(model.set_params(s, 1, ridge(0.05)), Error);  // a control-point move
}

TEST(BSplineModel, SuppressDeleteReorderEqualFreshBuilds) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, ridge(0.05));
  model.move_control_point(s, 4, 4, {0.4, 0.4, 0.3});
  model.apply_charline(s, ridge(0.02, 0.45, 0.5));

  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.applied(0).state, EntryState::suppressed);
  {
    BSplineSurface fresh = plate();
    BSplineModel scratch;
    scratch.move_control_point(fresh, 4, 4, {0.4, 0.4, 0.3});
    scratch.apply_charline(fresh, ridge(0.02, 0.45, 0.5));
    expect_close(s, fresh);
  }
  model.set_suppressed(s, 0, false);
  model.reorder(s, 2, 0);
  EXPECT_EQ(model.entry(0).id, 3);
  {
    BSplineSurface fresh = plate();
    BSplineModel scratch;
    scratch.apply_charline(fresh, ridge(0.02, 0.45, 0.5));
    scratch.apply_charline(fresh, ridge(0.05));
    scratch.move_control_point(fresh, 4, 4, {0.4, 0.4, 0.3});
    expect_close(s, fresh);
  }
  model.remove(s, 1);
  ASSERT_EQ(model.size(), 2u);
  {
    BSplineSurface fresh = plate();
    BSplineModel scratch;
    scratch.apply_charline(fresh, ridge(0.02, 0.45, 0.5));
    scratch.move_control_point(fresh, 4, 4, {0.4, 0.4, 0.3});
    expect_close(s, fresh);
  }
  EXPECT_EQ(model.next_id(), 4);
}

// A small circle the 10 x 10 net cannot follow without knots: the solve refines it to 13 x 13.
CharlineParams refining_ridge() {
  CharlineParams p;
  p.targets.push_back({{{0.4, 0.5, 0.03}, {0.6, 0.5, 0.03}}, {}});
  curves::Polyline circle = test::circle(0.5, 0.5, 0.2, 16);
  circle.points.push_back(circle.points.front());
  p.limiting.push_back(circle.points);
  p.target_points = 6;
  p.limiting_points = 16;
  p.adaptive_epsilon = 0.0;
  return p;
}

// The knots of `finer` that `coarser` does not have (as multisets: both sorted).
std::vector<double> inserted_knots(const BSplineSurface& finer, const BSplineSurface& coarser) {
  std::vector<double> out;
  const std::vector<double>&a = finer.knots_u().knots(), &b = coarser.knots_u().knots();
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// The first control point along u whose window (knots i + 1 .. i + p) holds one of `values`, or -1.
int first_point_on(const bspline::KnotVector& knots, const std::vector<double>& values) {
  for (int i = 0; i < knots.control_count(); ++i)
    for (int k = 1; k <= knots.degree(); ++k)
      if (std::find(values.begin(), values.end(), knots[static_cast<std::size_t>(i + k)]) != values.end()) return i;
  return -1;
}

// The first control point along u whose window has knots on both sides of `x` (inserting x replaces it), or -1.
int first_point_straddling(const bspline::KnotVector& knots, double x) {
  for (int i = 0; i < knots.control_count(); ++i)
    if (knots[static_cast<std::size_t>(i + 1)] < x && x < knots[static_cast<std::size_t>(i + knots.degree())]) return i;
  return -1;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof a) == 0; }

// A control-point move of a point that only a knot insertion made fails once
// that insertion is gone, naming the point, and comes back with it.
TEST(BSplineModel, AMoveOfAPointAKnotInsertionMadeFailsWithoutIt) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, refining_ridge());
  ASSERT_GT(model.applied(0).report.knots_added, 0);
  ASSERT_GT(s.count_u(), net);
  // The grown net is stored whole, to be put back when the entry is undone.
  ASSERT_TRUE(model.applied(0).change.before_net);
  EXPECT_EQ(model.applied(0).change.before_net->count_u(), net);
  const int made = first_point_on(s.knots_u(), inserted_knots(s, plate()));
  ASSERT_GE(made, 0);
  model.move_control_point(s, made, 1, {0.5, 0.1, 0.1});
  const Snapshot with_both = snapshot(s);

  model.set_suppressed(s, 0, true);
  EXPECT_EQ(model.applied(1).state, EntryState::failed);
  ASSERT_EQ(model.applied(1).diagnostics.size(), 1u);
  const sweep::Diagnostic& d = model.applied(1).diagnostics[0];
  EXPECT_EQ(d.parameter, "control_point");
  EXPECT_NE(d.message.find("the point (" + std::to_string(made) + ", 1)"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("knot insertion"), std::string::npos) << d.message;
  EXPECT_TRUE(snapshot(s) == snapshot(plate()));  // the failed move is skipped
  EXPECT_EQ(model.entry(1).i, made);              // where it last was

  // Undo brings it back, redo fails it again, bit for bit.
  model.undo(s);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_TRUE(snapshot(s) == with_both);
  model.redo(s);
  EXPECT_EQ(model.applied(1).state, EntryState::failed);
  EXPECT_TRUE(snapshot(s) == snapshot(plate()));

  // Tried again at every regeneration: it comes back with the net it needs.
  model.set_suppressed(s, 0, false);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_TRUE(snapshot(s) == with_both);
  EXPECT_TRUE(same_bits(s.control_point(made, 1), {0.5, 0.1, 0.1}));

  // A reorder that would make an active entry fail is refused and changes nothing.
  EXPECT_THROW(model.reorder(s, 1, 0), Error);
  EXPECT_TRUE(snapshot(s) == with_both);
  EXPECT_EQ(model.entry(0).id, 1);

  // Undoing the knot-inserting line puts the old knots and net back.
  model.undo(s);  // the unsuppress
  model.undo(s);  // the suppress
  model.undo(s);  // the move
  model.undo(s);  // the line
  EXPECT_TRUE(snapshot(s) == snapshot(plate()));
}

// A move of a point away from the line names it by its knot windows: when
// the knots the line inserted go, the move stays on the same point (now
// numbered as in the plate), and goes back with them.
TEST(BSplineModel, AMoveKeepsItsPointWhenAnEarlierKnotInsertionGoes) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, refining_ridge());
  const int nu = s.count_u();
  ASSERT_GT(nu, net);
  // Row nu - 2 lies past the inserted knots: row net - 2 of the plate.
  const Vec3 position{0.9, 0.1, 0.2};
  model.move_control_point(s, nu - 2, 1, position);
  const Snapshot with_both = snapshot(s);
  EXPECT_TRUE(same_bits(s.control_point(nu - 2, 1), position));

  BSplineSurface fresh = plate();
  BSplineModel scratch;
  scratch.move_control_point(fresh, net - 2, 1, position);

  model.set_suppressed(s, 0, true);
  ASSERT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_EQ(model.entry(1).i, net - 2);
  EXPECT_EQ(model.entry(1).j, 1);
  EXPECT_TRUE(same_bits(s.control_point(net - 2, 1), position));
  EXPECT_TRUE(snapshot(s) == snapshot(fresh));

  model.set_suppressed(s, 0, false);
  ASSERT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_EQ(model.entry(1).i, nu - 2);
  EXPECT_TRUE(snapshot(s) == with_both);

  // Deleting the line is the same as suppressing it; undo puts it back.
  model.remove(s, 0);
  EXPECT_EQ(model.entry(0).i, net - 2);
  EXPECT_TRUE(snapshot(s) == snapshot(fresh));
  model.undo(s);
  EXPECT_EQ(model.entry(1).i, nu - 2);
  EXPECT_TRUE(snapshot(s) == with_both);

  // Editing the line into one that inserts no knots: the move is on the plate's row again.
  ASSERT_TRUE(model.set_params(s, 0, ridge(0.05)).empty());
  ASSERT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_EQ(model.entry(1).i, net - 2);
  EXPECT_TRUE(same_bits(s.control_point(net - 2, 1), position));
  BSplineSurface edited = plate();
  BSplineModel edited_scratch;
  edited_scratch.apply_charline(edited, ridge(0.05));
  edited_scratch.move_control_point(edited, net - 2, 1, position);
  EXPECT_TRUE(snapshot(s) == snapshot(edited));
  model.undo(s);
  EXPECT_TRUE(snapshot(s) == with_both);
}

// The other way round: a move made on the plate follows its point when a
// line that inserts knots comes before it (restored, or moved there), where
// the raw index would name another point.
TEST(BSplineModel, AMoveFollowsItsPointWhenAnEarlierLineInsertsKnots) {
  BSplineSurface line_only = plate();
  BSplineModel probe;
  probe.apply_charline(line_only, refining_ridge());
  const int nu = line_only.count_u();
  ASSERT_GT(nu, net);
  const Vec3 position{0.8, 0.2, 0.15};
  BSplineSurface fresh = plate();
  BSplineModel scratch;
  scratch.apply_charline(fresh, refining_ridge());
  scratch.move_control_point(fresh, nu - 3, 2, position);

  // Restored from suppression.
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, refining_ridge());
  model.set_suppressed(s, 0, true);
  model.move_control_point(s, net - 3, 2, position);
  model.set_suppressed(s, 0, false);
  ASSERT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_EQ(model.entry(1).i, nu - 3);
  EXPECT_EQ(model.entry(1).j, 2);
  EXPECT_TRUE(same_bits(s.control_point(nu - 3, 2), position));
  EXPECT_TRUE(snapshot(s) == snapshot(fresh));

  // Moved before it.
  BSplineSurface t = plate();
  BSplineModel reordered;
  reordered.move_control_point(t, net - 3, 2, position);
  reordered.apply_charline(t, refining_ridge());
  const Snapshot move_first = snapshot(t);
  reordered.reorder(t, 1, 0);
  ASSERT_EQ(reordered.applied(1).state, EntryState::active);
  EXPECT_EQ(reordered.entry(1).i, nu - 3);
  EXPECT_TRUE(snapshot(t) == snapshot(fresh));
  reordered.undo(t);
  EXPECT_EQ(reordered.entry(0).i, net - 3);
  EXPECT_TRUE(snapshot(t) == move_first);
}

// A move made on the plate whose point the line's knot insertion replaces
// fails when the line comes before it, and comes back when it goes.
TEST(BSplineModel, AMoveOfAPointAnEarlierKnotInsertionReplacesFails) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, refining_ridge());
  const Snapshot line_only = snapshot(s);
  const std::vector<double> inserted = inserted_knots(s, plate());
  ASSERT_FALSE(inserted.empty());
  model.set_suppressed(s, 0, true);
  const int replaced = first_point_straddling(s.knots_u(), inserted.front());
  ASSERT_GE(replaced, 0);
  model.move_control_point(s, replaced, 3, {0.4, 0.3, 0.1});
  const Snapshot move_only = snapshot(s);

  model.set_suppressed(s, 0, false);
  EXPECT_EQ(model.applied(1).state, EntryState::failed);
  ASSERT_EQ(model.applied(1).diagnostics.size(), 1u);
  EXPECT_EQ(model.applied(1).diagnostics[0].parameter, "control_point");
  EXPECT_NE(model.applied(1).diagnostics[0].message.find("an earlier knot insertion replaced it"), std::string::npos)
      << model.applied(1).diagnostics[0].message;
  EXPECT_TRUE(snapshot(s) == line_only);
  model.undo(s);
  EXPECT_EQ(model.applied(1).state, EntryState::active);
  EXPECT_EQ(model.entry(1).i, replaced);
  EXPECT_TRUE(snapshot(s) == move_only);
}

// Undo and redo of edits around a knot-inserting line and the moves after it, bit for bit.
TEST(BSplineModel, UndoAndRedoAroundAKnotInsertionBitForBit) {
  BSplineSurface s = plate();
  BSplineModel model;
  std::vector<Snapshot> states{snapshot(s)};
  model.apply_charline(s, refining_ridge());
  states.push_back(snapshot(s));
  const int nu = s.count_u();
  model.move_control_point(s, nu - 2, 1, {0.9, 0.1, 0.2});
  states.push_back(snapshot(s));
  model.move_control_point(s, first_point_on(s.knots_u(), inserted_knots(s, plate())), 4, {0.4, 0.4, 0.1});
  states.push_back(snapshot(s));
  model.set_suppressed(s, 0, true);  // the second move fails
  states.push_back(snapshot(s));
  model.reorder(s, 0, 2);
  states.push_back(snapshot(s));
  model.set_suppressed(s, 2, false);  // the line last: the first move stays on the plate's row net - 2
  states.push_back(snapshot(s));
  model.remove(s, 2);
  states.push_back(snapshot(s));
  ASSERT_EQ(model.undo_count(), states.size() - 1);
  for (std::size_t k = states.size() - 1; k > 0; --k) {
    model.undo(s);
    EXPECT_TRUE(snapshot(s) == states[k - 1]) << "undo to state " << k - 1;
  }
  for (std::size_t k = 1; k < states.size(); ++k) {
    model.redo(s);
    EXPECT_TRUE(snapshot(s) == states[k]) << "redo to state " << k;
  }
}

TEST(BSplineModel, KnotInsertionIsStoredAsTheOldNet) {
  const BSplineSurface s = plate();
  const BSplineSurface finer = bspline::insert_knot(s, bspline::Direction::v, 0.3);
  const NetChange change = NetChange::between(s, finer);
  ASSERT_TRUE(change.before_net);
  EXPECT_TRUE(change.indices.empty());
  BSplineSurface back = finer;
  change.revert(back);
  EXPECT_TRUE(snapshot(back) == snapshot(s));
}

TEST(BSplineModel, UndoRestoresBitForBitAndRedoReapplies) {
  BSplineSurface s = plate();
  BSplineModel model;
  std::vector<Snapshot> states{snapshot(s)};
  model.apply_charline(s, ridge(0.05));
  states.push_back(snapshot(s));
  model.move_control_point(s, 5, 5, {0.5, 0.5, 0.2});
  states.push_back(snapshot(s));
  ASSERT_TRUE(model.set_params(s, 0, ridge(0.07)).empty());
  states.push_back(snapshot(s));
  model.set_suppressed(s, 1, true);
  states.push_back(snapshot(s));
  model.reorder(s, 1, 0);
  states.push_back(snapshot(s));
  model.remove(s, 1);
  states.push_back(snapshot(s));
  ASSERT_EQ(model.undo_count(), 6u);
  for (std::size_t k = states.size() - 1; k > 0; --k) {
    model.undo(s);
    EXPECT_TRUE(snapshot(s) == states[k - 1]) << "undo to state " << k - 1;
  }
  EXPECT_THROW(model.undo(s), Error);
  EXPECT_EQ(model.size(), 0u);
  for (std::size_t k = 1; k < states.size(); ++k) {
    model.redo(s);
    EXPECT_TRUE(snapshot(s) == states[k]) << "redo to state " << k;
  }
  EXPECT_THROW(model.redo(s), Error);
  // A new change after an undo drops the redo steps.
  model.undo(s);
  model.move_control_point(s, 3, 3, {0.3, 0.3, 0.1});
  EXPECT_EQ(model.redo_count(), 0u);
}

// Random operations on a small net: every one is undone and redone bit for bit.
TEST(BSplineModel, RandomInterleavingsUndoAndRedoBitForBit) {
  BSplineSurface s = plate();
  BSplineModel model;
  std::mt19937 rng(5);
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  int performed = 0;
  for (int op = 0; op < 50; ++op) {
    const Snapshot before = snapshot(s);
    const std::size_t undo_before = model.undo_count();
    const int what = model.size() == 0 ? 0 : pick(6);
    try {
      if (what == 0) {
        const Vec3 p{pick(10) / 9.0, pick(10) / 9.0, 0.05 * pick(5)};
        model.move_control_point(s, pick(net), pick(net), p);
      } else if (what == 1) {
        if (model.size() > 3) continue;  // keep the solves few
        model.apply_charline(s, ridge(0.01 * (1 + pick(5)), 0.45 + 0.02 * pick(5), 0.5));
      } else if (what == 2) {
        const std::size_t k = static_cast<std::size_t>(pick(static_cast<int>(model.size())));
        if (model.entry(k).kind != EntryKind::character_line) continue;
        if (!model.set_params(s, k, ridge(0.01 * (1 + pick(5)))).empty()) continue;
      } else if (what == 3) {
        const std::size_t k = static_cast<std::size_t>(pick(static_cast<int>(model.size())));
        model.set_suppressed(s, k, !model.entry(k).suppressed);
      } else if (what == 4) {
        model.remove(s, static_cast<std::size_t>(pick(static_cast<int>(model.size()))));
      } else {
        model.reorder(s, static_cast<std::size_t>(pick(static_cast<int>(model.size()))),
                      static_cast<std::size_t>(pick(static_cast<int>(model.size()))));
      }
    } catch (const Error&) {
      EXPECT_TRUE(snapshot(s) == before) << "a refused operation changed the surface (op " << op << ")";
      continue;
    }
    if (model.undo_count() == undo_before) continue;  // a no-op (same state, or same position)
    ++performed;
    const Snapshot after = snapshot(s);
    model.undo(s);
    ASSERT_TRUE(snapshot(s) == before) << "undo of op " << op << " (" << what << ")";
    model.redo(s);
    ASSERT_TRUE(snapshot(s) == after) << "redo of op " << op << " (" << what << ")";
  }
  EXPECT_GT(performed, 30);
  while (model.undo_count() > 0) model.undo(s);
  EXPECT_TRUE(snapshot(s) == snapshot(plate()));
}

TEST(BSplineModelFile, SaveLoadSaveIsByteIdentical) {
  BSplineSurface s = plate();
  BSplineModel model;
  CharlineParams first = ridge(0.05);
  first.targets[0].initial = {{0.4, 0.5, 0.0}, {0.6, 0.5, 0.0}};
  first.tangency = Tangency::limiting;
  first.relaxation = 0.1;
  model.apply_charline(s, first);
  model.move_control_point(s, 2, 7, {0.25, 0.7, 0.125});
  model.apply_charline(s, ridge(0.0300000000000001, 0.45, 0.5));
  model.set_suppressed(s, 2, true);
  const std::string text = model_to_text(model, s);
  LoadedModel loaded = parse_model(text, "model.json");
  EXPECT_EQ(model_to_text(loaded.model, *loaded.surface), text);
  EXPECT_TRUE(snapshot(*loaded.surface) == snapshot(s));
  EXPECT_TRUE(loaded.model.entry(0).params == first);
  EXPECT_EQ(loaded.model.applied(2).state, EntryState::suppressed);
  EXPECT_EQ(loaded.model.next_id(), 4);
  EXPECT_NE(text.find("\"format\": \"linea-bspline-model\""), std::string::npos);
}

// Every "window_u"/"window_v" field taken out of a model file's text: a file written before they were kept.
std::string without_windows(std::string text) {
  for (const std::string key : {",\"window_u\":[", ",\"window_v\":["}) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key)) {
      const std::size_t end = text.find(']', at);
      text.erase(at, end + 1 - at);
    }
  }
  return text;
}

// The moves' knot windows go into the file; a file without them (an older
// one) loads with the windows of (i, j) on the net before each move.
TEST(BSplineModelFile, MovesKeepTheirKnotWindowsAndOlderFilesLoad) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, refining_ridge());
  const int nu = s.count_u();
  const int made = first_point_on(s.knots_u(), inserted_knots(s, plate()));
  model.move_control_point(s, nu - 2, 1, {0.9, 0.1, 0.2});
  model.move_control_point(s, made, 4, {0.4, 0.4, 0.1});
  model.set_suppressed(s, 0, true);  // the first move on the plate's row net - 2, the second failed
  ASSERT_EQ(model.entry(1).i, net - 2);
  ASSERT_EQ(model.applied(2).state, EntryState::failed);
  const std::string text = model_to_text(model, s);
  EXPECT_NE(text.find("\"control_point\":[8,1],\"window_u\":[0.8571428571428571,1.0,1.0],"
                      "\"window_v\":[0.0,0.0,0.14285714285714285],\"position\":[0.9,0.1,0.2]"),
            std::string::npos)
      << text;
  LoadedModel loaded = parse_model(text, "m.json");
  EXPECT_EQ(model_to_text(loaded.model, *loaded.surface), text);
  EXPECT_TRUE(snapshot(*loaded.surface) == snapshot(s));
  EXPECT_EQ(loaded.model.applied(2).state, EntryState::failed);
  // Restoring the line after loading puts both moves back on their points.
  loaded.model.set_suppressed(*loaded.surface, 0, false);
  model.set_suppressed(s, 0, false);
  EXPECT_EQ(loaded.model.applied(2).state, EntryState::active);
  EXPECT_EQ(loaded.model.entry(1).i, nu - 2);
  EXPECT_TRUE(snapshot(*loaded.surface) == snapshot(s));

  // Without the windows: taken from (i, j) at load time, so the same file comes out.
  const std::string active = model_to_text(model, s);
  const std::string older = without_windows(active);
  ASSERT_EQ(older.find("window"), std::string::npos);
  LoadedModel old = parse_model(older, "old.json");
  EXPECT_EQ(model_to_text(old.model, *old.surface), active);
  EXPECT_TRUE(snapshot(*old.surface) == snapshot(s));
  EXPECT_EQ(old.model.entry(2).window_u, model.entry(2).window_u);
}

TEST(BSplineModelFile, AnUnrecordedSurfaceSavesItsNetAsTheBase) {
  const BSplineSurface s = plate();
  const BSplineModel model;
  const std::string text = model_to_text(model, s);
  LoadedModel loaded = parse_model(text, "m.json");
  EXPECT_FALSE(loaded.model.recording());
  EXPECT_TRUE(snapshot(*loaded.surface) == snapshot(s));
  EXPECT_EQ(model_to_text(loaded.model, *loaded.surface), text);
}

// One malformed field at a time: each gives its own parse error naming it.
TEST(BSplineModelFile, EveryMalformedFieldIsItsOwnError) {
  BSplineSurface s = plate();
  BSplineModel model;
  model.apply_charline(s, ridge(0.05));
  model.move_control_point(s, 2, 7, {0.25, 0.7, 0.125});
  const std::string text = model_to_text(model, s);
  const auto broken = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string out = text;
    out.replace(at, from.size(), to);
    return out;
  };
  const auto expect_parse = [&](const std::string& file, const std::string& field, Status status = Status::parse_error) {
    try {
      parse_model(file, "m.json");
      ADD_FAILURE() << "accepted, expected " << field;
    } catch (const Error& error) {
      EXPECT_EQ(error.status(), status) << error.what();
      EXPECT_NE(std::string(error.what()).find("m.json: " + field), std::string::npos) << error.what();
    }
  };
  expect_parse("{", "not JSON");
  expect_parse(broken("\"linea-bspline-model\"", "\"linea-model\""), "format");
  expect_parse(broken("\"version\": 1", "\"version\": 2"), "version", Status::unsupported);
  expect_parse(broken("\"version\": 1", "\"version\": \"1\""), "version");
  expect_parse(broken("\"degree_u\":3", "\"degree_u\":3.5"), "base.degree_u");
  expect_parse(broken("\"degree_v\":3", "\"degree_v\":0"), "base");
  expect_parse(broken("\"knots_u\":[0.0", "\"knots_u\":[\"a\""), "base.knots_u[0]");
  expect_parse(broken("\"control_points\":[[", "\"control_points\":[[1,"), "base.control_points[0]");
  expect_parse(broken("\"weights\":[]", "\"weights\":{}"), "base.weights");
  expect_parse(broken("\"next_id\": 3", "\"next_id\": 2"), "features[1].id");
  expect_parse(broken("{\"id\":1,", "{\"id\":0,"), "features[0].id");
  expect_parse(broken("{\"id\":2,", "{\"id\":1,"), "features[1].id");
  expect_parse(broken("\"kind\":\"character_line\"", "\"kind\":\"rib\""), "features[0].kind");
  expect_parse(broken("\"suppressed\":false", "\"suppressed\":0"), "features[0].suppressed");
  expect_parse(broken("\"targets\":[{\"points\":[[0.4", "\"targets\":[{\"points\":[[true"), "features[0].targets[0].points[0][0]");
  expect_parse(broken("\"initial\":[]", "\"initial\":3"), "features[0].targets[0].initial");
  expect_parse(broken("\"targets\":[{", "\"targets\":[{\"x\":0},{"), "features[0].targets[0].points");
  expect_parse(broken("\"limiting\":[[[", "\"limiting\":[[[0,0,0],[1,1,1]],[["), "features[0].limiting[0]");
  expect_parse(broken("\"law\":\"arclength\"", "\"law\":\"even\""), "features[0].law");
  expect_parse(broken("\"target_points\":4", "\"target_points\":1"), "features[0].target_points");
  expect_parse(broken("\"limiting_points\":12", "\"limiting_points\":1.5"), "features[0].limiting_points");
  expect_parse(broken("\"tangency\":\"none\"", "\"tangency\":\"all\""), "features[0].tangency");
  expect_parse(broken("\"relaxation\":0.0", "\"relaxation\":0.5"), "features[0].relaxation");
  expect_parse(broken("\"adaptive_epsilon\":0.0", "\"adaptive_epsilon\":-1.0"), "features[0].adaptive_epsilon");
  expect_parse(broken("\"max_steps\":20", "\"max_steps\":-2"), "features[0].max_steps");
  expect_parse(broken("\"knots_auto\":false", "\"knots_auto\":\"off\""), "features[0].knots_auto");
  expect_parse(broken("\"sliding\":false", "\"sliding\":null"), "features[0].sliding");
  expect_parse(broken("\"target_accuracy\":0.0", "\"target_accuracy\":-0.5"), "features[0].target_accuracy");
  expect_parse(broken("\"twist_start\":0.0", "\"twist_start\":10.0"), "features[0].twist_start");
  expect_parse(broken("\"twist_end\":0.0", "\"twist_end\":\"0\""), "features[0].twist_end");
  expect_parse(broken("\"control_point\":[2,7]", "\"control_point\":[2]"), "features[1].control_point");
  expect_parse(broken("\"control_point\":[2,7]", "\"control_point\":[-2,7]"), "features[1].control_point[0]");
  expect_parse(broken("\"position\":[0.25", "\"position\":[0.25,1"), "features[1].position");
  expect_parse(broken("\"window_u\":[0.0,", "\"window_u\":[\"a\","), "features[1].window_u[0]");
  expect_parse(broken("\"window_u\":[", "\"window_u\":{},\"x\":["), "features[1].window_u: expected an array");
  expect_parse(broken("\"window_u\":[0.0,", "\"window_u\":["), "features[1].window_u: has 2 knots");
  expect_parse(broken("\"window_v\":[0.7142857142857143", "\"window_v\":[0.9"),
               "features[1].window_v[1]: is smaller than the knot before it");
  expect_parse(broken(",\"window_v\":[0.7142857142857143,0.8571428571428571,1.0]", ""), "features[1].window_v: missing");
  expect_parse(broken("\"window_u\":[0.0,0.14285714285714285,0.2857142857142857],", ""), "features[1].window_u: missing");
  expect_parse(broken("\"features\": [", "\"features\": 3, \"x\": ["), "features");
}

}  // namespace
}  // namespace linea::bspline_model
