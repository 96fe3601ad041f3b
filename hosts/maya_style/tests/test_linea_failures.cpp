// lineaSweep when Linea refuses the feature: every diagnostic shown with its parameter and flag, the host mesh unchanged.
#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

class LineaRefuses : public StandInMayaTest {
 protected:
  // Runs `line` on row 3 and `curve`; returns the displayed lines after checking nothing changed.
  std::vector<std::string> refused(const std::string& line, const std::string& curve = "curve1") {
    select_path(kRow3, {curve});
    const HostMesh before = plane();
    const MStatus status = maya.executeCommand(line);
    EXPECT_FALSE(status);
    expect_identical(plane(), before);
    EXPECT_EQ(maya.undoQueueLength(), 0u);
    // The failure's text holds every displayed line too.
    std::string all;
    for (const std::string& e : maya.errors()) all += (all.empty() ? "" : "\n") + e.substr(std::string("lineaSweep: ").size());
    EXPECT_EQ(status.errorString(), all);
    return maya.errors();
  }
};

bool has_line(const std::vector<std::string>& lines, const std::string& start, const std::string& end) {
  for (const std::string& line : lines)
    if (line.rfind(start, 0) == 0 && line.size() >= end.size() && line.compare(line.size() - end.size(), end.size(), end) == 0)
      return true;
  return false;
}

TEST_F(LineaRefuses, ASectionWiderThanTheRingShowsItsDiagnostic) {
  maya.addCurve("wide", tent_curve(5.0, 0.4));  // wider than any ring of row 3 holds: its ends pass the boundary
  const auto lines = refused("lineaSweep -type rib", "wide");
  ASSERT_EQ(lines.size(), 2u) << error_text();
  EXPECT_EQ(lines[0], "lineaSweep: the rib was not inserted (1 problem):");
  EXPECT_TRUE(has_line(lines, "lineaSweep: section (the section curve wide): ", "[section_wider_than_ring]")) << error_text();
}

TEST_F(LineaRefuses, EveryFailedCheckIsListedWithItsFlag) {
  const auto lines = refused("lineaSweep -type groove -k -1 -alpha 0 -crease -2");
  ASSERT_EQ(lines.size(), 4u) << error_text();
  EXPECT_EQ(lines[0], "lineaSweep: the groove was not inserted (3 problems):");
  EXPECT_TRUE(has_line(lines, "lineaSweep: k (flag -k/-scale): ", "[negative_scale]")) << error_text();
  EXPECT_TRUE(has_line(lines, "lineaSweep: alpha (flag -a/-alpha): ", "[alpha_not_positive]")) << error_text();
  EXPECT_TRUE(has_line(lines, "lineaSweep: crease_sharpness (flag -c/-crease): ", "[crease_sharpness_negative]"))
      << error_text();
}

TEST_F(LineaRefuses, AMonotoneScaleWithEqualFactors) {
  const auto lines = refused("lineaSweep -k0 0.5 -k1 0.5");
  EXPECT_TRUE(has_line(lines, "lineaSweep: k0, k1 (flag -k0/-scaleStart and flag -k1/-scaleEnd): ",
                       "[monotone_equal_factors]"))
      << error_text();
}

TEST_F(LineaRefuses, AMixedScaleWithItsMaximumAtAnEnd) {
  const auto lines = refused("lineaSweep -portion 0:monotone:0.2:0.6 -portion 3:monotone:0.6:1");
  EXPECT_TRUE(has_line(lines, "lineaSweep: portions", "[mixed_maximum_at_end]")) << error_text();
  EXPECT_NE(error_text().find("(flag -p/-portion)"), std::string::npos) << error_text();
}

TEST_F(LineaRefuses, AnInsertionLevelBelowTheDefault) {
  const auto lines = refused("lineaSweep -level -2");
  EXPECT_TRUE(has_line(lines, "lineaSweep: insertion_level (flag -l/-level): ", "[insertion_level_invalid]")) << error_text();
}

TEST_F(LineaRefuses, APathAlongTheBoundary) {
  select_path({2, 3, 4, 5});
  const HostMesh before = plane();
  EXPECT_FALSE(maya.executeCommand("lineaSweep"));
  EXPECT_TRUE(has_line(maya.errors(), "lineaSweep: directrix", "[directrix_on_boundary]")) << error_text();
  EXPECT_NE(error_text().find("(the selected edges)"), std::string::npos) << error_text();
  expect_identical(plane(), before);
}

TEST_F(LineaRefuses, ABumpOnAClosedLoop) {
  select_path({25, 26, 27, 38, 49, 48, 47, 36, 25});
  const HostMesh before = plane();
  EXPECT_FALSE(maya.executeCommand("lineaSweep -type bump"));
  EXPECT_TRUE(has_line(maya.errors(), "lineaSweep: ", "[vanishing_needs_open_directrix]")) << error_text();
  expect_identical(plane(), before);
}

}  // namespace
}  // namespace maya_style_test
