// Unit tests of sections wider than the directrix 1-ring: the influence area widened ring by ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/insertion.h"
#include "core/sweep/pattern.h"
#include "support/core_meshes.h"
#include "support/limit_cross_section.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;
using namespace test;  // the cross-section measures (support/limit_cross_section.h)

constexpr int nx = 12, ny = 8;  // the plane: row 4 is the directrix, rows 3 and 5 its 1-ring's outer vertices
constexpr int refinement_level = 4;

int32_t grid_vertex(int i, int j) { return j * (nx + 1) + i; }

// A tent `half` each side of the directrix and `height` high.
std::vector<Vec3> tent(double half, double height) {
  return {{-half, 0, 0}, {-half / 2, 0, height}, {half / 2, 0, height}, {half, 0, 0}};
}

// A constant rib along row 4 of the plane, 1.6 times as wide as the 1-ring
// (a unit each side): the section's ends lie between rows 2 and 3 (and 5 and 6).
FeatureParams wide_rib(double half = 1.6) {
  FeatureParams p;
  p.section.points = tent(half, 0.8);
  for (int i = 2; i <= 10; ++i) p.directrix.vertices.push_back(grid_vertex(i, 4));
  return p;
}

subdiv::Surface plane() { return subdiv::Surface(to_mesh_data(test::flat_grid(nx, ny)), {}); }

// A tube of radius 2 round the z axis, `around` quads round and `along` long
// (unit spacing), open at both ends and oriented outward; vertex (s, r) at
// angle 2 pi s / around and z = r has index r * around + s.
constexpr int around = 16, along = 12;
constexpr double radius = 2.0;

mesh::MeshData cylinder() {
  test::TestMesh m;
  const double pi = std::acos(-1.0);
  for (int r = 0; r <= along; ++r)
    for (int s = 0; s < around; ++s)
      m.add_vertex(radius * std::cos(2 * pi * s / around), radius * std::sin(2 * pi * s / around), r);
  for (int r = 0; r < along; ++r)
    for (int s = 0; s < around; ++s)
      m.add_face({r * around + s, r * around + (s + 1) % around, (r + 1) * around + (s + 1) % around,
                  (r + 1) * around + s});
  return to_mesh_data(m);
}

// Half the width of the cylinder's 1-ring: the chord to the next generator.
double cylinder_ring_half_width() { return 2 * radius * std::sin(std::acos(-1.0) / around); }

// A rib along the generator at angle 0, from z = 2 to z = 10.
FeatureParams cylinder_rib(double half) {
  FeatureParams p;
  p.section.points = tent(half, 0.5);
  for (int r = 2; r <= along - 2; ++r) p.directrix.vertices.push_back(r * around);
  return p;
}

InsertionResult inserted(subdiv::Surface& surface, const FeatureParams& params) {
  InsertionResult result = insert_feature(surface, params);
  EXPECT_TRUE(result.diagnostics.empty()) << to_string(result.diagnostics.front());
  return result;
}

// Index after an edit of a vertex that existed before it.
int32_t after_edit(const mesh::TopologyEdit& edit, int32_t v) {
  for (const auto& [from, to] : edit.moved_vertices)
    if (from == v) return to;
  return v;
}

