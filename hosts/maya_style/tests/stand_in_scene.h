// The stand-in Maya the tests run in: the plug-in loaded, a grid mesh and section curves in the scene, and mesh comparisons.
#pragma once

#include <gtest/gtest.h>
#include <linea/linea.h>

#include <cstring>
#include <string>
#include <vector>

#include "host_shapes.h"
#include "linea_sweep_command.h"
#include "stand_in_maya.h"

namespace maya_style_test {

// A flat nx x ny grid of unit quads at z = 0 (or the height given); vertex
// (column c, row r) has index (nx + 1) r + c.
inline HostMesh grid_mesh(int nx, int ny, double (*height)(int, int) = nullptr) {
  HostMesh mesh;
  for (int r = 0; r <= ny; ++r)
    for (int c = 0; c <= nx; ++c) mesh.points.emplace_back(c, r, height ? height(c, r) : 0.0);
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) {
      const int a = r * (nx + 1) + c;
      mesh.polygons.push_back({a, a + 1, a + nx + 2, a + nx + 1});
    }
  return mesh;
}

inline double gentle_height(int c, int r) { return 0.05 * c * c - 0.03 * r * c + 0.02 * r; }

// A tent 0.6 wide and 0.4 high, as a degree-1 curve.
inline HostCurve tent_curve(double width = 0.6, double height = 0.4) {
  HostCurve curve;
  curve.cvs = {MPoint(-width / 2, 0, 0), MPoint(-width / 4, 0, height), MPoint(width / 4, 0, height),
               MPoint(width / 2, 0, 0)};
  curve.degree = 1;
  return curve;
}

// "pPlane1.e[i]" for each consecutive pair of the vertex path.
inline std::vector<std::string> edge_names(const std::string& mesh, const HostMesh& host,
                                           const std::vector<int>& path) {
  const auto edges = host_mesh_edges(host);
  std::vector<std::string> names;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto [a, b] = edges[e];
      if ((a == path[i] && b == path[i + 1]) || (b == path[i] && a == path[i + 1]))
        names.push_back(mesh + ".e[" + std::to_string(e) + "]");
    }
  }
  EXPECT_EQ(names.size() + 1, path.size()) << "the path's vertices are not joined by edges";
  return names;
}

inline bool same_bits(const MPoint& a, const MPoint& b) {
  return std::memcmp(&a.x, &b.x, sizeof(double)) == 0 && std::memcmp(&a.y, &b.y, sizeof(double)) == 0 &&
         std::memcmp(&a.z, &b.z, sizeof(double)) == 0;
}

// Every position bit-identical, every face loop and crease equal.
inline void expect_identical(const HostMesh& actual, const HostMesh& expected) {
  ASSERT_EQ(actual.points.size(), expected.points.size());
  ASSERT_EQ(actual.polygons.size(), expected.polygons.size());
  for (std::size_t v = 0; v < actual.points.size(); ++v)
    EXPECT_TRUE(same_bits(actual.points[v], expected.points[v])) << "vertex " << v;
  for (std::size_t f = 0; f < actual.polygons.size(); ++f)
    EXPECT_EQ(actual.polygons[f], expected.polygons[f]) << "face " << f;
  EXPECT_EQ(actual.edgeCreases, expected.edgeCreases);
}

// The host mesh as a Linea surface, for computing reference results directly.
inline linea_surface surface_of(const HostMesh& mesh) {
  std::vector<double> positions;
  for (const MPoint& p : mesh.points) positions.insert(positions.end(), {p.x, p.y, p.z});
  std::vector<int32_t> sizes, loops;
  for (const MIntArray& loop : mesh.polygons) {
    sizes.push_back(static_cast<int32_t>(loop.size()));
    loops.insert(loops.end(), loop.begin(), loop.end());
  }
  linea_surface s = nullptr;
  EXPECT_EQ(linea_surface_create(nullptr, positions.data(), mesh.points.size(), sizes.data(), sizes.size(),
                                 loops.data(), loops.size(), &s),
            LINEA_OK)
      << linea_last_error_message();
  return s;
}

// Linea's control mesh read back into a HostMesh.
inline HostMesh mesh_of(linea_surface s) {
  size_t vertices = 0, faces = 0, corners = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 0, &vertices, &faces, &corners), LINEA_OK);
  std::vector<double> positions(3 * vertices);
  std::vector<int32_t> sizes(faces), loops(corners);
  EXPECT_EQ(linea_surface_level_positions(s, 0, positions.data(), vertices), LINEA_OK);
  EXPECT_EQ(linea_surface_level_faces(s, 0, sizes.data(), faces, loops.data(), corners), LINEA_OK);
  HostMesh mesh;
  for (size_t v = 0; v < vertices; ++v) mesh.points.emplace_back(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
  size_t at = 0;
  for (int32_t size : sizes) {
    mesh.polygons.emplace_back(loops.begin() + static_cast<std::ptrdiff_t>(at),
                               loops.begin() + static_cast<std::ptrdiff_t>(at + size));
    at += static_cast<size_t>(size);
  }
  return mesh;
}

// The tent section's CVs as Linea takes them.
inline std::vector<double> section_of(const HostCurve& curve) {
  std::vector<double> points;
  for (const MPoint& p : curve.cvs) points.insert(points.end(), {p.x, p.y, p.z});
  return points;
}

// The plug-in loaded, pPlane1 (a 10 x 6 grid) and curve1 (the tent).
class StandInMayaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(maya.loadPlugin(initializePlugin, uninitializePlugin));
    maya.addMesh("pPlane1", grid_mesh(10, 6));
    maya.addCurve("curve1", tent_curve());
  }
  const HostMesh& plane() const { return *maya.mesh("pPlane1"); }

  // Selects the edges along a vertex path of pPlane1, plus any other items.
  void select_path(const std::vector<int>& path, std::vector<std::string> more = {"curve1"}) {
    std::vector<std::string> names = edge_names("pPlane1", plane(), path);
    names.insert(names.end(), more.begin(), more.end());
    ASSERT_TRUE(maya.select(names)) << (maya.errors().empty() ? "" : maya.errors().back());
  }

  // All displayed errors as one text.
  std::string error_text() const {
    std::string all;
    for (const std::string& e : maya.errors()) all += e + "\n";
    return all;
  }

  StandInMaya maya;
};

// Row 3 of the 10 x 6 grid, columns 2 to 8.
inline const std::vector<int> kRow3 = {35, 36, 37, 38, 39, 40, 41};

}  // namespace maya_style_test
