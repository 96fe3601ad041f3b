// lineaSweep selection errors: no path, a branching path, components of two meshes, a missing curve, each with its own error and the host mesh unchanged.
#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

class BadSelection : public StandInMayaTest {
 protected:
  void SetUp() override {
    StandInMayaTest::SetUp();
    maya.addMesh("pPlane2", grid_mesh(4, 4));
    HostCurve quadratic = tent_curve();
    quadratic.degree = 2;
    maya.addCurve("curve2", tent_curve(0.4, 0.2));
    maya.addCurve("curve3", quadratic);
    before1 = plane();
    before2 = *maya.mesh("pPlane2");
  }

  // Runs the command on the given selection; expects exactly `error` shown and nothing changed.
  void expect_refused(const std::vector<std::string>& selection, const std::string& error,
                      const std::string& line = "lineaSweep") {
    ASSERT_TRUE(maya.select(selection)) << error_text();
    const MStatus status = maya.executeCommand(line);
    EXPECT_FALSE(status);
    ASSERT_EQ(maya.errors().size(), 1u) << error_text();
    EXPECT_EQ(maya.errors()[0], "lineaSweep: " + error);
    expect_identical(plane(), before1);
    expect_identical(*maya.mesh("pPlane2"), before2);
    EXPECT_EQ(maya.undoQueueLength(), 0u);
  }

  std::vector<std::string> row3(std::vector<std::string> more) const {
    std::vector<std::string> names = edge_names("pPlane1", plane(), kRow3);
    names.insert(names.end(), more.begin(), more.end());
    return names;
  }

  HostMesh before1, before2;
};

TEST_F(BadSelection, NothingSelected) {
  expect_refused({}, "selection: nothing is selected; select mesh edges or vertices (the directrix) and a NURBS "
                     "curve (the section)");
}

TEST_F(BadSelection, CurveMissing) {
  expect_refused(row3({}), "selection: no NURBS curve is selected for the section");
}

TEST_F(BadSelection, OnlyTheCurve) {
  expect_refused({"curve1"}, "selection: no mesh edges or vertices are selected for the directrix");
}

TEST_F(BadSelection, TheWholeMesh) {
  expect_refused({"pPlane1", "curve1"},
                 "pPlane1: the whole mesh is selected; select its edges or vertices for the directrix");
}

TEST_F(BadSelection, EdgesThatBranch) {
  // Row 3 plus the edge from its vertex 38 up to 49: three selected edges meet at 38.
  std::vector<std::string> names = row3({"curve1"});
  for (const std::string& e : edge_names("pPlane1", plane(), {38, 49})) names.push_back(e);
  expect_refused(names, "selection: the selected edges branch at vertex 38 (3 of them meet there); select edges "
                        "that form one path per feature");
}

TEST_F(BadSelection, VerticesOfAnotherMesh) {
  const std::string firstEdge = edge_names("pPlane1", plane(), kRow3).front();
  expect_refused(row3({"pPlane2.vtx[6]", "curve1"}),
                 "pPlane2.vtx[6]: on mesh pPlane2, but " + firstEdge + " is on pPlane1; select the components of one mesh");
}

TEST_F(BadSelection, AStartVertexInsideThePath) {
  expect_refused(row3({"pPlane1.vtx[38]", "curve1"}),
                 "selection: vertex 38 is inside the selected edge path, not at one of its ends (35 and 41); select an "
                 "end vertex to mark where the path starts");
}

TEST_F(BadSelection, TwoStartVerticesOnOnePath) {
  expect_refused(row3({"pPlane1.vtx[35]", "pPlane1.vtx[41]", "curve1"}),
                 "selection: vertices 35 and 41 are both selected on one edge path; select one vertex per path to "
                 "mark where it starts");
}

TEST_F(BadSelection, AVertexOffTheEdges) {
  expect_refused(row3({"pPlane1.vtx[12]", "curve1"}), "selection: vertex 12 is not on the selected edges");
}

TEST_F(BadSelection, VerticesNotJoinedByEdges) {
  expect_refused({"pPlane1.vtx[35]", "pPlane1.vtx[37]", "curve1"},
                 "selection: pPlane1.vtx[35] is not joined by a mesh edge to another selected vertex; select vertices "
                 "along a path of edges");
}

TEST_F(BadSelection, TwoCurves) {
  expect_refused(row3({"curve1", "curve2"}),
                 "selection: curve1 and curve2 are both selected; select one curve for the section");
}

TEST_F(BadSelection, ACurveOfAnotherDegree) {
  expect_refused(row3({"curve3"}),
                 "curve3: a section curve of degree 2; use degree 1 (a polyline) or 3 (a cubic B-spline)");
}

TEST_F(BadSelection, ClosedAskedOfAnOpenPath) {
  expect_refused(row3({"curve1"}),
                 "-cl/-closed on: the selection is an open path (from vertex 35 to 41); select a closed edge loop",
                 "lineaSweep -closed on");
}

TEST_F(BadSelection, OpenAskedOfAClosedLoop) {
  std::vector<std::string> names = edge_names("pPlane1", plane(), {25, 26, 27, 38, 49, 48, 47, 36, 25});
  names.push_back("curve1");
  expect_refused(names, "-cl/-closed off: the selection is a closed edge loop (through vertex 25)", "lineaSweep -closed off");
}

TEST_F(BadSelection, AGeneratedPatternOfTwoPaths) {
  std::vector<std::string> names = row3({"curve1"});
  for (const std::string& e : edge_names("pPlane1", plane(), {13, 14, 15})) names.push_back(e);
  expect_refused(names, "-pat/-pattern: a generated pattern repeats one path, but the selection holds 2 separate paths",
                 "lineaSweep -pattern translation 2 -step 0 3 0");
}

TEST_F(BadSelection, AnUnknownObjectOnTheCommandLine) {
  expect_refused(row3({"curve1"}), "pCube1.e[3]: no object matches this name", "lineaSweep pCube1.e[3] curve1");
}

TEST_F(BadSelection, TheHostRefusesComponentsItsMeshLacks) {
  ASSERT_TRUE(maya.select(row3({"curve1"})));
  EXPECT_FALSE(maya.select({"pPlane1.vtx[77]"}));
  EXPECT_EQ(error_text(), "pPlane1.vtx[77]: pPlane1 has 77 vertices\n");
  EXPECT_FALSE(maya.select({"curve1.vtx[0]"}));
  EXPECT_EQ(maya.errors().back(), "curve1.vtx[0]: curve1 is not a mesh; only meshes have components");
  EXPECT_EQ(maya.activeSelection().length(), 7u);  // the selection stayed as it was
}

}  // namespace
}  // namespace maya_style_test