Vec3 newell(const mesh::ControlMesh& mesh, const std::vector<int32_t>& loop) {
  Vec3 n{0, 0, 0};
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec3 &a = mesh.position(loop[k]), &b = mesh.position(loop[(k + 1) % loop.size()]);
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

// The sound-mesh properties every insertion keeps: a valid 2-manifold (each
// directed edge once: consistently oriented), the Euler characteristic, no
// repeated or degenerate face, no NaN; `outward(p)` is the side every face
// must face, as before the insertion.
template <typename Outward>
void expect_sound(const mesh::ControlMesh& mesh, int32_t euler, Outward outward) {
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  EXPECT_EQ(mesh.summary(mesh::Scheme::catmull_clark).euler_characteristic, euler);
  std::set<std::vector<int32_t>> seen;
  for (int32_t f = 0; f < static_cast<int32_t>(mesh.face_count()); ++f) {
    std::vector<int32_t> loop = mesh.face(f);
    for (int32_t v : loop)
      for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(mesh.position(v)[c]));
    const Vec3 n = newell(mesh, loop);
    EXPECT_GT(std::sqrt(subdiv::dot(n, n)), 1e-3) << "face " << f << " is degenerate";
    Vec3 centre{0, 0, 0};
    for (int32_t v : loop) centre = curves::add_scaled(centre, mesh.position(v), 1.0 / loop.size());
    EXPECT_GT(subdiv::dot(n, outward(centre)), 0.0) << "face " << f << " turned over";
    std::sort(loop.begin(), loop.end());
    EXPECT_TRUE(std::adjacent_find(loop.begin(), loop.end()) == loop.end()) << "face " << f << " repeats a vertex";
    EXPECT_TRUE(seen.insert(loop).second) << "face " << f << " is repeated";
  }
}

// The vertices of the faces sharing a vertex with the directrix's 1-ring: the 2-ring.
std::set<int32_t> two_ring_vertices(const mesh::ControlMesh& mesh, const std::vector<int32_t>& directrix) {
  std::set<int32_t> one, two;
  for (int32_t v : directrix)
    for (int32_t f : mesh.vertex_faces(v))
      for (int32_t w : mesh.face(f)) one.insert(w);
  for (int32_t w : one)
    for (int32_t f : mesh.vertex_faces(w))
      for (int32_t x : mesh.face(f)) two.insert(x);
  return two;
}

// What moved: the removed vertices off the directrix (1-ring vertices moved
// outward), each with its new position (the edit adds them after the m x n
// feature vertices, in the order of their old indices).
std::map<int32_t, Vec3> moved_ring_vertices(const subdiv::Surface& surface, const InsertionResult& done,
                                            std::size_t feature_vertices) {
  std::map<int32_t, Vec3> out;
  const std::set<int32_t> directrix(done.directrix.begin(), done.directrix.end());
  std::size_t k = feature_vertices;
  for (int32_t v : done.edit.removed_vertices) {
    if (directrix.count(v)) continue;
    out.emplace(v, surface.control_mesh().position(done.edit.added_vertices.at(k++)));
  }
  EXPECT_EQ(k, done.edit.added_vertices.size());
  return out;
}

// The limit cross-section of the surface at refinement_level (support/limit_cross_section.h).
std::vector<Point2> cross_section(subdiv::Surface surface, const CuttingPlane& plane) {
  return test::cross_section(limit_mesh(surface, refinement_level), plane);
}

// The limit cross-section is the B-spline of the control polygon in the plane, in height and width.
void expect_the_sections_bspline(const subdiv::Surface& surface, const CuttingPlane& plane, double section_size,
                                 const std::vector<Point2>& base = {}) {
  const std::vector<Point2> limit = cross_section(surface, plane);
  const std::vector<Point2> expected = uniform_cubic_bspline(control_polygon(surface.control_mesh(), plane));
  ASSERT_GT(limit.size(), 20u);
  ASSERT_GT(expected.size(), 20u);
  const Measure got = measure(limit, base), want = measure(expected, base);
  EXPECT_GT(got.height, 0.1 * section_size);
  EXPECT_NEAR(got.height, want.height, 0.02 * section_size);
  EXPECT_NEAR(got.width, want.width, 0.02 * section_size);
}

// ---

