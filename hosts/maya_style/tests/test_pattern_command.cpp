// lineaSweep patterns on the stand-in host: several selected paths, generated translations and rotations, undone and redone.
#include <cmath>

#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

const std::vector<int> kRow1 = {13, 14, 15, 16, 17, 18, 19};
const std::vector<int> kRow4 = {46, 47, 48, 49, 50, 51, 52};

linea_sweep_params tent_params(const std::vector<double>& section, linea_feature_class c) {
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.feature_class = c;
  p.section_points = section.data();
  p.section_point_count = section.size() / 3;
  return p;
}

TEST_F(StandInMayaTest, SeveralSelectedPathsInsertOnePattern) {
  const HostMesh before = plane();
  std::vector<std::string> names = edge_names("pPlane1", plane(), kRow1);
  for (const std::string& e : edge_names("pPlane1", plane(), kRow4)) names.push_back(e);
  names.push_back("curve1");
  ASSERT_TRUE(maya.select(names));
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type groove -k 0.8")) << error_text();
  EXPECT_EQ(maya.result(), "2");

  // Linea's own pattern on the same two paths.
  linea_surface s = surface_of(before);
  const std::vector<double> section = section_of(tent_curve());
  linea_sweep_params p = tent_params(section, LINEA_FEATURE_GROOVE);
  p.k = 0.8;
  std::vector<int32_t> directrices(kRow1.begin(), kRow1.end());
  directrices.insert(directrices.end(), kRow4.begin(), kRow4.end());
  const size_t counts[] = {kRow1.size(), kRow4.size()};
  ASSERT_EQ(linea_surface_insert_sweep_pattern(s, &p, directrices.data(), counts, nullptr, 2, nullptr, nullptr), LINEA_OK)
      << linea_last_error_message();
  const HostMesh expected = mesh_of(s);
  linea_surface_release(s);
  EXPECT_EQ(expected.points.size(), before.points.size() + 2 * (28 - 7));
  expect_identical(plane(), expected);

  const HostMesh after = plane();
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), after);
}

TEST_F(StandInMayaTest, GeneratedTranslationPatternMatchesLinea) {
  const HostMesh before = plane();
  select_path(kRow1);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type rib -pattern translation 2 -step 0 3 0")) << error_text();
  EXPECT_EQ(maya.result(), "2");

  linea_surface s = surface_of(before);
  const std::vector<double> section = section_of(tent_curve());
  linea_sweep_params p = tent_params(section, LINEA_FEATURE_RIB);
  const std::vector<int32_t> first(kRow1.begin(), kRow1.end());
  p.directrix = first.data();
  p.directrix_count = first.size();
  linea_pattern_transform t;
  linea_pattern_transform_init(&t);
  t.step[1] = 3.0;
  ASSERT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, nullptr, nullptr), LINEA_OK)
      << linea_last_error_message();
  const HostMesh expected = mesh_of(s);
  linea_surface_release(s);
  expect_identical(plane(), expected);

  const HostMesh after = plane();
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), after);
}

TEST_F(StandInMayaTest, GeneratedRotationPatternTurnsThePathAboutTheAxis) {
  // An 8 x 8 grid; row 1, columns 3..5, turned half round (4, 4) lands on row 7.
  maya.addMesh("pPlane2", grid_mesh(8, 8, gentle_height));
  const HostMesh before = *maya.mesh("pPlane2");
  std::vector<std::string> names = edge_names("pPlane2", before, {12, 13, 14});
  names.push_back("curve1");
  ASSERT_TRUE(maya.select(names));
  ASSERT_TRUE(maya.executeCommand("lineaSweep -t bump -pat rotation 2 -ang 180 -ap 4 4 0 -ad 0 0 1")) << error_text();

  linea_surface s = surface_of(before);
  const std::vector<double> section = section_of(tent_curve());
  linea_sweep_params p = tent_params(section, LINEA_FEATURE_BUMP);
  const int32_t first[] = {12, 13, 14};
  p.directrix = first;
  p.directrix_count = 3;
  linea_pattern_transform t;
  linea_pattern_transform_init(&t);
  t.kind = LINEA_PATTERN_ROTATION;
  t.axis_point[0] = t.axis_point[1] = 4.0;
  t.angle = M_PI;
  ASSERT_EQ(linea_surface_insert_sweep_generated_pattern(s, &p, 2, &t, nullptr, nullptr), LINEA_OK)
      << linea_last_error_message();
  const HostMesh expected = mesh_of(s);
  linea_surface_release(s);
  expect_identical(*maya.mesh("pPlane2"), expected);
  ASSERT_TRUE(maya.undo());
  expect_identical(*maya.mesh("pPlane2"), before);
}

TEST_F(StandInMayaTest, PatternMembersTooCloseAreRefusedWithTheMemberNamed) {
  const HostMesh before = plane();
  std::vector<std::string> names = edge_names("pPlane1", plane(), kRow3);
  for (const std::string& e : edge_names("pPlane1", plane(), kRow4)) names.push_back(e);
  names.push_back("curve1");
  ASSERT_TRUE(maya.select(names));
  EXPECT_FALSE(maya.executeCommand("lineaSweep"));
  const std::string errors = error_text();
  EXPECT_NE(errors.find("the rib pattern was not inserted"), std::string::npos) << errors;
  EXPECT_NE(errors.find("selections[0].directrix (pattern member 0, the selected edges)"), std::string::npos) << errors;
  EXPECT_NE(errors.find("too close"), std::string::npos) << errors;
  expect_identical(plane(), before);
  EXPECT_EQ(maya.undoQueueLength(), 0u);
}

}  // namespace
}  // namespace maya_style_test
