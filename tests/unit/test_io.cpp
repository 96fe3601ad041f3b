// Unit tests of linea::io: OBJ/PLY/OFF round trips, STL output, and the errors for bad input.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/mesh_io.h"

namespace {

namespace fs = std::filesystem;
using linea::Error;
using linea::Status;
using linea::mesh::BoundaryInterpolation;
using linea::mesh::MeshData;

// A fresh directory per test, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("linea_test_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& file) const { return (dir_ / file).string(); }

  std::string write_file(const std::string& file, const std::string& bytes) const {
    const std::string p = path(file);
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

  fs::path dir_;
};

// Runs `action`, expecting linea::Error with `status` and a message containing every fragment.
void expect_error(const std::function<void()>& action, Status status,
                  std::initializer_list<std::string> fragments) {
  try {
    action();
    ADD_FAILURE() << "expected linea::Error, nothing was thrown";
  } catch (const Error& error) {
    EXPECT_EQ(error.status(), status) << error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << "message '" << error.what() << "' lacks '" << fragment << "'";
    }
  }
}

MeshData obj_text(const std::string& text) {
  std::istringstream in(text);
  return linea::io::read_obj(in, "shape.obj");
}

MeshData off_text(const std::string& text) {
  std::istringstream in(text);
  return linea::io::read_off(in, "shape.off");
}

std::uint64_t bits(double value) {
  std::uint64_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

void expect_same_positions(const MeshData& a, const MeshData& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(bits(a.positions[i]), bits(b.positions[i]))
        << "coordinate " << i << ": " << a.positions[i] << " vs " << b.positions[i];
  }
}

void expect_same_faces(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.face_sizes, b.face_sizes);
  EXPECT_EQ(a.face_vertices, b.face_vertices);
}

// A triangle, a quad and a pentagon around awkward coordinates: values with
// no short decimal form, -0, subnormals and the extremes of double.
MeshData mixed_polygons() {
  MeshData mesh;
  mesh.positions = {0.1,
                    1.0 / 3.0,
                    -0.0,
                    2.0 / 3.0,
                    1e-300,
                    std::numeric_limits<double>::denorm_min(),
                    std::numeric_limits<double>::max(),
                    -std::numeric_limits<double>::max(),
                    std::numeric_limits<double>::min(),
                    3.141592653589793,
                    -2.718281828459045,
                    1e22,
                    0.30000000000000004,
                    123456.789e10,
                    -7.0,
                    1.0,
                    2.0,
                    3.0,
                    4.5,
                    5.25,
                    -6.125};
  mesh.face_sizes = {3, 4, 5};
  mesh.face_vertices = {0, 1, 2, 0, 2, 3, 4, 0, 4, 5, 6, 1};
  return mesh;
}

// A unit cube whose coordinates have no exact short decimal form either.
MeshData cube() {
  MeshData mesh;
  const double s = 0.1;
  mesh.positions = {0, 0, 0, s, 0, 0, s, s, 0, 0, s, 0, 0, 0, s, s, 0, s, s, s, s, 0, s, s};
  mesh.face_sizes = {4, 4, 4, 4, 4, 4};
  mesh.face_vertices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};
  return mesh;
}

// ---------------------------------------------------------------- formats

TEST(IoFormat, ExtensionsAreCaseInsensitive) {
  using linea::io::format_from_path;
  using linea::io::MeshFormat;
  EXPECT_EQ(format_from_path("a/b/shape.obj"), MeshFormat::obj);
  EXPECT_EQ(format_from_path("SHAPE.OBJ"), MeshFormat::obj);
  EXPECT_EQ(format_from_path("x.Ply"), MeshFormat::ply);
  EXPECT_EQ(format_from_path("x.off"), MeshFormat::off);
  EXPECT_EQ(format_from_path("x.STL"), MeshFormat::stl);
}

TEST(IoFormat, UnknownExtensionIsUnsupported) {
  expect_error([] { linea::io::format_from_path("dir/mesh.xyz"); }, Status::unsupported,
               {"unknown mesh file extension '.xyz' in 'dir/mesh.xyz' "
                "(expected .obj, .ply, .off, .stl)"});
  expect_error([] { linea::io::read_mesh("mesh.xyz"); }, Status::unsupported, {"'.xyz'"});
  expect_error([] { linea::io::write_mesh("mesh.xyz", MeshData{}); }, Status::unsupported,
               {"'.xyz'"});
  expect_error([] { linea::io::format_from_path("noextension"); }, Status::unsupported,
               {"'noextension'", "no extension"});
}

TEST_F(IoTest, MissingFileIsAnIoError) {
  const std::string missing = path("missing.obj");
  expect_error([&] { linea::io::read_mesh(missing); }, Status::io_error,
               {"cannot open '" + missing + "' for reading: No such file or directory"});
  expect_error([&] { linea::io::read_mesh(path("missing.ply")); }, Status::io_error,
               {"for reading: No such file or directory"});
  expect_error([&] { linea::io::read_mesh(path("missing.off")); }, Status::io_error,
               {"for reading"});
}