TEST(SweepWideSection, ARibWiderThanThe1RingOfAPlaneGoesIntoIts2Ring) {
  subdiv::Surface surface = plane();
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const FeatureParams rib = wide_rib();
  const std::set<int32_t> two_ring = two_ring_vertices(surface.control_mesh(), rib.directrix.vertices);
  const InsertionResult done = inserted(surface, rib);
  EXPECT_EQ(done.influence_rings, 2);
  EXPECT_EQ(done.insertion_level, 0);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  expect_sound(mesh, 1, [](const Vec3&) { return Vec3{0, 0, 1}; });

  // The 9 directrix vertices and the 2 x 9 next to them in rows 3 and 5 go;
  // the 9 sections of 4 points and the 18 moved vertices come.
  const std::map<int32_t, Vec3> moved = moved_ring_vertices(surface, done, 4 * 9);
  ASSERT_EQ(moved.size(), 18u);
  EXPECT_EQ(mesh.vertex_count(), before.vertex_count() - 9 - 18 + 36 + 18);
  // The influence area: the 1-ring's 2 x 10 faces and the 2 x 10 faces beyond them.
  EXPECT_EQ(done.influence_faces, 40u);
  EXPECT_EQ(done.edit.removed_faces.size(), 40u);
  for (const auto& [v, p] : moved) {
    const int i = v % (nx + 1), j = v / (nx + 1);
    ASSERT_TRUE(j == 3 || j == 5) << v;
    ASSERT_TRUE(i >= 2 && i <= 10) << v;
    // Out across the directrix, half way from the section's end (1.6 off the
    // directrix) to row 2 or 6 (2 off it), on the plane: the surface before.
    EXPECT_EQ(p[2], 0.0);
    EXPECT_EQ(p[0], static_cast<double>(i));
    EXPECT_NEAR(std::fabs(p[1] - 4.0), 1.8, 1e-12);
  }
  // The section ends stay on the plane, 1.6 off the directrix.
  for (std::size_t c = 0; c < 9; ++c) {
    for (std::size_t r : {std::size_t{0}, std::size_t{3}}) {
      const Vec3& end = mesh.position(done.edit.added_vertices[4 * c + r]);
      EXPECT_EQ(end[2], 0.0);
      EXPECT_NEAR(std::fabs(end[1] - 4.0), 1.6, 1e-12);
    }
  }
  // Every other vertex keeps its bits and its mapped index; those outside the 2-ring all do.
  const std::set<int32_t> directrix(rib.directrix.vertices.begin(), rib.directrix.vertices.end());
  std::size_t outside = 0;
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (directrix.count(v) || moved.count(v)) {
      EXPECT_TRUE(two_ring.count(v)) << v;
      continue;
    }
    if (!two_ring.count(v)) ++outside;
    const Vec3& p = mesh.position(after_edit(done.edit, v));
    EXPECT_EQ(0, std::memcmp(p.data(), &before.positions[3 * static_cast<std::size_t>(v)], sizeof(p))) << v;
  }
  EXPECT_GT(outside, 40u);

  // After refinement the cross-section at mid-directrix is the section's B-spline.
  const CuttingPlane across{{6, 4, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 3.5};
  const std::vector<Point2> control = control_polygon(mesh, across);
  ASSERT_EQ(control.size(), 4u + 6);  // rows 2, 1.8 off and 0 each side, the 4 section points
  expect_the_sections_bspline(surface, across, 3.2);
  // What the tent promises, as for a narrow one: 46/48 of its height.
  EXPECT_NEAR(measure(cross_section(surface, across)).height, 0.8 * 46.0 / 48.0, 0.02 * 0.8);
}

