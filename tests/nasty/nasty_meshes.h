// Hostile control meshes made in code: poles, non-manifold spots, holes, creases, degenerate faces, a Möbius strip.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <linea/linea.h>

#include "support/test_meshes.h"

namespace linea::nasty {

using test::TestMesh;

// What a nasty mesh must give: loaded (then it must survive refinement and
// feature insertion) or refused with this status and a message naming this.
struct NastyMesh {
  std::string name;
  TestMesh mesh;
  std::vector<std::pair<int32_t, int32_t>> creases;  // edges made infinitely sharp
  std::vector<int32_t> corners;                       // vertices made infinitely sharp
  linea_status expected = LINEA_OK;
  std::string message;                                // part of the refusal's message
};

// A disk of `valence` quads around vertex 0: an extraordinary vertex of high valence.
inline TestMesh quad_pole(int valence) {
  TestMesh m;
  m.add_vertex(0, 0, 0.3);
  for (int k = 0; k < 2 * valence; ++k) {
    const double a = M_PI * k / valence, r = k % 2 ? 1.0 : 0.6;
    m.add_vertex(r * std::cos(a), r * std::sin(a), 0.0);
  }
  for (int k = 0; k < valence; ++k)
    m.add_face({0, 1 + 2 * k, 1 + (2 * k + 1) % (2 * valence), 1 + (2 * k + 2) % (2 * valence)});
  return m;
}

// A closed double cone of triangles: two poles of valence `valence`.
inline TestMesh triangle_bipyramid(int valence) {
  TestMesh m;
  m.add_vertex(0, 0, 1);
  m.add_vertex(0, 0, -1);
  for (int k = 0; k < valence; ++k)
    m.add_vertex(std::cos(2 * M_PI * k / valence), std::sin(2 * M_PI * k / valence), 0);
  for (int k = 0; k < valence; ++k) {
    const int a = 2 + k, b = 2 + (k + 1) % valence;
    m.add_face({0, a, b});
    m.add_face({1, b, a});
  }
  return m;
}

// A flat grid with some faces left out (holes), by index.
inline TestMesh grid_with_holes(int nx, int ny, const std::vector<int>& missing) {
  const TestMesh full = test::flat_grid(nx, ny);
  TestMesh m;
  m.positions = full.positions;
  size_t offset = 0;
  for (size_t f = 0; f < full.face_sizes.size(); ++f) {
    bool skip = false;
    for (int hole : missing) skip |= hole == static_cast<int>(f);
    if (!skip) {
      m.face_sizes.push_back(full.face_sizes[f]);
      m.face_vertices.insert(m.face_vertices.end(), full.face_vertices.begin() + offset,
                             full.face_vertices.begin() + offset + full.face_sizes[f]);
    }
    offset += full.face_sizes[f];
  }
  return m;
}

// A strip of quads closed with a half twist: not orientable.
inline TestMesh moebius_strip(int n) {
  TestMesh m;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    for (double s : {-0.3, 0.3}) {
      const double r = 2 + s * std::cos(t / 2);
      m.add_vertex(r * std::cos(t), r * std::sin(t), s * std::sin(t / 2));
    }
  }
  for (int k = 0; k + 1 < n; ++k) m.add_face({2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1});
  m.add_face({2 * (n - 1), 1, 0, 2 * (n - 1) + 1});  // the twist: inner meets outer
  return m;
}

inline std::vector<NastyMesh> nasty_meshes() {
  std::vector<NastyMesh> all;
  all.push_back({"quad pole of valence 12", quad_pole(12)});
  all.push_back({"quad pole of valence 3", quad_pole(3)});
  all.push_back({"triangle poles of valence 16", triangle_bipyramid(16)});
  all.push_back({"grid with holes", grid_with_holes(8, 6, {11, 12, 19, 36})});
  all.push_back({"grid with holes touching at a vertex", grid_with_holes(5, 5, {0, 6}), {}, {},
                 LINEA_ERROR_INVALID_MESH, "vertex 7 is non-manifold"});
  {
    NastyMesh creased{"cube with creases and corners", test::cube()};
    creased.creases = {{0, 2}, {2, 3}, {3, 1}, {1, 0}, {4, 5}};
    creased.corners = {6, 7};
    all.push_back(creased);
  }
  {
    NastyMesh creased{"creased grid", test::grid(8, 6, [](int i, int j) { return 0.05 * i * j; })};
    for (int i = 0; i < 8; ++i) creased.creases.push_back({3 * 9 + i, 3 * 9 + i + 1});
    creased.corners = {0, 8, 62};
    all.push_back(creased);
  }
  {
    TestMesh m = test::flat_grid(6, 4);
    m.add_vertex(10, 10, 10);  // isolated vertices are allowed
    m.add_vertex(-3, 0, 1);
    all.push_back({"grid with isolated vertices", m});
  }
  {
    TestMesh m = test::flat_grid(4, 4);
    m.positions[3 * 12 + 0] = m.positions[3 * 13 + 0];  // vertex 12 onto vertex 13: a sliver
    m.positions[3 * 12 + 1] = m.positions[3 * 13 + 1];
    all.push_back({"grid with coincident vertices (zero-area faces)", m});
  }
  all.push_back({"torus", test::torus(8, 5)});
  all.push_back({"mixed polygons", test::mixed_polygons()});
  {
    TestMesh m = test::flat_grid(2, 1);  // two quads sharing edge (1, 4); a third face on it
    m.add_vertex(0.5, 0.5, 1);
    m.add_face({1, 4, 6});
    all.push_back({"non-manifold edge", m, {}, {}, LINEA_ERROR_INVALID_MESH, "non-manifold"});
  }
  {
    TestMesh m;  // two triangles touching at vertex 0 only (a bow tie)
    m.add_vertex(0, 0, 0), m.add_vertex(1, 0, 0), m.add_vertex(1, 1, 0);
    m.add_vertex(-1, 0, 0), m.add_vertex(-1, -1, 0);
    m.add_face({0, 1, 2});
    m.add_face({0, 3, 4});
    all.push_back({"non-manifold vertex", m, {}, {}, LINEA_ERROR_INVALID_MESH, "vertex 0 is non-manifold"});
  }
  {
    TestMesh m = test::flat_grid(2, 2);
    m.face_vertices[2] = m.face_vertices[0];  // face 0 visits a vertex twice
    all.push_back({"face with a repeated vertex", m, {}, {}, LINEA_ERROR_INVALID_MESH, "twice"});
  }
  {
    TestMesh m = test::flat_grid(2, 1);
    m.add_face({0, 1});
    all.push_back({"two-vertex face", m, {}, {}, LINEA_ERROR_INVALID_MESH, "at least 3"});
  }
  {
    TestMesh m = test::flat_grid(2, 2);
    std::swap(m.face_vertices[4], m.face_vertices[6]);  // face 1 turned over
    all.push_back({"flipped face", m, {}, {}, LINEA_ERROR_INVALID_MESH, "inconsistent orientation"});
  }
  all.push_back({"Moebius strip", moebius_strip(12), {}, {}, LINEA_ERROR_INVALID_MESH, "inconsistent orientation"});
  return all;
}

}  // namespace linea::nasty
