// Small meshes made in code for the tests: grids, cubes, tori, fans, bad meshes.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace linea::test {

// Flat arrays in the shape the C API takes (3 doubles per vertex).
struct TestMesh {
  std::vector<double> positions;
  std::vector<int32_t> face_sizes;
  std::vector<int32_t> face_vertices;

  std::size_t vertex_count() const { return positions.size() / 3; }
  void add_vertex(double x, double y, double z) {
    positions.insert(positions.end(), {x, y, z});
  }
  void add_face(std::initializer_list<int32_t> loop) {
    face_sizes.push_back(static_cast<int32_t>(loop.size()));
    face_vertices.insert(face_vertices.end(), loop);
  }
};

// A height field z = height(x, y) sampled on (nx+1) x (ny+1) vertices with
// unit spacing; vertex (i, j) has index j * (nx + 1) + i.
template <typename Height>
TestMesh grid(int nx, int ny, Height height) {
  TestMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_vertex(i, j, height(i, j));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int32_t a = j * (nx + 1) + i;
      m.add_face({a, a + 1, a + nx + 2, a + nx + 1});
    }
  }
  return m;
}

inline TestMesh flat_grid(int nx, int ny) {
  return grid(nx, ny, [](int, int) { return 0.0; });
}

// A deterministic bumpy height field with no symmetry.
inline double bumpy_height(int i, int j) {
  return 0.3 * std::sin(1.3 * i + 0.7 * j) + 0.1 * i * j / 7.0 - 0.05 * j;
}

// The unit cube [-1, 1]^3 as 6 outward-oriented quads.
inline TestMesh cube() {
  TestMesh m;
  for (int k = 0; k < 8; ++k) m.add_vertex(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
  m.add_face({0, 2, 3, 1});  // z = -1
  m.add_face({4, 5, 7, 6});  // z = +1
  m.add_face({0, 1, 5, 4});  // y = -1
  m.add_face({2, 6, 7, 3});  // y = +1
  m.add_face({0, 4, 6, 2});  // x = -1
  m.add_face({1, 3, 7, 5});  // x = +1
  return m;
}

// A closed torus of nu x nv quads (major radius R, minor radius r).
inline TestMesh torus(int nu, int nv, double R = 3.0, double r = 1.0) {
  TestMesh m;
  const double pi = std::acos(-1.0);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      m.add_vertex((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                   r * std::sin(v));
    }
  }
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int32_t a = j * nu + i, b = j * nu + (i + 1) % nu;
      const int32_t c = ((j + 1) % nv) * nu + (i + 1) % nu, d = ((j + 1) % nv) * nu + i;
      m.add_face({a, b, c, d});
    }
  }
  return m;
}

// A regular octahedron: 8 triangles, for Loop subdivision.
inline TestMesh octahedron() {
  TestMesh m;
  m.add_vertex(1, 0, 0);
  m.add_vertex(-1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(0, -1, 0);
  m.add_vertex(0, 0, 1);
  m.add_vertex(0, 0, -1);
  m.add_face({0, 2, 4});
  m.add_face({2, 1, 4});
  m.add_face({1, 3, 4});
  m.add_face({3, 0, 4});
  m.add_face({2, 0, 5});
  m.add_face({1, 2, 5});
  m.add_face({3, 1, 5});
  m.add_face({0, 3, 5});
  return m;
}

// A triangle, a quad and a pentagon sharing edges: mixed polygons.
inline TestMesh mixed_polygons() {
  TestMesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(1, 1, 0.2);
  m.add_vertex(0, 1, 0);
  m.add_vertex(2, 0.5, 0.1);
  m.add_vertex(0.5, 2, 0.3);
  m.add_vertex(-0.6, 1.6, 0);
  m.add_vertex(-0.8, 0.5, 0.1);
  m.add_face({0, 1, 2, 3});
  m.add_face({1, 4, 2});
  m.add_face({3, 2, 5, 6, 7});
  return m;
}

// A unit UV sphere: rings x segments, triangle fans at the poles, outward.
inline TestMesh uv_sphere(int rings, int segments) {
  TestMesh m;
  const double pi = std::acos(-1.0);
  m.add_vertex(0, 0, -1);
  for (int r = 1; r < rings; ++r) {
    const double phi = pi * r / rings - pi / 2;
    for (int s = 0; s < segments; ++s) {
      const double t = 2 * pi * s / segments;
      m.add_vertex(std::cos(phi) * std::cos(t), std::cos(phi) * std::sin(t), std::sin(phi));
    }
  }
  m.add_vertex(0, 0, 1);
  const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  const int top = 1 + (rings - 1) * segments;
  for (int s = 0; s < segments; ++s) {
    m.add_face({0, ring(1, s + 1), ring(1, s)});
    m.add_face({top, ring(rings - 1, s), ring(rings - 1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) m.add_face({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)});
  }
  return m;
}

// A vase of revolution about the z axis: a pole at the origin closing the
// bottom with a fan of `segments` triangles (an extraordinary vertex of
// valence `segments`, its neighbours of valence 5), then `rings` rings of
// quads up to an open rim. Ring r (1..rings) lies at z = 0.5 r with radius
// 1 + 0.35 sin(0.9 r); vertex s of ring r has index 1 + (r - 1) segments + s.
// Outward-oriented.
inline TestMesh vase_of_revolution(int rings, int segments) {
  TestMesh m;
  const double pi = std::acos(-1.0);
  m.add_vertex(0, 0, 0);
  for (int r = 1; r <= rings; ++r) {
    const double radius = 1.0 + 0.35 * std::sin(0.9 * r);
    for (int s = 0; s < segments; ++s) {
      const double t = 2 * pi * s / segments;
      m.add_vertex(radius * std::cos(t), radius * std::sin(t), 0.5 * r);
    }
  }
  const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.add_face({0, ring(1, s + 1), ring(1, s)});
    for (int r = 1; r < rings; ++r) m.add_face({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)});
  }
  return m;
}

}  // namespace linea::test