TEST(SweepWideSection, ARibWiderThanThe1RingOfACylinderGoesIntoIts2Ring) {
  subdiv::Surface surface(cylinder(), {});
  const subdiv::Surface plain = surface;
  const double half = 1.6 * cylinder_ring_half_width();
  const FeatureParams rib = cylinder_rib(half);
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const std::set<int32_t> two_ring = two_ring_vertices(surface.control_mesh(), rib.directrix.vertices);
  const InsertionResult done = inserted(surface, rib);
  EXPECT_EQ(done.influence_rings, 2);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  expect_sound(mesh, 0, [](const Vec3& p) { return Vec3{p[0], p[1], 0}; });
  EXPECT_EQ(mesh.summary(mesh::Scheme::catmull_clark).boundary_loops, 2u);

  // The moved vertices lie on the cylinder's faces before: on the chord
  // between their own generator and the next one out, beyond the section's end.
  const std::map<int32_t, Vec3> moved = moved_ring_vertices(surface, done, 4 * 9);
  ASSERT_EQ(moved.size(), 18u);
  const double pi = std::acos(-1.0);
  for (const auto& [v, p] : moved) {
    const int s = v % around, r = v / around;
    ASSERT_TRUE(s == 1 || s == around - 1) << v;
    EXPECT_EQ(p[2], static_cast<double>(r));
    const int out = s == 1 ? 2 : around - 2;
    const Vec3 a = mesh::Point3{radius * std::cos(2 * pi * s / around), radius * std::sin(2 * pi * s / around), p[2]};
    const Vec3 b = mesh::Point3{radius * std::cos(2 * pi * out / around), radius * std::sin(2 * pi * out / around), p[2]};
    const double t = curves::distance(p, a) / curves::distance(b, a);
    EXPECT_NEAR(curves::distance(curves::lerp(a, b, t), p), 0.0, 1e-12) << v;
    EXPECT_GT(t, 0.05);
    EXPECT_LT(t, 0.95);
  }
  std::size_t outside = 0;
  const std::set<int32_t> directrix(rib.directrix.vertices.begin(), rib.directrix.vertices.end());
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (directrix.count(v) || moved.count(v)) continue;
    if (!two_ring.count(v)) ++outside;
    const Vec3& p = mesh.position(after_edit(done.edit, v));
    EXPECT_EQ(0, std::memcmp(p.data(), &before.positions[3 * static_cast<std::size_t>(v)], sizeof(p))) << v;
  }
  EXPECT_GT(outside, 100u);

  // The cross-section in the plane z = 6 against the cylinder's own.
  const CuttingPlane across{{radius, 0, 6}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 2.2};
  expect_the_sections_bspline(surface, across, 2 * half, cross_section(plain, across));
}

TEST(SweepWideSection, CreasesOnTheMovedVerticesEdgesMoveWithThem) {
  mesh::MeshData data = to_mesh_data(test::flat_grid(nx, ny));
  data.creases.push_back({grid_vertex(5, 3), grid_vertex(6, 3), 2.0});  // between two moved vertices
  data.creases.push_back({grid_vertex(5, 3), grid_vertex(5, 2), 3.0});  // out to the 2-ring's outer row
  subdiv::Surface surface(data, {});
  inserted(surface, wide_rib());
  std::vector<mesh::CreaseEdge> creases;
  surface.control_mesh().copy_creases(creases);
  ASSERT_EQ(creases.size(), 2u);
  std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> ends;
  for (const auto& c : creases) {
    const auto &a = surface.control_mesh().position(c.v0), &b = surface.control_mesh().position(c.v1);
    ends.insert({std::min(a, b), std::max(a, b)});
    EXPECT_EQ(c.sharpness, a[1] == b[1] ? 2.0 : 3.0);
  }
  const double moved_row = 4.0 - 1.8;
  EXPECT_EQ(ends.size(), 2u);
  for (const auto& [a, b] : ends) {
    EXPECT_EQ(a[0], 5.0);
    EXPECT_NEAR(b[1] == 2.0 ? a[1] : b[1], moved_row, 1e-12);
  }
}

TEST(SweepWideSection, ASectionReachingTheBoundaryIsRefusedAndNothingChanges) {
  // Row 4 is three units from the boundary rows 0 and 8: rows 1 to 3 would
  // move, and row 0 would have to stay, on the boundary.
  for (double half : {3.0, 3.5}) {
    subdiv::Surface surface = plane();
    const mesh::MeshData before = surface.control_mesh().to_mesh_data();
    const InsertionResult refused = insert_feature(surface, wide_rib(half));
    ASSERT_EQ(refused.diagnostics.size(), 1u);
    EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
    EXPECT_EQ(refused.diagnostics[0].parameter, "section");
    EXPECT_NE(refused.diagnostics[0].message.find("wider than any ring of the directrix holds"), std::string::npos)
        << refused.diagnostics[0].message;
    EXPECT_NE(refused.diagnostics[0].message.find("the surface's boundary"), std::string::npos)
        << refused.diagnostics[0].message;
    const mesh::MeshData after = surface.control_mesh().to_mesh_data();
    EXPECT_EQ(after.positions, before.positions);
    EXPECT_EQ(after.face_sizes, before.face_sizes);
    EXPECT_EQ(after.face_vertices, before.face_vertices);
  }
}

