// lineaSweep on the stand-in host: the rib applied to the host's own mesh through the edit, undone and redone exactly.
#include <map>

#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

// Linea's own result for the tent rib along `path` of `mesh`, and its edit.
struct Reference {
  HostMesh after;
  std::vector<int32_t> removedVertices;
  std::map<int32_t, int32_t> movedVertices;
};

Reference linea_rib(const HostMesh& mesh, const std::vector<int>& path, const HostCurve& section) {
  linea_surface s = surface_of(mesh);
  const std::vector<double> points = section_of(section);
  const std::vector<int32_t> directrix(path.begin(), path.end());
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = points.data();
  p.section_point_count = points.size() / 3;
  p.directrix = directrix.data();
  p.directrix_count = directrix.size();
  linea_edit edit = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  Reference r;
  r.after = mesh_of(s);
  linea_edit_summary summary{};
  summary.struct_size = sizeof(summary);
  linea_edit_get_summary(edit, &summary);
  r.removedVertices.resize(summary.removed_vertex_count);
  linea_edit_removed(edit, r.removedVertices.data(), r.removedVertices.size(), nullptr, 0);
  std::vector<int32_t> from(summary.moved_vertex_count), to(summary.moved_vertex_count);
  linea_edit_moved(edit, from.data(), to.data(), from.size(), nullptr, nullptr, 0);
  for (size_t i = 0; i < from.size(); ++i) r.movedVertices[from[i]] = to[i];
  linea_edit_release(edit);
  linea_surface_release(s);
  return r;
}

TEST_F(StandInMayaTest, RibOnGridMatchesLineaResultOnTheHostMesh) {
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type rib -k 1")) << error_text();
  EXPECT_TRUE(maya.errors().empty()) << error_text();
  EXPECT_EQ(maya.result(), "1");  // one member inserted

  const Reference linea = linea_rib(before, kRow3, tent_curve());
  // The documented numbers of this rib: 77 -> 98 vertices (7 removed, 28 added).
  EXPECT_EQ(plane().points.size(), 98u);
  EXPECT_EQ(linea.removedVertices.size(), 7u);
  expect_identical(plane(), linea.after);

  // Every vertex outside the feature is bit-identical, at its mapped index.
  std::size_t kept = 0;
  for (int v = 0; v < static_cast<int>(before.points.size()); ++v) {
    if (std::find(linea.removedVertices.begin(), linea.removedVertices.end(), v) != linea.removedVertices.end())
      continue;
    const auto moved = linea.movedVertices.find(v);
    const int now = moved == linea.movedVertices.end() ? v : moved->second;
    ASSERT_LT(now, static_cast<int>(plane().points.size()));
    EXPECT_TRUE(same_bits(plane().points[now], before.points[v])) << "vertex " << v;
    ++kept;
  }
  EXPECT_EQ(kept, 70u);
  // The rib stands 0.4 above the plane.
  double top = 0.0;
  for (const MPoint& p : plane().points) top = std::max(top, p.z);
  EXPECT_NEAR(top, 0.4, 1e-9);
}

TEST_F(StandInMayaTest, UndoRestoresTheMeshBitForBitAndRedoReappliesIt) {
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type groove"));
  const HostMesh after = plane();
  EXPECT_NE(after.points.size(), before.points.size());
  double bottom = 0.0;  // a groove goes into the surface
  for (const MPoint& p : after.points) bottom = std::min(bottom, p.z);
  EXPECT_NEAR(bottom, -0.4, 1e-9);
  EXPECT_EQ(maya.undoQueueLength(), 1u);

  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  EXPECT_EQ(maya.redoQueueLength(), 1u);

  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), after);

  // Twice round, to show the records survive a full cycle.
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), after);
  EXPECT_FALSE(maya.redo());  // nothing more to redo
}

TEST_F(StandInMayaTest, TwoCommandsUndoInReverseOrder) {
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -t rib -a 0.5"));
  const HostMesh afterFirst = plane();
  // Row 1, columns 2..8, on the edited mesh (its indices were kept).
  select_path({13, 14, 15, 16, 17, 18, 19});
  ASSERT_TRUE(maya.executeCommand("lineaSweep -t cavity -a 0.5")) << error_text();
  EXPECT_EQ(maya.undoQueueLength(), 2u);
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), afterFirst);
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
}

TEST_F(StandInMayaTest, VerticesAloneGiveTheSamePathAsEdges) {
  const HostMesh before = plane();
  std::vector<std::string> names;
  for (int v : kRow3) names.push_back("pPlane1.vtx[" + std::to_string(v) + "]");
  names.push_back("curve1");
  ASSERT_TRUE(maya.select(names));
  ASSERT_TRUE(maya.executeCommand("lineaSweep")) << error_text();
  expect_identical(plane(), linea_rib(before, kRow3, tent_curve()).after);
}