TEST_F(IoTest, DirectoryIsAnIoError) {
  fs::create_directories(path("folder.obj"));
  expect_error([&] { linea::io::read_mesh(path("folder.obj")); }, Status::io_error,
               {"cannot open '" + path("folder.obj") + "' for reading"});
}

TEST_F(IoTest, UnwritablePathIsAnIoError) {
  const std::string target = path("no/such/dir/out.obj");
  expect_error([&] { linea::io::write_mesh(target, cube()); }, Status::io_error,
               {"cannot open '" + target + "' for writing"});
}

TEST_F(IoTest, ReadingStlIsUnsupported) {
  const std::string file = path("cube.stl");
  linea::io::write_mesh(file, cube());
  expect_error([&] { linea::io::read_mesh(file); }, Status::unsupported, {"'" + file + "'", "STL"});
}

TEST_F(IoTest, WritingAnInconsistentMeshIsRejectedBeforeTouchingTheFile) {
  const std::string file = write_file("keep.obj", "v 0 0 0\n");
  MeshData broken = cube();
  broken.face_vertices[5] = 42;
  expect_error([&] { linea::io::write_mesh(file, broken); }, Status::invalid_mesh,
               {"face 1 refers to vertex 42"});
  MeshData mesh = linea::io::read_mesh(file);
  EXPECT_EQ(mesh.vertex_count(), 1u);  // the old content is still there

  MeshData sizes = cube();
  sizes.face_sizes.push_back(3);
  std::ostringstream out;
  expect_error([&] { linea::io::write_obj(out, sizes); }, Status::invalid_mesh, {"face sizes"});
}

// ---------------------------------------------------------------- OBJ

TEST_F(IoTest, ObjRoundTripKeepsEverything) {
  MeshData mesh = mixed_polygons();
  mesh.creases = {{0, 1, 2.5}, {1, 2, 0.1}, {5, 6, 10.0}};
  mesh.corners = {{3, 1.0 / 3.0}, {6, 4.0}};
  mesh.holes = {2, 0};
  for (BoundaryInterpolation boundary :
       {BoundaryInterpolation::none, BoundaryInterpolation::edge_only,
        BoundaryInterpolation::edge_and_corner}) {
    mesh.boundary = boundary;
    const std::string file = path("mesh.obj");
    linea::io::write_mesh(file, mesh);
    const MeshData back = linea::io::read_mesh(file);
    expect_same_positions(mesh, back);
    expect_same_faces(mesh, back);
    ASSERT_EQ(back.creases.size(), mesh.creases.size());
    for (std::size_t i = 0; i < mesh.creases.size(); ++i) {
      EXPECT_EQ(back.creases[i].v0, mesh.creases[i].v0);
      EXPECT_EQ(back.creases[i].v1, mesh.creases[i].v1);
      EXPECT_EQ(bits(back.creases[i].sharpness), bits(mesh.creases[i].sharpness));
    }
    ASSERT_EQ(back.corners.size(), mesh.corners.size());
    for (std::size_t i = 0; i < mesh.corners.size(); ++i) {
      EXPECT_EQ(back.corners[i].vertex, mesh.corners[i].vertex);
      EXPECT_EQ(bits(back.corners[i].sharpness), bits(mesh.corners[i].sharpness));
    }
    EXPECT_EQ(back.holes, mesh.holes);
    EXPECT_EQ(back.boundary, mesh.boundary);
    EXPECT_FALSE(back.scheme.has_value());
  }
}

TEST(IoObj, WriterUsesOpenSubdivTags) {
  MeshData mesh = cube();
  mesh.creases = {{0, 1, 2.0}};
  mesh.corners = {{7, 3.0}};
  mesh.holes = {4, 5};
  mesh.boundary = BoundaryInterpolation::edge_and_corner;
  std::ostringstream out;
  linea::io::write_obj(out, mesh);
  const std::string text = out.str();
  EXPECT_NE(text.find("\nv 0.1 0.1 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nf 1 4 3 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt crease 2/1/0 0 1 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt corner 1/1/0 7 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt hole 2/0/0 4 5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nt interpolateboundary 1/0/0 1\n"), std::string::npos) << text;

  std::ostringstream plain;
  linea::io::write_obj(plain, cube());
  EXPECT_EQ(plain.str().find("\nt "), std::string::npos) << "no tags for a plain mesh";
}

