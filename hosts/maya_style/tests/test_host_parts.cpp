// The parts under the command: MArgDatabase against an MSyntax, and selected edges ordered into vertex paths.
#include <gtest/gtest.h>

#include "edge_paths.h"
#include "maya/MArgDatabase.h"
#include "stand_in_maya.h"
#include "sweep_syntax.h"

namespace maya_style_test {
namespace {

using linea_maya::order_edge_paths;
using linea_maya::VertexPath;

MArgDatabase parse(const std::string& line, MStatus& status) {
  MString name;
  MArgList args;
  EXPECT_TRUE(split_command_line(line, name, args));
  return MArgDatabase(linea_maya::sweep_syntax(), args, &status);
}

TEST(MArgDatabaseTest, ShortAndLongNamesReachTheSameFlag) {
  StandInMaya maya;
  MStatus status;
  const MArgDatabase db = parse("lineaSweep -scale 0.5 -t groove", status);
  ASSERT_TRUE(status) << status.errorString();
  double k = 0.0;
  ASSERT_TRUE(db.getFlagArgument("-k", 0, k));
  EXPECT_EQ(k, 0.5);
  MString type;
  ASSERT_TRUE(db.getFlagArgument("-type", 0, type));
  EXPECT_EQ(type, "groove");
  EXPECT_EQ(db.numberOfFlagsUsed(), 2u);
  EXPECT_FALSE(db.isFlagSet("-alpha"));
}

TEST(MArgDatabaseTest, MultiUseFlagsKeepEveryUseInOrder) {
  StandInMaya maya;
  MStatus status;
  const MArgDatabase db = parse("lineaSweep -p 0:constant:1 -portion 3:monotone:1:0.5 -p 5:constant:0.5", status);
  ASSERT_TRUE(status) << status.errorString();
  ASSERT_EQ(db.numberOfFlagUses("-portion"), 3u);
  MArgList use;
  ASSERT_TRUE(db.getFlagArgumentList("-p", 1, use));
  EXPECT_EQ(use.asString(0), "3:monotone:1:0.5");
  EXPECT_FALSE(db.getFlagArgumentList("-p", 3, use));
}

TEST(MArgDatabaseTest, NegativeNumbersAndSeveralValuesPerFlag) {
  StandInMaya maya;
  MStatus status;
  const MArgDatabase db = parse("lineaSweep -step -1 -.5 2e-1 -ang -30", status);
  ASSERT_TRUE(status) << status.errorString();
  double x = 0, y = 0, z = 0, angle = 0;
  db.getFlagArgument("-step", 0, x);
  db.getFlagArgument("-step", 1, y);
  db.getFlagArgument("-step", 2, z);
  db.getFlagArgument("-angle", 0, angle);
  EXPECT_EQ(x, -1.0);
  EXPECT_EQ(y, -0.5);
  EXPECT_EQ(z, 0.2);
  EXPECT_EQ(angle, -30.0);
}

TEST(MArgDatabaseTest, ObjectsFallBackToTheActiveSelection) {
  StandInMaya maya;
  HostCurve curve;
  curve.cvs = {MPoint(0, 0, 0), MPoint(1, 0, 0)};
  maya.addCurve("curve1", curve);
  maya.addCurve("curve2", curve);
  ASSERT_TRUE(maya.select({"curve1"}));
  MStatus status;
  MSelectionList objects;
  parse("lineaSweep -t rib", status).getObjects(objects);
  ASSERT_EQ(objects.length(), 1u);
  MStringArray names;
  objects.getSelectionStrings(names);
  EXPECT_EQ(names, MStringArray{"curve1"});
  parse("lineaSweep -t rib curve2", status).getObjects(objects);
  objects.getSelectionStrings(names);
  EXPECT_EQ(names, MStringArray{"curve2"});
}

TEST(EdgePathsTest, EdgesInAnyOrderAndDirectionMakeOnePath) {
  std::vector<VertexPath> paths;
  EXPECT_EQ(order_edge_paths({{38, 37}, {35, 36}, {37, 36}}, {}, paths), "");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{35, 36, 37, 38}));
  EXPECT_FALSE(paths[0].closed);
}

TEST(EdgePathsTest, AStartVertexReversesTheWalk) {
  std::vector<VertexPath> paths;
  EXPECT_EQ(order_edge_paths({{35, 36}, {36, 37}}, {37}, paths), "");
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{37, 36, 35}));
}

TEST(EdgePathsTest, ALoopIsClosedAndStartsAtItsLowestVertex) {
  std::vector<VertexPath> paths;
  EXPECT_EQ(order_edge_paths({{5, 9}, {9, 8}, {8, 4}, {4, 5}}, {}, paths), "");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0].closed);
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{4, 5, 9, 8}));
  EXPECT_EQ(order_edge_paths({{5, 9}, {9, 8}, {8, 4}, {4, 5}}, {9}, paths), "");
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{9, 5, 4, 8}));
}

TEST(EdgePathsTest, SeparatePiecesComeInTheOrderTheyAreMet) {
  std::vector<VertexPath> paths;
  EXPECT_EQ(order_edge_paths({{50, 51}, {13, 14}, {51, 52}}, {}, paths), "");
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{50, 51, 52}));
  EXPECT_EQ(paths[1].vertices, (std::vector<int32_t>{13, 14}));
}

TEST(EdgePathsTest, ABranchIsRefusedAndThePathsAreLeftAlone) {
  std::vector<VertexPath> paths{VertexPath{{1, 2}, false}};
  EXPECT_EQ(order_edge_paths({{1, 2}, {2, 3}, {2, 4}}, {}, paths),
            "the selected edges branch at vertex 2 (3 of them meet there); select edges that form one path per feature");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].vertices, (std::vector<int32_t>{1, 2}));
}

}  // namespace
}  // namespace maya_style_test
