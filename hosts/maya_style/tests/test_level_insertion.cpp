// lineaSweep -level K: the selection carried to level K by Linea, the whole host mesh replaced, undone and redone exactly.
#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

// Linea's own level-`level` rib along the level path of `path` of `mesh`.
HostMesh linea_level_rib(const HostMesh& mesh, const std::vector<int>& path, int32_t level, double alpha) {
  linea_surface s = surface_of(mesh);
  EXPECT_EQ(linea_surface_refine(s, level), LINEA_OK);
  const std::vector<int32_t> control(path.begin(), path.end());
  size_t count = 0;
  EXPECT_EQ(linea_surface_level_path(s, level, control.data(), control.size(), 0, nullptr, 0, &count), LINEA_OK);
  std::vector<int32_t> directrix(count);
  EXPECT_EQ(linea_surface_level_path(s, level, control.data(), control.size(), 0, directrix.data(), count, &count),
            LINEA_OK)
      << linea_last_error_message();
  const std::vector<double> section = section_of(tent_curve());
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section.data();
  p.section_point_count = section.size() / 3;
  p.directrix = directrix.data();
  p.directrix_count = directrix.size();
  p.insertion_level = level;
  p.alpha = alpha;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  HostMesh after = mesh_of(s);
  linea_surface_release(s);
  return after;
}

TEST_F(StandInMayaTest, LevelOneRibReplacesTheMeshByLineasResult) {
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type rib -level 1 -alpha 0.5")) << error_text();
  EXPECT_TRUE(maya.errors().empty()) << error_text();
  EXPECT_EQ(maya.result(), "1");

  // Level 1 of the 10 x 6 grid is a 20 x 12 grid (273 vertices, 240 faces)
  // and becomes the mesh, with the rib along its row 6, columns 4..16.
  const HostMesh linea = linea_level_rib(before, kRow3, 1, 0.5);
  expect_identical(plane(), linea);
  EXPECT_GT(plane().points.size(), 273u);
  EXPECT_GT(plane().polygons.size(), 240u);
  double top = 0.0;
  for (const MPoint& p : plane().points) top = std::max(top, p.z);
  EXPECT_NEAR(top, 0.2, 1e-9);  // the tent, 0.4 high, pre-scaled by 0.5

  const HostMesh after = plane();
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), after);
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
}

TEST_F(StandInMayaTest, LevelTwoGrooveUndoesBitForBit) {
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type groove -level 2 -alpha 0.25")) << error_text();
  expect_identical(plane(), [&] {
    // A groove is a rib into the surface: the same call with the class changed.
    linea_surface s = surface_of(before);
    EXPECT_EQ(linea_surface_refine(s, 2), LINEA_OK);
    const std::vector<int32_t> control(kRow3.begin(), kRow3.end());
    std::vector<int32_t> directrix(4 * (control.size() - 1) + 1);
    size_t count = 0;
    EXPECT_EQ(linea_surface_level_path(s, 2, control.data(), control.size(), 0, directrix.data(), directrix.size(),
                                       &count),
              LINEA_OK);
    const std::vector<double> section = section_of(tent_curve());
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.feature_class = LINEA_FEATURE_GROOVE;
    p.section_points = section.data();
    p.section_point_count = section.size() / 3;
    p.directrix = directrix.data();
    p.directrix_count = count;
    p.insertion_level = 2;
    p.alpha = 0.25;
    EXPECT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
    HostMesh m = mesh_of(s);
    linea_surface_release(s);
    return m;
  }());
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
}

TEST_F(StandInMayaTest, ALevelLineaCannotRefineToIsRefusedAndChangesNothing) {
  const HostMesh before = plane();
  select_path(kRow3);
  EXPECT_FALSE(maya.executeCommand("lineaSweep -level 11"));
  EXPECT_NE(error_text().find("-l/-level: level: 11 is outside 0..10"), std::string::npos) << error_text();
  expect_identical(plane(), before);
  EXPECT_EQ(maya.undoQueueLength(), 0u);
}

}  // namespace
}  // namespace maya_style_test