TEST(IoObj, IndexFormsAndNegativeIndices) {
  const MeshData mesh = obj_text(
      "# a comment\n"
      "mtllib shape.mtl\n"
      "o thing\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 1 0 1.0\n"          // with w
      "v 0 1 0 0.5 0.5 0.5\n"  // with a colour
      "vt 0 0\n"
      "vn 0 0 1\n"
      "g group\n"
      "s 1\n"
      "usemtl red\n"
      "f 1 2 3 4\n"
      "f 1/1 2/1 3/1\n"
      "f 1//1 3//1 4//1\n"
      "f 1/1/1 2/1/1 4/1/1   # trailing comment\n"
      "f -4 -3 -2 -1\n"
      "l 1 2\n");
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.face_sizes, (std::vector<std::int32_t>{4, 3, 3, 3, 4}));
  EXPECT_EQ(mesh.face_vertices,
            (std::vector<std::int32_t>{0, 1, 2, 3, 0, 1, 2, 0, 2, 3, 0, 1, 3, 0, 1, 2, 3}));
  EXPECT_TRUE(mesh.creases.empty());
  EXPECT_FALSE(mesh.boundary.has_value());
  EXPECT_FALSE(mesh.scheme.has_value());
}

TEST(IoObj, NegativeIndicesAreRelativeToTheVerticesSoFar) {
  const MeshData mesh = obj_text(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f -3 -2 -1\n"
      "v 1 1 0\n"
      "f -3 -1 -2\n");
  EXPECT_EQ(mesh.face_vertices, (std::vector<std::int32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(IoObj, CrlfLinesAndForwardReferences) {
  // A face may name vertices defined further down; tags may come first.
  const MeshData mesh = obj_text(
      "t crease 2/1/0 0 2 1.5\r\n"
      "f 1 2 3\r\n"
      "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\n");
  EXPECT_EQ(mesh.vertex_count(), 3u);
  EXPECT_EQ(mesh.face_vertices, (std::vector<std::int32_t>{0, 1, 2}));
  ASSERT_EQ(mesh.creases.size(), 1u);
  EXPECT_EQ(mesh.creases[0].v1, 2);
  EXPECT_EQ(mesh.creases[0].sharpness, 1.5);
}

constexpr const char* kQuadStrip =
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n"
    "v 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\n"
    "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n";

TEST(IoObj, CreaseChainWithOneSharpness) {
  const MeshData mesh = obj_text(std::string(kQuadStrip) + "t crease 4/1/0 0 1 2 3 2.5\n");
  ASSERT_EQ(mesh.creases.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_EQ(mesh.creases[e].v0, static_cast<std::int32_t>(e));
    EXPECT_EQ(mesh.creases[e].v1, static_cast<std::int32_t>(e + 1));
    EXPECT_EQ(mesh.creases[e].sharpness, 2.5);
  }
}

TEST(IoObj, CreaseChainWithOneSharpnessPerEdge) {
  const MeshData mesh = obj_text(std::string(kQuadStrip) + "t crease 4/3/0 4 5 6 7 1 2 3\n");
  ASSERT_EQ(mesh.creases.size(), 3u);
  EXPECT_EQ(mesh.creases[0].v0, 4);
  EXPECT_EQ(mesh.creases[0].v1, 5);
  EXPECT_EQ(mesh.creases[0].sharpness, 1.0);
  EXPECT_EQ(mesh.creases[1].sharpness, 2.0);
  EXPECT_EQ(mesh.creases[2].v0, 6);
  EXPECT_EQ(mesh.creases[2].v1, 7);
  EXPECT_EQ(mesh.creases[2].sharpness, 3.0);
}

TEST(IoObj, SmoothCreasesAreNotStored) {
  // OpenSubdiv clamps negative sharpness to 0, and 0 is smooth.
  const MeshData mesh =
      obj_text(std::string(kQuadStrip) + "t crease 3/2/0 0 1 2 0 -1\nt corner 2/1/0 0 3 0\n");
  EXPECT_TRUE(mesh.creases.empty());
  EXPECT_TRUE(mesh.corners.empty());
}

TEST(IoObj, CornersHolesAndIgnoredTags) {
  const MeshData mesh = obj_text(std::string(kQuadStrip) +
                                 "t corner 1/1/0 0 10\n"
                                 "t corner 2/2/0 3 7 1.5 2.5\n"
                                 "t hole 2/0/0 0 2\n"
                                 "t smoothtriangles 0/0/1 smooth\n"
                                 "t creasemethod 0/0/1 chaikin\n"
                                 "t facevaryinginterpolateboundary 1/0/0 1\n"
                                 "t someothertag 1/1/1 4 0.5 text\n");
  ASSERT_EQ(mesh.corners.size(), 3u);
  EXPECT_EQ(mesh.corners[0].vertex, 0);
  EXPECT_EQ(mesh.corners[0].sharpness, 10.0);
  EXPECT_EQ(mesh.corners[1].vertex, 3);
  EXPECT_EQ(mesh.corners[1].sharpness, 1.5);
  EXPECT_EQ(mesh.corners[2].vertex, 7);
  EXPECT_EQ(mesh.corners[2].sharpness, 2.5);
  EXPECT_EQ(mesh.holes, (std::vector<std::int32_t>{0, 2}));
  EXPECT_FALSE(mesh.boundary.has_value());
}

TEST(IoObj, InterpolateBoundaryFollowsOpenSubdivNumbering) {
  // OpenSubdiv (regression/common/far_utils.h) and RenderMan: 1 is edge-and-corner.
  const auto boundary_of = [](const char* value) {
    return obj_text(std::string(kQuadStrip) + "t interpolateboundary 1/0/0 " + value + "\n")
        .boundary;
  };
  EXPECT_EQ(boundary_of("0"), BoundaryInterpolation::none);
  EXPECT_EQ(boundary_of("1"), BoundaryInterpolation::edge_and_corner);
  EXPECT_EQ(boundary_of("2"), BoundaryInterpolation::edge_only);
  expect_error([&] { boundary_of("3"); }, Status::parse_error, {"shape.obj:12:", "value 3"});
}

TEST(IoObj, MalformedVertexNamesTheLine) {
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nv 1 zero 0\n"); }, Status::parse_error,
               {"shape.obj:3:", "'zero'", "not a number"});
  expect_error([] { obj_text("v 0 0 0\n\nv 1 0\n"); }, Status::parse_error,
               {"shape.obj:3:", "3 coordinates", "found 2"});
  expect_error([] { obj_text("v 0 0 0 1 2 3 4 5\n"); }, Status::parse_error,
               {"shape.obj:1:", "found 8"});
  expect_error([] { obj_text("v 1.5e 0 0\n"); }, Status::parse_error, {"shape.obj:1:", "'1.5e'"});
}

TEST(IoObj, NonFiniteCoordinatesAreRejected) {
  expect_error([] { obj_text("v 0 0 0\nv nan 0 0\n"); }, Status::parse_error,
               {"shape.obj:2:", "'nan'", "not a finite number"});
  expect_error([] { obj_text("v 0 -inf 0\n"); }, Status::parse_error,
               {"shape.obj:1:", "'-inf'", "finite"});
  expect_error([] { obj_text("v 0 0 1e999\n"); }, Status::parse_error,
               {"shape.obj:1:", "'1e999' is out of the range of double"});
  expect_error([] { obj_text("v 0 0 0 nan\n"); }, Status::parse_error, {"shape.obj:1:"});
}

TEST(IoObj, FaceIndexOutOfRangeNamesTheFaceLine) {
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"); },
               Status::parse_error, {"shape.obj:5:", "vertex 4", "3 vertices"});
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"); }, Status::parse_error,
               {"shape.obj:4:", "index 0"});
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"); }, Status::parse_error,
               {"shape.obj:4:", "'-4'", "before the first vertex"});
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n"); },
               Status::parse_error, {"shape.obj:4:", "out of range"});
}

