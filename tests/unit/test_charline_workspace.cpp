// Unit tests of the character line's kept workspace: repeated calls, other nets in between, the same results bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/bspline/scratch_slot.h"
#include "core/charline/feature.h"
#include "core/charline/workspace.h"
#include "support/charline_patches.h"

namespace {

using linea::bspline::BSplineSurface;
using linea::bspline::ScratchSlot;
namespace charline = linea::charline;

std::vector<std::uint64_t> bits_of(const std::vector<double>& values) {
  std::vector<std::uint64_t> out(values.size());
  std::memcpy(out.data(), values.data(), sizeof(double) * values.size());
  return out;
}

// Every number a call hands back that a kept buffer could disturb: the
// deformed net, the planned points, the deviations and the report.
std::vector<std::uint64_t> fingerprint(const charline::CharacterLineResult& r) {
  std::vector<double> v;
  for (const auto& p : r.surface.control_points()) v.insert(v.end(), p.begin(), p.end());
  for (const auto& line : r.plan.lines)
    for (const auto& p : line.points) v.insert(v.end(), {p.fraction, p.u, p.v});
  for (const auto& d : r.adaptive.deviations) {
    v.push_back(d.max_distance);
    for (const auto& f : d.feet) v.insert(v.end(), {f.fraction, f.u, f.v});
  }
  v.insert(v.end(), {r.report.gaussian_min, r.report.gaussian_max, double(r.adaptive.steps),
                     double(r.report.knots_added), double(r.report.free_nodes)});
  for (const auto& line : r.report.lines) v.push_back(line.relative_deviation);
  return bits_of(v);
}

charline::CharacterLineFeature ridge(double height) {
  charline::CharacterLineFeature f;
  charline::TargetLine target;
  target.target.points = {{0.3, 0.35, height}, {0.7, 0.6, height}};
  target.count = 6;
  f.targets.push_back(target);
  f.limiting.line = linea::test::circle(0.5, 0.5, 0.35, 24);
  f.limiting.count = 16;
  return f;
}

TEST(CharlineWorkspace, RepeatedCallsWithAKeptSlotGiveTheSameResultsBitForBit) {
  const BSplineSurface plain = linea::test::flat_patch(16, 3);
  const charline::CharacterLineFeature feature = ridge(0.05);
  const charline::CharacterLineResult want = charline::apply_character_line(plain, feature);
  ASSERT_GT(want.adaptive.steps, 0);  // the loop grows the kept buffers between solves

  BSplineSurface kept = plain;
  kept.keep_scratch();
  ASSERT_NE(kept.scratch_slot(), nullptr);
  // Between the calls, others on a larger and a smaller net and another
  // feature leave the workspace holding their sizes and values.
  BSplineSurface larger = linea::test::flat_patch(22, 4, 0.1);
  larger.share_scratch_of(kept);
  BSplineSurface smaller = linea::test::flat_patch(10, 3);
  smaller.share_scratch_of(kept);
  for (int round = 0; round < 3; ++round) {
    const charline::CharacterLineResult got = charline::apply_character_line(kept, feature);
    EXPECT_EQ(fingerprint(got), fingerprint(want)) << "round " << round;
    // The result keeps the slot, so a call on it reuses the buffers too.
    EXPECT_EQ(got.surface.scratch_slot(), kept.scratch_slot());
    if (round == 0) charline::apply_character_line(larger, ridge(0.08));
    if (round == 1) charline::apply_character_line(smaller, ridge(0.03), {}, 0);
  }
}

TEST(CharlineWorkspace, AHeldSlotIsNotLentTwiceAndKeepsItsContent) {
  BSplineSurface surface = linea::test::flat_patch(8, 3);
  EXPECT_EQ(surface.scratch_slot(), nullptr);
  {
    const ScratchSlot::Lease none(surface.scratch_slot());
    EXPECT_FALSE(none.held());
  }
  surface.keep_scratch();
  const BSplineSurface copy = surface;  // copies share the slot
  EXPECT_EQ(copy.scratch_slot(), surface.scratch_slot());
  const BSplineSurface moved = surface.with_control_points(surface.control_points());
  EXPECT_EQ(moved.scratch_slot(), surface.scratch_slot());
  charline::Workspace* content = nullptr;
  {
    ScratchSlot::Lease first(surface.scratch_slot());
    ASSERT_TRUE(first.held());
    content = &first.content<charline::Workspace>();
    content->fdm.right_sides.at_least(5)[4] = 1.0;
    const ScratchSlot::Lease second(copy.scratch_slot());
    EXPECT_FALSE(second.held());  // a call meanwhile runs with buffers of its own
  }
  ScratchSlot::Lease again(copy.scratch_slot());
  ASSERT_TRUE(again.held());
  EXPECT_EQ(&again.content<charline::Workspace>(), content);
  EXPECT_EQ(again.content<charline::Workspace>().fdm.right_sides.size(), 5u);
  EXPECT_EQ(again.content<charline::Workspace>().fdm.right_sides.data()[4], 1.0);
  // A call while the slot is held elsewhere still solves, with its own buffers.
  const charline::CharacterLineResult r = charline::apply_character_line(
      linea::test::flat_patch(16, 3), ridge(0.05));
  BSplineSurface busy = linea::test::flat_patch(16, 3);
  busy.share_scratch_of(copy);
  EXPECT_EQ(fingerprint(charline::apply_character_line(busy, ridge(0.05))), fingerprint(r));
  // keep_scratch gives a new, empty slot.
  BSplineSurface other = copy;
  other.keep_scratch();
  EXPECT_NE(other.scratch_slot(), copy.scratch_slot());
}

}  // namespace