TEST_F(StandInMayaTest, ASelectedEndVertexMarksWhereThePathStarts) {
  // A one-sided section shows the direction: S0 lies on the other side when reversed.
  HostCurve ramp;
  ramp.cvs = {MPoint(-0.3, 0, 0), MPoint(-0.3, 0, 0.3), MPoint(0.3, 0, 0)};
  maya.addCurve("ramp", ramp);
  const HostMesh before = plane();
  select_path(kRow3, {"ramp", "pPlane1.vtx[41]"});
  ASSERT_TRUE(maya.executeCommand("lineaSweep")) << error_text();
  const std::vector<int> reversed(kRow3.rbegin(), kRow3.rend());
  expect_identical(plane(), linea_rib(before, reversed, ramp).after);
  // The direction matters for this section: the forward rib is another mesh.
  const HostMesh forward = linea_rib(before, kRow3, ramp).after;
  ASSERT_EQ(forward.points.size(), plane().points.size());
  bool differs = false;
  for (std::size_t v = 0; v < forward.points.size(); ++v) differs = differs || !same_bits(forward.points[v], plane().points[v]);
  EXPECT_TRUE(differs);
}

TEST_F(StandInMayaTest, ObjectsOnTheCommandLineReplaceTheActiveSelection) {
  const HostMesh before = plane();
  std::string line = "lineaSweep -type rib";
  for (const std::string& e : edge_names("pPlane1", plane(), kRow3)) line += " " + e;
  line += " curve1;";
  ASSERT_TRUE(maya.executeCommand(line)) << error_text();
  expect_identical(plane(), linea_rib(before, kRow3, tent_curve()).after);
}

TEST_F(StandInMayaTest, AClosedEdgeLoopGivesAClosedRib) {
  const HostMesh before = plane();
  // The loop round columns 3..5 of rows 2..4.
  const std::vector<int> loop = {25, 26, 27, 38, 49, 48, 47, 36, 25};
  maya.addCurve("small", tent_curve(0.3, 0.2));
  select_path(loop, {"small"});
  ASSERT_TRUE(maya.executeCommand("lineaSweep -closed on")) << error_text();
  EXPECT_GT(plane().points.size(), before.points.size());
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
}

TEST_F(StandInMayaTest, CreasesFollowLineaAndComeBackOnUndo) {
  // A crease the host already has, away from the feature, on edge (2, 3).
  HostMesh creased = plane();
  creased.edgeCreases[{2, 3}] = 1.5;
  maya.addMesh("pPlane1", creased);
  const HostMesh before = plane();
  select_path(kRow3);
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type rib -crease 3")) << error_text();

  // Linea's own result, the host crease given to it too.
  linea_surface s = surface_of(before);
  ASSERT_EQ(linea_surface_set_edge_sharpness(s, 2, 3, 1.5), LINEA_OK);
  const std::vector<double> section = section_of(tent_curve());
  const std::vector<int32_t> directrix(kRow3.begin(), kRow3.end());
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section.data();
  p.section_point_count = section.size() / 3;
  p.directrix = directrix.data();
  p.directrix_count = directrix.size();
  p.crease_sharpness = 3.0;
  ASSERT_EQ(linea_surface_insert_sweep(s, &p, nullptr, nullptr), LINEA_OK) << linea_last_error_message();
  size_t count = 0;
  ASSERT_EQ(linea_surface_level_crease_count(s, 0, &count), LINEA_OK);
  std::vector<int32_t> ends(2 * count);
  std::vector<double> sharpness(count);
  ASSERT_EQ(linea_surface_level_creases(s, 0, ends.data(), sharpness.data(), count), LINEA_OK);
  std::map<std::pair<int, int>, double> expected;
  for (size_t i = 0; i < count; ++i) expected[std::minmax(ends[2 * i], ends[2 * i + 1])] = sharpness[i];
  linea_surface_release(s);

  EXPECT_GT(count, 10u);  // the feature's boundary edges, both sides
  EXPECT_EQ(expected.at({2, 3}), 1.5);
  EXPECT_EQ(plane().edgeCreases, expected);
  const auto after = plane().edgeCreases;
  ASSERT_TRUE(maya.undo());
  EXPECT_EQ(plane().edgeCreases, before.edgeCreases);
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  EXPECT_EQ(plane().edgeCreases, after);
}

TEST_F(StandInMayaTest, TheExampleOfTheDocsRuns) {
  // docs/hosts-maya-style.md, "An example".
  const HostMesh before = plane();
  ASSERT_TRUE(maya.select({"pPlane1.vtx[35:41]", "curve1"}));
  ASSERT_TRUE(maya.executeCommand("lineaSweep -type groove -k0 0.3 -k1 1")) << error_text();
  const HostMesh grooved = plane();
  ASSERT_TRUE(maya.undo());
  expect_identical(plane(), before);
  ASSERT_TRUE(maya.redo());
  expect_identical(plane(), grooved);
  ASSERT_TRUE(maya.select({"pPlane1.vtx[12:14]", "curve1"}));
  ASSERT_TRUE(maya.executeCommand("lineaSweep -t rib -pattern translation 2 -step 5 0 0")) << error_text();
  EXPECT_EQ(maya.result(), "2");
  EXPECT_EQ(maya.undoQueueLength(), 2u);
  EXPECT_TRUE(maya.errors().empty()) << error_text();
}

TEST_F(StandInMayaTest, UnloadingThePluginRemovesTheCommand) {
  EXPECT_TRUE(maya.hasCommand("lineaSweep"));
  ASSERT_TRUE(maya.unloadPlugin());
  EXPECT_FALSE(maya.hasCommand("lineaSweep"));
  EXPECT_FALSE(maya.executeCommand("lineaSweep"));
  EXPECT_NE(error_text().find("Cannot find procedure \"lineaSweep\""), std::string::npos);
}

}  // namespace
}  // namespace maya_style_test