// A plane twice as deep, its directrix along row 7 (seven units from either boundary row).
constexpr int deep_ny = 14, deep_row = 7;

TEST(SweepWideSection, ASectionWiderThanThe2RingGoesAsManyRingsOutAsItNeeds) {
  // A unit each side is the 1-ring; 2.4 needs the 3-ring, 3.5 the 4-ring.
  for (const auto& [half, rings] : {std::pair{2.4, 3}, std::pair{3.5, 4}}) {
    SCOPED_TRACE(half);
    subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, deep_ny)), {});
    const mesh::MeshData before = surface.control_mesh().to_mesh_data();
    FeatureParams rib = wide_rib(half);
    rib.directrix.vertices.clear();
    for (int i = 2; i <= 10; ++i) rib.directrix.vertices.push_back(grid_vertex(i, deep_row));
    const InsertionResult done = inserted(surface, rib);
    EXPECT_EQ(done.influence_rings, rings);
    EXPECT_EQ(done.insertion_level, 0);
    const mesh::ControlMesh& mesh = surface.control_mesh();
    expect_sound(mesh, 1, [](const Vec3&) { return Vec3{0, 0, 1}; });

    // The rows between the directrix and the first row beyond the end with
    // room to spare move, on the plane along their own column, and keep
    // their order outward: evenly between the end and that row.
    const std::map<int32_t, Vec3> moved = moved_ring_vertices(surface, done, 4 * 9);
    const int per_side = rings - 1;
    ASSERT_EQ(moved.size(), static_cast<std::size_t>(2 * 9 * per_side));
    for (const auto& [v, p] : moved) {
      const int i = v % (nx + 1), j = v / (nx + 1), k = std::abs(j - deep_row);  // k-th row out
      ASSERT_TRUE(k >= 1 && k <= per_side) << v;
      ASSERT_TRUE(i >= 2 && i <= 10) << v;
      EXPECT_EQ(p[2], 0.0);
      EXPECT_EQ(p[0], static_cast<double>(i));
      EXPECT_EQ(p[1] > deep_row, j > deep_row) << v;  // still on its own side
      const double kept = rings;  // the row kept, `rings` units off
      EXPECT_NEAR(std::fabs(p[1] - deep_row), half + k * (kept - half) / rings, 1e-12) << v;
      if (k > 1) {  // no fold: beyond the one inside it
        const Vec3& inside = moved.at(grid_vertex(i, j > deep_row ? j - 1 : j + 1));
        EXPECT_GT(std::fabs(p[1] - deep_row), std::fabs(inside[1] - deep_row)) << v;
      }
    }
    // The section ends stay on the plane, `half` off the directrix.
    for (std::size_t c = 0; c < 9; ++c) {
      for (std::size_t r : {std::size_t{0}, std::size_t{3}}) {
        const Vec3& end = mesh.position(done.edit.added_vertices[4 * c + r]);
        EXPECT_EQ(end[2], 0.0);
        EXPECT_NEAR(std::fabs(end[1] - deep_row), half, 1e-12);
      }
    }
    // Every vertex outside the replaced faces keeps its bits and its mapped index.
    const mesh::ControlMesh old(before);
    std::set<int32_t> replaced;
    for (int32_t f : done.edit.removed_faces)
      for (int32_t v : old.face(f)) replaced.insert(v);
    const std::set<int32_t> directrix(rib.directrix.vertices.begin(), rib.directrix.vertices.end());
    std::size_t outside = 0;
    for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
      if (directrix.count(v) || moved.count(v)) {
        EXPECT_TRUE(replaced.count(v)) << v;
        continue;
      }
      if (!replaced.count(v)) ++outside;
      const Vec3& p = mesh.position(after_edit(done.edit, v));
      EXPECT_EQ(0, std::memcmp(p.data(), &before.positions[3 * static_cast<std::size_t>(v)], sizeof(p))) << v;
    }
    EXPECT_GT(outside, 40u);

    // After refinement the cross-section at mid-directrix is the section's B-spline.
    const CuttingPlane across{{6, deep_row, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, half + 2.5};
    expect_the_sections_bspline(surface, across, 2 * half);
  }
}