TEST(IoObj, MalformedFaceCorners) {
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (const char* corner : {"3/", "3//", "3/1/", "3/x", "/3", "3/1/1/1", "three", "3/0"}) {
    expect_error([&] { obj_text(verts + "f 1 2 " + corner + "\n"); }, Status::parse_error,
                 {"shape.obj:4:", std::string("'") + corner + "'"});
  }
}

TEST(IoObj, FacesNeedThreeVertices) {
  // Decision: a face of fewer than 3 vertices is rejected while parsing, where
  // its line is known, rather than left for the topology checker.
  expect_error([] { obj_text("v 0 0 0\nv 1 0 0\nf 1 2\n"); }, Status::parse_error,
               {"shape.obj:3:", "2 vertices", "at least 3"});
  expect_error([] { obj_text("v 0 0 0\nf\n"); }, Status::parse_error,
               {"shape.obj:2:", "0 vertices"});
}

TEST(IoObj, FacesKeepTheirTopologyProblems) {
  // Repeated vertices and non-manifold edges are the topology checker's business.
  const MeshData mesh = obj_text(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\n"
      "f 1 2 2 3\nf 1 2 3\nf 1 2 4\nf 2 1 5\n");
  EXPECT_EQ(mesh.face_count(), 4u);
  EXPECT_EQ(mesh.face_sizes[0], 4);
}