TEST(SweepWideSection, ARibTwoAndAHalfTimesTheRingOfACylinderGoesIntoItsOuterRings) {
  subdiv::Surface surface(cylinder(), {});
  const subdiv::Surface plain = surface;
  const double half = 2.5 * cylinder_ring_half_width();
  const FeatureParams rib = cylinder_rib(half);
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const InsertionResult done = inserted(surface, rib);
  EXPECT_GT(done.influence_rings, 2);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  expect_sound(mesh, 0, [](const Vec3& p) { return Vec3{p[0], p[1], 0}; });
  EXPECT_EQ(mesh.summary(mesh::Scheme::catmull_clark).boundary_loops, 2u);

  // The moved vertices lie on the cylinder's faces before: on a chord
  // between two neighbouring generators, in the same order round as before.
  const std::map<int32_t, Vec3> moved = moved_ring_vertices(surface, done, 4 * 9);
  ASSERT_GT(moved.size(), 18u);
  const double pi = std::acos(-1.0);
  auto generator = [&](int s, double z) {
    return Vec3{radius * std::cos(2 * pi * s / around), radius * std::sin(2 * pi * s / around), z};
  };
  for (const auto& [v, p] : moved) {
    const int s = v % around, r = v / around;
    const int k = s < around / 2 ? s : around - s;  // generators out from the directrix's
    ASSERT_TRUE(k >= 1 && k < around / 2) << v;
    EXPECT_EQ(p[2], static_cast<double>(r));
    const double angle = std::fabs(std::atan2(p[1], p[0]));
    EXPECT_GT(angle, 2 * pi * k / around) << v;  // outward from where it was
    const int from = static_cast<int>(std::floor(angle / (2 * pi / around)));
    const Vec3 a = generator(s < around / 2 ? from : around - from, p[2]);
    const Vec3 b = generator(s < around / 2 ? from + 1 : around - from - 1, p[2]);
    const double t = curves::distance(p, a) / curves::distance(b, a);
    EXPECT_NEAR(curves::distance(curves::lerp(a, b, t), p), 0.0, 1e-12) << v;
    if (k > 1) {  // no fold: beyond the one inside it
      const auto inside = moved.find(r * around + (s < around / 2 ? s - 1 : (s + 1) % around));
      ASSERT_NE(inside, moved.end()) << v;
      EXPECT_GT(angle, std::fabs(std::atan2(inside->second[1], inside->second[0]))) << v;
    }
  }
  const std::set<int32_t> directrix(rib.directrix.vertices.begin(), rib.directrix.vertices.end());
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (directrix.count(v) || moved.count(v)) continue;
    const Vec3& p = mesh.position(after_edit(done.edit, v));
    EXPECT_EQ(0, std::memcmp(p.data(), &before.positions[3 * static_cast<std::size_t>(v)], sizeof(p))) << v;
  }

  // The cross-section in the plane z = 6, measured round the cylinder (arc
  // length across, rise over the radius up): so wide a rib wraps too far
  // round for heights measured along one direction.
  const CuttingPlane across{{radius, 0, 6}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 3.0};
  auto round_the_cylinder = [](std::vector<Point2> section) {
    for (auto& q : section) {
      const double x = radius + q[1], y = q[0];
      q = {radius * std::atan2(y, x), std::hypot(x, y) - radius};
    }
    std::sort(section.begin(), section.end());
    return section;
  };
  const std::vector<Point2> limit = round_the_cylinder(cross_section(surface, across));
  const std::vector<Point2> expected =
      round_the_cylinder(uniform_cubic_bspline(control_polygon(surface.control_mesh(), across)));
  ASSERT_GT(limit.size(), 20u);
  ASSERT_GT(expected.size(), 20u);
  const Measure got = measure(limit), want = measure(expected);
  EXPECT_GT(got.height, 0.1 * 2 * half);
  EXPECT_NEAR(got.height, want.height, 0.02 * 2 * half);
  EXPECT_NEAR(got.width, want.width, 0.02 * 2 * half);
}

TEST(SweepWideSection, ACoarserLevelStillComesFirst) {
  // At level 1 the section (0.8 each side) passes the 1-ring (half a unit)
  // and fits its 2-ring (a unit), yet level 0's 1-ring holds it: the
  // smaller change wins.
  subdiv::Surface surface = plane();
  surface.refine(1);
  FeatureParams rib = wide_rib(0.8);
  rib.insertion_level = 1;
  rib.directrix.vertices = surface.level_path(1, rib.directrix.vertices, false);
  const InsertionResult done = inserted(surface, rib);
  EXPECT_EQ(done.insertion_level, 0);
  EXPECT_EQ(done.influence_rings, 1);
  // When the path does not run along level 0's edges, level 1's 2-ring takes it.
  subdiv::Surface between = plane();
  between.refine(1);
  const mesh::MeshData level_one = between.level_mesh_data(1);
  FeatureParams off = wide_rib(0.8);
  off.insertion_level = 1;
  off.directrix.vertices.clear();
  for (double x = 2.0; x <= 10.0; x += 0.5)
    for (std::size_t v = 0; v < level_one.vertex_count(); ++v)
      if (level_one.positions[3 * v] == x && level_one.positions[3 * v + 1] == 4.5)
        off.directrix.vertices.push_back(static_cast<int32_t>(v));
  ASSERT_EQ(off.directrix.vertices.size(), 17u);
  const InsertionResult wide = inserted(between, off);
  EXPECT_EQ(wide.insertion_level, 1);
  EXPECT_EQ(wide.influence_rings, 2);
  expect_sound(between.control_mesh(), 1, [](const Vec3&) { return Vec3{0, 0, 1}; });
}

TEST(SweepWideSection, AFeatureModelRegeneratesItBitForBit) {
  // A narrow rib on row 1, then the wide one: editing the first replays the second.
  FeatureParams narrow;
  narrow.section.points = tent(0.3, 0.2);
  for (int i = 2; i <= 10; ++i) narrow.directrix.vertices.push_back(grid_vertex(i, 1));
  FeatureParams wide = wide_rib(1.5);
  wide.directrix.vertices.clear();
  for (int i = 2; i <= 10; ++i) wide.directrix.vertices.push_back(grid_vertex(i, 5));
  subdiv::Surface surface = plane();
  model::FeatureModel features;
  ASSERT_TRUE(features.insert_sweep(surface, narrow).diagnostics.empty());
  const InsertionResult first = features.insert_sweep(surface, wide);
  ASSERT_TRUE(first.diagnostics.empty()) << to_string(first.diagnostics.front());
  EXPECT_EQ(first.influence_rings, 2);

  auto bits = [](const subdiv::Surface& s) { return s.control_mesh().to_mesh_data(); };
  auto expect_identical = [](const mesh::MeshData& a, const mesh::MeshData& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(double)));
    EXPECT_EQ(a.face_sizes, b.face_sizes);
    EXPECT_EQ(a.face_vertices, b.face_vertices);
  };
  auto scratch = [&](const FeatureParams& one, const FeatureParams& two) {
    subdiv::Surface s = plane();
    EXPECT_TRUE(insert_feature(s, one).diagnostics.empty());
    EXPECT_TRUE(insert_feature(s, two).diagnostics.empty());
    return bits(s);
  };
  expect_identical(bits(surface), scratch(narrow, wide));
  const mesh::MeshData inserted_bits = bits(surface);

  FeatureParams taller = narrow;
  taller.section.points = {{-0.3, 0, 0}, {-0.15, 0, 0.25}, {0, 0, 0.3}, {0.15, 0, 0.25}, {0.3, 0, 0}};
  ASSERT_TRUE(features.set_params(surface, 0, taller).empty());
  expect_identical(bits(surface), scratch(taller, wide));
  // An edit of the wide rib itself: still the 2-ring, still the same bits as from scratch.
  FeatureParams wider = wide;
  wider.scaling.k = 1.1;
  ASSERT_TRUE(features.set_params(surface, 1, wider).empty());
  expect_identical(bits(surface), scratch(taller, wider));
  features.undo(surface);
  features.undo(surface);
  expect_identical(bits(surface), inserted_bits);
}