TEST(IoObj, BadTagCounts) {
  const std::string strip = kQuadStrip;  // 11 lines
  expect_error(
      [&] { obj_text(strip + "t crease 2/1/0 0 1\n"); }, Status::parse_error,
      {"shape.obj:12:", "'crease'", "announces 2 ints, 1 float and 0 strings", "but has 2 values"});
  expect_error([&] { obj_text(strip + "t crease 2/1/0 0 1 1 7\n"); }, Status::parse_error,
               {"shape.obj:12:", "but has 4 values"});
  expect_error([&] { obj_text(strip + "t crease 2/1 0 1 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "nints/nfloats/nstrings"});
  expect_error([&] { obj_text(strip + "t crease -2/1/0 0 1 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "nints/nfloats/nstrings"});
  expect_error([&] { obj_text(strip + "t crease\n"); }, Status::parse_error, {"shape.obj:12:"});
  expect_error([&] { obj_text(strip + "t crease 3/2/0 0 1 2 1 2 \nt crease 3/3/0 0 1 2 1 2 3\n"); },
               Status::parse_error, {"shape.obj:13:", "needs 1 or 2 sharpness values, found 3"});
  expect_error([&] { obj_text(strip + "t crease 1/1/0 0 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "at least 2 vertices"});
  expect_error([&] { obj_text(strip + "t corner 2/3/0 0 1 1 2 3\n"); }, Status::parse_error,
               {"shape.obj:12:", "'corner'", "found 3"});
  expect_error([&] { obj_text(strip + "t crease 2/1/0 0 1.5 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "'1.5'", "not an integer"});
  expect_error([&] { obj_text(strip + "t crease 2/1/0 0 1 nan\n"); }, Status::parse_error,
               {"shape.obj:12:", "'nan'", "finite"});
  expect_error([&] { obj_text(strip + "t interpolateboundary 2/0/0 1 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "exactly 1 int"});
  expect_error([&] { obj_text(strip + "t hole 1/1/0 0 1\n"); }, Status::parse_error,
               {"shape.obj:12:", "'hole'", "no floats"});
}

TEST(IoObj, TagIndicesOutOfRangeNameTheTagLine) {
  // Checked at the end of the file, since tags may precede the vertices.
  expect_error([] { obj_text("t crease 2/1/0 0 9 1\n" + std::string(kQuadStrip)); },
               Status::parse_error, {"shape.obj:1:", "'crease'", "vertex 9", "8 vertices"});
  expect_error([] { obj_text(std::string(kQuadStrip) + "t corner 1/1/0 8 1\n"); },
               Status::parse_error, {"shape.obj:12:", "'corner'", "vertex 8"});
  expect_error([] { obj_text(std::string(kQuadStrip) + "t hole 2/0/0 0 3\n"); },
               Status::parse_error, {"shape.obj:12:", "'hole'", "face 3", "3 faces"});
  expect_error([] { obj_text(std::string(kQuadStrip) + "t crease 2/1/0 -1 0 1\n"); },
               Status::parse_error, {"shape.obj:12:", "-1"});
}

TEST(IoObj, HierarchicalEditsAreNotSupported) {
  for (const char* tag : {"vertexedit", "edgeedit", "faceedit"}) {
    expect_error(
        [&] { obj_text(std::string(kQuadStrip) + "t " + tag + " 2/0/1 0 1 value\n"); },
        Status::parse_error,
        {"shape.obj:12:", std::string("hierarchical edit tag '") + tag + "' is not supported"});
  }
}

// ---------------------------------------------------------------- OFF

TEST_F(IoTest, OffRoundTrip) {
  const MeshData mesh = mixed_polygons();
  const std::string file = path("mesh.off");
  linea::io::write_mesh(file, mesh);
  const MeshData back = linea::io::read_mesh(file);
  expect_same_positions(mesh, back);
  expect_same_faces(mesh, back);
  EXPECT_FALSE(back.boundary.has_value());
}

TEST(IoOff, CommentsColoursAndCountsOnTheHeaderLine) {
  const MeshData mesh = off_text(
      "# leading comment\n"
      "OFF 4 2 0\n"
      "\n"
      "0 0 0\n"
      "1 0 0   # inline comment\n"
      "1 1 0\n"
      "0 1 0\n"
      "3 0 1 2  255 0 0\n"
      "3 0 2 3\n");
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.face_vertices, (std::vector<std::int32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(IoOff, ColouredVariantIsRead) {
  const MeshData mesh =
      off_text("COFF\n3 1 3\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n");
  EXPECT_EQ(mesh.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(mesh.face_count(), 1u);
}

TEST(IoOff, WrongCounts) {
  expect_error([] { off_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n"); }, Status::parse_error,
               {"shape.off:2:", "announces 4 vertices", "ends after 3"});
  expect_error([] { off_text("OFF\n3 2 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n"); }, Status::parse_error,
               {"shape.off:2:", "announces 2 faces", "ends after 1"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n3 0 2 1\n"); },
               Status::parse_error,
               {"shape.off:7:", "unexpected data after the 1 face announced on line 2"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n4 0 1 2\n"); }, Status::parse_error,
               {"shape.off:6:", "announces 4 vertices but lists 3"});
  expect_error([] { off_text("OFF\n3 x 0\n"); }, Status::parse_error,
               {"shape.off:2:", "face count 'x'"});
  expect_error([] { off_text("OFF\n3 1 0 7\n"); }, Status::parse_error, {"shape.off:2:"});
  expect_error([] { off_text("OFF\n-3 1 0\n"); }, Status::parse_error,
               {"shape.off:2:", "out of range"});
}

TEST(IoOff, BadContent) {
  expect_error([] { off_text(""); }, Status::parse_error, {"shape.off:1:", "empty"});
  expect_error([] { off_text("PLY\n"); }, Status::parse_error, {"shape.off:1:", "'PLY'"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 0\n1 1 0\n3 0 1 2\n"); }, Status::parse_error,
               {"shape.off:4:", "3 coordinates"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 nan 0\n1 1 0\n3 0 1 2\n"); },
               Status::parse_error, {"shape.off:4:", "finite"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 3\n"); }, Status::parse_error,
               {"shape.off:6:", "vertex 3", "3 vertices"});
  expect_error([] { off_text("OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n2 0 1\n"); }, Status::parse_error,
               {"shape.off:6:", "at least 3"});
  expect_error([] { off_text("4OFF\n"); }, Status::unsupported, {"shape.off:1:", "'4OFF'"});
  expect_error([] { off_text("OFF BINARY\n"); }, Status::unsupported, {"binary OFF"});
}

// ---------------------------------------------------------------- PLY

TEST_F(IoTest, PlyRoundTrip) {
  const MeshData mesh = mixed_polygons();
  const std::string file = path("mesh.ply");
  linea::io::write_mesh(file, mesh);
  const MeshData back = linea::io::read_mesh(file);
  expect_same_positions(mesh, back);
  expect_same_faces(mesh, back);
}

TEST_F(IoTest, PlyWithLargeFacesRoundTrips) {
  MeshData mesh;
  for (int i = 0; i < 300; ++i) {
    mesh.positions.insert(mesh.positions.end(), {std::cos(i * 0.02), std::sin(i * 0.02), 0.0});
    mesh.face_vertices.push_back(i);
  }
  mesh.face_sizes = {300};
  const std::string file = path("disk.ply");
  linea::io::write_mesh(file, mesh);
  const MeshData back = linea::io::read_mesh(file);
  expect_same_positions(mesh, back);
  expect_same_faces(mesh, back);
}

TEST_F(IoTest, AsciiPlyWithExtraPropertiesAndElements) {
  const std::string file = write_file("extra.ply",
                                      "ply\r\n"
                                      "format ascii 1.0\r\n"
                                      "comment made by hand\r\n"
                                      "element vertex 4\r\n"
                                      "property float nx\r\n"
                                      "property float x\r\n"
                                      "property float y\r\n"
                                      "property float z\r\n"
                                      "property uchar red\r\n"
                                      "element face 2\r\n"
                                      "property uchar flags\r\n"
                                      "property list uchar uint vertex_index\r\n"
                                      "property list uchar float texcoord\r\n"
                                      "element edge 1\r\n"
                                      "property int vertex1\r\n"
                                      "property int vertex2\r\n"
                                      "end_header\r\n"
                                      "0 0 0 0 255\r\n"
                                      "0 1 0 0 255\r\n"
                                      "0 1 1 0 255\r\n"
                                      "0 0 1 0.5 255\r\n"
                                      "7 3 0 1 2 6 0 0 1 0 1 1\r\n"
                                      "7 3 0 2 3 0\r\n"
                                      "0 1\r\n");
  const MeshData mesh = linea::io::read_mesh(file);
  EXPECT_EQ(mesh.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.5}));
  EXPECT_EQ(mesh.face_sizes, (std::vector<std::int32_t>{3, 3}));
  EXPECT_EQ(mesh.face_vertices, (std::vector<std::int32_t>{0, 1, 2, 0, 2, 3}));
}

// Binary PLY bytes: a quad and a triangle over 5 vertices, coordinates of `type`.
class BinaryPly {
 public:
  BinaryPly(bool big_endian, const std::string& coordinate_type)
      : big_endian_(big_endian), double_(coordinate_type == "double") {
    bytes_ = "ply\nformat " +
             std::string(big_endian ? "binary_big_endian" : "binary_little_endian") +
             " 1.0\nelement vertex 5\nproperty " + coordinate_type + " x\nproperty " +
             coordinate_type + " y\nproperty " + coordinate_type +
             " z\nproperty uchar alpha\nelement face 2\nproperty list uchar int "
             "vertex_indices\nend_header\n";
  }
  void vertex(double x, double y, double z) {
    for (double c : {x, y, z}) {
      if (double_) {
        std::uint64_t b;
        std::memcpy(&b, &c, 8);
        put(b, 8);
      } else {
        const auto f = static_cast<float>(c);
        std::uint32_t b;
        std::memcpy(&b, &f, 4);
        put(b, 4);
      }
    }
    put(255, 1);
  }
  void face(std::initializer_list<std::int32_t> indices) {
    put(indices.size(), 1);
    for (std::int32_t i : indices) put(static_cast<std::uint32_t>(i), 4);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void put(std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) {
      const int shift = 8 * (big_endian_ ? size - 1 - i : i);
      bytes_ += static_cast<char>((value >> shift) & 0xff);
    }
  }
  bool big_endian_;
  bool double_;
  std::string bytes_;
};

BinaryPly sample_binary_ply(bool big_endian, const std::string& type) {
  BinaryPly ply(big_endian, type);
  ply.vertex(0.1, 0, 0);
  ply.vertex(1, 0, 0);
  ply.vertex(1, 1, 0);
  ply.vertex(0, 1, 0);
  ply.vertex(0.5, 0.5, 1.0 / 3.0);
  ply.face({0, 1, 2, 3});
  ply.face({3, 2, 4});
  return ply;
}

TEST_F(IoTest, BinaryPlyBothByteOrdersAndTypes) {
  for (bool big_endian : {false, true}) {
    for (const char* type : {"float", "double"}) {
      SCOPED_TRACE(std::string(big_endian ? "big endian " : "little endian ") + type);
      const std::string file =
          write_file("binary.ply", sample_binary_ply(big_endian, type).bytes());
      const MeshData mesh = linea::io::read_ply(file);
      ASSERT_EQ(mesh.vertex_count(), 5u);
      const bool is_double = std::string(type) == "double";
      EXPECT_EQ(mesh.positions[0], is_double ? 0.1 : static_cast<double>(0.1f));
      EXPECT_EQ(mesh.positions[14], is_double ? 1.0 / 3.0 : static_cast<double>(1.0f / 3.0f));
      EXPECT_EQ(mesh.positions[3], 1.0);
      EXPECT_EQ(mesh.face_sizes, (std::vector<std::int32_t>{4, 3}));
      EXPECT_EQ(mesh.face_vertices, (std::vector<std::int32_t>{0, 1, 2, 3, 3, 2, 4}));
    }
  }
}

TEST_F(IoTest, TruncatedBinaryPlyNamesTheElement) {
  const std::string bytes = sample_binary_ply(false, "float").bytes();
  const std::string file = write_file("cut.ply", bytes.substr(0, bytes.size() - 6));
  expect_error([&] { linea::io::read_mesh(file); }, Status::parse_error,
               {file + ": face 1: unexpected end of file", "truncated"});
  const std::size_t header_size = bytes.find("end_header\n") + 11;
  const std::string cut_vertices = write_file("cut2.ply", bytes.substr(0, header_size + 20));
  expect_error([&] { linea::io::read_mesh(cut_vertices); }, Status::parse_error,
               {": vertex 1: unexpected end of file", "5 vertices"});
}

TEST_F(IoTest, BinaryPlyBadValuesNameTheElement) {
  BinaryPly ply(false, "float");
  ply.vertex(0, 0, 0);
  ply.vertex(1, 0, 0);
  ply.vertex(1, std::numeric_limits<double>::quiet_NaN(), 0);
  ply.vertex(0, 1, 0);
  ply.vertex(0, 0, 1);
  ply.face({0, 1, 2});
  ply.face({0, 2, 5});
  const std::string nan_file = write_file("nan.ply", ply.bytes());
  expect_error([&] { linea::io::read_mesh(nan_file); }, Status::parse_error,
               {nan_file + ": vertex 2: coordinate y is not a finite number"});

  BinaryPly range(false, "float");
  for (int i = 0; i < 5; ++i) range.vertex(i, 0, 0);
  range.face({0, 1, 2});
  range.face({0, 2, 5});
  const std::string range_file = write_file("range.ply", range.bytes());
  expect_error([&] { linea::io::read_mesh(range_file); }, Status::parse_error,
               {range_file + ": face 1: face refers to vertex 5 but the file has 5 vertices"});

  BinaryPly small(false, "float");
  for (int i = 0; i < 5; ++i) small.vertex(i, 0, 0);
  small.face({0, 1, 2});
  small.face({0, 2});
  const std::string small_file = write_file("small.ply", small.bytes());
  expect_error([&] { linea::io::read_mesh(small_file); }, Status::parse_error,
               {": face 1: face has 2 vertices"});
}

constexpr const char* kPlyHeader =
    "ply\n"
    "format ascii 1.0\n"
    "element vertex 3\n"
    "property double x\n"
    "property double y\n"
    "property double z\n"
    "element face 1\n"
    "property list uchar int vertex_indices\n";

TEST_F(IoTest, PlyWithoutEndHeader) {
  const std::string data = write_file("noend.ply", std::string(kPlyHeader) + "0 0 0\n1 0 0\n");
  expect_error([&] { linea::io::read_ply(data); }, Status::parse_error,
               {data + ":9:", "end_header"});
  const std::string eof = write_file("eof.ply", kPlyHeader);
  expect_error([&] { linea::io::read_ply(eof); }, Status::parse_error,
               {eof + ":8:", "no 'end_header'"});
}

TEST_F(IoTest, PlyHeaderErrorsNameTheLine) {
  const std::string magic = write_file("magic.ply", "plx\nformat ascii 1.0\n");
  expect_error([&] { linea::io::read_ply(magic); }, Status::parse_error, {magic + ":1:", "'ply'"});
  const std::string no_vertex = write_file("novertex.ply",
                                           "ply\nformat ascii 1.0\nelement face 0\n"
                                           "property list uchar int vertex_indices\nend_header\n");
  expect_error([&] { linea::io::read_ply(no_vertex); }, Status::parse_error,
               {no_vertex + ":5:", "no 'vertex' element"});
  const std::string no_z = write_file("noz.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                      "property float y\nend_header\n");
  expect_error([&] { linea::io::read_ply(no_z); }, Status::parse_error, {no_z + ":3:", "'z'"});
  const std::string bad_type = write_file(
      "type.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float128 x\nend_header\n");
  expect_error([&] { linea::io::read_ply(bad_type); }, Status::parse_error,
               {bad_type + ":4:", "'float128'"});
  const std::string bad_format =
      write_file("format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n");
  expect_error([&] { linea::io::read_ply(bad_format); }, Status::parse_error,
               {bad_format + ":2:", "'binary_middle_endian'"});
  const std::string no_list =
      write_file("nolist.ply",
                 "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                 "property float y\nproperty float z\nelement face 0\nproperty int "
                 "vertex_indices\nend_header\n");
  expect_error([&] { linea::io::read_ply(no_list); }, Status::parse_error,
               {no_list + ":7:", "list of integers"});
}

TEST_F(IoTest, AsciiPlyDataErrorsNameTheLine) {
  const std::string header = kPlyHeader + std::string("end_header\n");  // 9 lines
  const auto expect_data_error = [&](const std::string& data,
                                     std::initializer_list<std::string> fragments) {
    const std::string file = write_file("data.ply", header + data);
    expect_error([&] { linea::io::read_ply(file); }, Status::parse_error, fragments);
  };
  expect_data_error("0 0 0\n1 0 0\n", {":11:", "ends after 2 of the 3 vertices"});
  expect_data_error("0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", {":11:", "not a finite number"});
  expect_data_error("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", {":13:", "vertex 3"});
  expect_data_error("0 0 0\n1 0 0\n0 1 0\n3 0 1\n", {":13:", "too few values"});
  expect_data_error("0 0 0\n1 0 0 5\n0 1 0\n3 0 1 2\n", {":11:", "more than its properties"});
  expect_data_error("0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", {":14:", "unexpected data"});
  expect_data_error("0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", {":11:", "'x'"});
  expect_data_error("0 0 0\n1 0 0\n0 1 0\n2 0 1\n", {":13:", "at least 3"});
}

// ---------------------------------------------------------------- STL

std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

float float_at(const std::string& bytes, std::size_t at) {
  const std::uint32_t b = u32_at(bytes, at);
  float value;
  std::memcpy(&value, &b, 4);
  return value;
}

TEST_F(IoTest, StlIsFanTriangulatedWithUnitNormals) {
  MeshData mesh;  // a triangle, a square and a regular pentagon, all in planes
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0,            // triangle in z = 0
                    0, 0, 2, 0, 1, 2, 0, 1, 3, 0, 0, 3};  // square in x = 0
  for (int i = 0; i < 5; ++i) {
    const double angle = 2.0 * 3.141592653589793 * i / 5.0;
    mesh.positions.insert(mesh.positions.end(), {std::cos(angle), 5.0, std::sin(angle)});
  }
  mesh.face_sizes = {3, 4, 5};
  mesh.face_vertices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const std::string file = path("mesh.stl");
  linea::io::write_mesh(file, mesh);

  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 84u);
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0) << "a binary STL must not look like ASCII STL";
  const std::uint32_t triangles = u32_at(bytes, 80);
  EXPECT_EQ(triangles, 1u + 2u + 3u);  // sum of (n - 2)
  ASSERT_EQ(bytes.size(), 84u + 50u * triangles);

  const float expected_normals[6][3] = {{0, 0, 1},  {1, 0, 0},  {1, 0, 0},
                                        {0, -1, 0}, {0, -1, 0}, {0, -1, 0}};
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const std::size_t record = 84 + 50 * t;
    const float nx = float_at(bytes, record), ny = float_at(bytes, record + 4),
                nz = float_at(bytes, record + 8);
    EXPECT_NEAR(std::sqrt(nx * nx + ny * ny + nz * nz), 1.0f, 1e-6f) << "triangle " << t;
    EXPECT_NEAR(nx, expected_normals[t][0], 1e-6f) << "triangle " << t;
    EXPECT_NEAR(ny, expected_normals[t][1], 1e-6f) << "triangle " << t;
    EXPECT_NEAR(nz, expected_normals[t][2], 1e-6f) << "triangle " << t;
  }
  // The square's fan: (3, 4, 5) then (3, 5, 6).
  const std::size_t second = 84 + 50 * 2;
  const float expected_vertices[3][3] = {{0, 0, 2}, {0, 1, 3}, {0, 0, 3}};
  for (int v = 0; v < 3; ++v) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(float_at(bytes, second + 12 + 12 * v + 4 * c), expected_vertices[v][c]);
    }
  }
}

TEST(IoStl, EmptyMeshHasNoTriangles) {
  std::ostringstream out;
  linea::io::write_stl(out, MeshData{});
  EXPECT_EQ(out.str().size(), 84u);
}

}  // namespace