// The wide rib of wide_rib() along row `row` of a plane of nx x 16 quads.
DirectrixParams wide_rib_row(int row) {
  DirectrixParams d;
  for (int i = 2; i <= 10; ++i) d.vertices.push_back(grid_vertex(i, row));
  return d;
}

TEST(SweepWideSection, APatternOfWideRibsEqualsInsertingThemInTurn) {
  const subdiv::Surface before(to_mesh_data(test::flat_grid(nx, 16)), {});
  subdiv::Surface pattern(before);
  const PatternResult done = insert_pattern(pattern, wide_rib(), {wide_rib_row(4), wide_rib_row(11)});
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  ASSERT_EQ(done.insertions.size(), 2u);
  subdiv::Surface in_turn(before);
  for (int row : {4, 11}) {
    FeatureParams member = wide_rib();
    member.directrix = wide_rib_row(row);
    const InsertionResult one = inserted(in_turn, member);
    EXPECT_EQ(one.influence_faces, 40u);  // widened into the 2-ring, as alone
  }
  const mesh::ControlMesh& a = pattern.control_mesh();
  const mesh::ControlMesh& b = in_turn.control_mesh();
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  ASSERT_EQ(a.face_count(), b.face_count());
  for (int32_t v = 0; v < static_cast<int32_t>(a.vertex_count()); ++v)
    EXPECT_EQ(std::memcmp(a.position(v).data(), b.position(v).data(), sizeof(Vec3)), 0) << "vertex " << v;
  for (int32_t f = 0; f < static_cast<int32_t>(a.face_count()); ++f) EXPECT_EQ(a.face(f), b.face(f)) << "face " << f;
  for (const InsertionResult& member : done.insertions) EXPECT_EQ(member.influence_faces, 40u);
}

TEST(SweepWideSection, WideMembersWhose2RingsMeetRefuseThePattern) {
  // Rows 4 and 8: their 1-rings (rows 3 to 5, 7 to 9) stand apart, but each
  // widened ring (rows 2 to 6, 6 to 10) replaces faces the other reads.
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, 16)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const PatternResult close = insert_pattern(surface, wide_rib(), {wide_rib_row(4), wide_rib_row(8)});
  ASSERT_EQ(close.diagnostics.size(), 2u);  // each member names the other
  EXPECT_EQ(close.diagnostics[0].parameter, "selections[0].directrix");
  EXPECT_NE(close.diagnostics[0].message.find("too close to selection 1"), std::string::npos)
      << close.diagnostics[0].message;
  EXPECT_EQ(close.diagnostics[1].parameter, "selections[1].directrix");
  EXPECT_TRUE(close.insertions.empty());
  const mesh::MeshData after = surface.control_mesh().to_mesh_data();
  EXPECT_EQ(after.positions, before.positions);
  EXPECT_EQ(after.face_vertices, before.face_vertices);
}

}  // namespace
}  // namespace linea::sweep
