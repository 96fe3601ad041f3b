// Unit tests of boss and pocket: a closed section on the surface swept along a curve in space.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/sweep/insertion.h"
#include "core/sweep/region_sweep.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

constexpr int nx = 10, ny = 10;
int32_t at(int i, int j) { return j * (nx + 1) + i; }

// The square outline (3, 3)-(6, 3)-(6, 6)-(3, 6) on the flat grid: 12 loop
// vertices round 9 faces and 4 interior vertices.
FeatureParams square_boss(FeatureClass c = FeatureClass::boss, double height = 0.5) {
  FeatureParams p;
  p.feature_class = c;
  p.section.points = {{3, 3, 0}, {6, 3, 0}, {6, 6, 0}, {3, 6, 0}};
  p.section.closed = true;
  p.directrix.curve = {{4.5, 4.5, 0}, {4.5, 4.5, height}};
  return p;
}

int32_t after(const mesh::TopologyEdit& edit, int32_t v) {
  for (const auto& [from, to] : edit.moved_vertices)
    if (from == v) return to;
  return v;
}

std::string digest(const subdiv::Surface& s) {
  const mesh::MeshData d = s.control_mesh().to_mesh_data();
  std::string out(reinterpret_cast<const char*>(d.positions.data()), d.positions.size() * sizeof(double));
  out.append(reinterpret_cast<const char*>(d.face_vertices.data()), d.face_vertices.size() * sizeof(int32_t));
  return out;
}

TEST(SweepBossPocket, SectionRegionIsTheInsideOfTheSnappedLoop) {
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  const SectionRegion region = section_region(mesh, square_boss().section);
  EXPECT_EQ(region.loop.size(), 12u);
  EXPECT_EQ(region.faces.size(), 9u);
  EXPECT_EQ(region.interior, (std::vector<int32_t>{at(4, 4), at(5, 4), at(4, 5), at(5, 5)}));
  // Ordered so that the region's faces hold loop[k] -> loop[k+1].
  for (std::size_t k = 0; k < region.loop.size(); ++k) {
    const int32_t f = mesh.face_of_directed_edge(region.loop[k], region.loop[(k + 1) % region.loop.size()]);
    EXPECT_TRUE(std::binary_search(region.faces.begin(), region.faces.end(), f)) << k;
  }
  // Drawn the other way round, the same region.
  SectionParams reversed = square_boss().section;
  std::reverse(reversed.points.begin(), reversed.points.end());
  EXPECT_EQ(section_region(mesh, reversed).faces, region.faces);
}

TEST(SweepBossPocket, BossRaisesTheRegionAndKeepsEverythingElse) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const InsertionResult done = insert_feature(surface, square_boss());
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  const mesh::ControlMesh& mesh = surface.control_mesh();
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_EQ(done.influence_faces, 9u);
  EXPECT_EQ(done.section_loop.size(), 12u);
  EXPECT_TRUE(done.directrix.empty());
  // The 4 interior vertices go; the top loop (12) and the moved interior (4) come;
  // 9 faces are replaced by 9 on top and 12 wall quads.
  EXPECT_EQ(done.edit.removed_vertices.size(), 4u);
  EXPECT_EQ(done.edit.added_vertices.size(), 16u);
  EXPECT_EQ(s.vertices, before.vertex_count() + 12);
  EXPECT_EQ(s.faces, before.face_count() + 12);
  // Every vertex outside the region, the loop included, is bit-identical under its mapped index.
  const std::set<int32_t> interior{at(4, 4), at(5, 4), at(4, 5), at(5, 5)};
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (interior.count(v)) continue;
    const auto& p = mesh.position(after(done.edit, v));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], before.positions[3 * v + c]) << v;
  }
  // The top stands 0.5 high, the outline and the interior moved straight up.
  for (int32_t v : done.edit.added_vertices) {
    const auto& p = mesh.position(v);
    EXPECT_EQ(p[2], 0.5);
    EXPECT_GE(p[0], 3.0);
    EXPECT_LE(p[0], 6.0);
  }
  // On the limit surface the middle of the top is flat at 0.5: all its control points are.
  surface.refine(3);
  std::vector<double> limit(3 * surface.level_vertex_count(3));
  surface.limit_points(3, limit.data(), nullptr);
  double highest = -1.0;
  for (std::size_t v = 0; v < limit.size() / 3; ++v) highest = std::max(highest, limit[3 * v + 2]);
  EXPECT_NEAR(highest, 0.5, 1e-12);
  for (std::size_t v = 0; v < limit.size() / 3; ++v) EXPECT_GE(limit[3 * v + 2], -1e-12);  // a boss never dips
}

TEST(SweepBossPocket, PocketGoesInWhicheverWayItsCurveIsDrawn) {
  subdiv::Surface up(to_mesh_data(test::flat_grid(nx, ny)), {});
  subdiv::Surface down(to_mesh_data(test::flat_grid(nx, ny)), {});
  const InsertionResult a = insert_feature(up, square_boss(FeatureClass::pocket, 0.5));
  const InsertionResult b = insert_feature(down, square_boss(FeatureClass::pocket, -0.5));
  ASSERT_TRUE(a.diagnostics.empty() && b.diagnostics.empty());
  EXPECT_EQ(digest(up), digest(down));
  for (int32_t v : a.edit.added_vertices) EXPECT_EQ(up.control_mesh().position(v)[2], -0.5);
  EXPECT_EQ(up.control_mesh().summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
  // And a boss drawn downwards still rises.
  subdiv::Surface boss(to_mesh_data(test::flat_grid(nx, ny)), {});
  const InsertionResult c = insert_feature(boss, square_boss(FeatureClass::boss, -0.5));
  ASSERT_TRUE(c.diagnostics.empty());
  for (int32_t v : c.edit.added_vertices) EXPECT_EQ(boss.control_mesh().position(v)[2], 0.5);
}

// A tapered, leaning boss: three curve points, the outline shrinking to half by
// arc length (sf 1 -> 0.5), each copy scaled about the outline's centroid.
TEST(SweepBossPocket, TaperedBossFollowsTheCurveAndTheScale) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  FeatureParams taper = square_boss();
  taper.directrix.curve = {{4.5, 4.5, 0}, {4.5, 4.5, 0.5}, {4.5, 4.5, 1.0}};
  taper.scaling.behaviour = Behaviour::monotone;
  taper.scaling.k0 = 1.0;
  taper.scaling.k1 = 0.5;
  taper.scaling.scale_height = false;
  taper.crease_sharpness = 2.0;
  const InsertionResult done = insert_feature(surface, taper);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  const mesh::ControlMesh& mesh = surface.control_mesh();
  ASSERT_EQ(done.edit.added_vertices.size(), 12u * 2 + 4);
  for (std::size_t k = 0; k < 12; ++k) {
    const auto& middle = mesh.position(done.edit.added_vertices[k]);
    const auto& top = mesh.position(done.edit.added_vertices[12 + k]);
    const auto& base = mesh.position(after(done.edit, done.section_loop[k]));
    EXPECT_EQ(middle[2], 0.5);
    EXPECT_EQ(top[2], 1.0);
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(middle[c] - 4.5, 0.75 * (base[c] - 4.5), 1e-12);
      EXPECT_NEAR(top[c] - 4.5, 0.5 * (base[c] - 4.5), 1e-12);
    }
  }
  // The outline is creased where the walls meet the surface and the top.
  std::vector<mesh::CreaseEdge> creases;
  mesh.copy_creases(creases);
  EXPECT_EQ(creases.size(), 24u);
  for (const auto& c : creases) EXPECT_EQ(c.sharpness, 2.0);
  EXPECT_EQ(mesh.summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
}

// On a closed surface: the smaller side of the loop is the region, the
// surface stays closed and keeps its genus.
TEST(SweepBossPocket, BossOnATorusKeepsItClosed) {
  subdiv::Surface surface(to_mesh_data(test::torus(12, 8)), {});
  const mesh::ControlMesh& before = surface.control_mesh();
  // The outline round the 2 x 2 faces between vertices (0..2) x (rings 0..2), on the outer side.
  FeatureParams p;
  p.feature_class = FeatureClass::boss;
  for (int32_t v : {0, 1, 2, 14, 26, 25, 24, 12}) p.section.points.push_back(before.position(v));
  p.section.closed = true;
  const Vec3 centre = before.position(13);  // a copy: the mesh changes below
  p.directrix.curve = {centre, {centre[0] * 1.1, centre[1] * 1.1, centre[2] * 1.1}};
  const InsertionResult done = insert_feature(surface, p);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.influence_faces, 4u);
  const mesh::TopologySummary s = surface.control_mesh().summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.boundary_loops, 0u);
  EXPECT_EQ(s.genus, 1);
  EXPECT_NO_THROW(mesh::ControlMesh check(surface.control_mesh().to_mesh_data()));
  // The interior vertex moved outwards, away from the torus's axis.
  const auto& top = surface.control_mesh().position(done.edit.added_vertices.back());
  EXPECT_GT(std::hypot(top[0], top[1]), std::hypot(centre[0], centre[1]) + 0.1);
}

// A pocket in the side of a vase of revolution (its bottom pole an
// extraordinary vertex): the outline round 2 x 2 faces of rings 4..6 is not
// planar, the floor sinks towards the axis, the pole is untouched.
TEST(SweepBossPocket, PocketInTheSideOfAVase) {
  const int segments = 12;
  subdiv::Surface surface(to_mesh_data(test::vase_of_revolution(8, segments)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + s; };
  FeatureParams p;
  p.feature_class = FeatureClass::pocket;
  for (auto [r, s] : {std::pair{4, 0}, {4, 1}, {4, 2}, {5, 2}, {6, 2}, {6, 1}, {6, 0}, {5, 0}}) {
    const int32_t v = ring(r, s);
    p.section.points.push_back({before.positions[3 * v], before.positions[3 * v + 1], before.positions[3 * v + 2]});
  }
  p.section.closed = true;
  const int32_t middle = ring(5, 1);
  const Vec3 centre{before.positions[3 * middle], before.positions[3 * middle + 1], before.positions[3 * middle + 2]};
  p.directrix.curve = {centre, {centre[0] * 1.2, centre[1] * 1.2, centre[2]}};  // drawn outwards
  const InsertionResult done = insert_feature(surface, p);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  const mesh::ControlMesh& mesh = surface.control_mesh();
  EXPECT_EQ(done.influence_faces, 4u);
  EXPECT_EQ(done.edit.removed_vertices, (std::vector<int32_t>{middle}));
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);  // a disc, as before
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  EXPECT_EQ(mesh.valence(0), static_cast<std::size_t>(segments));
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (v == middle) continue;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.position(after(done.edit, v))[c], before.positions[3 * v + c]) << v;
  }
  // The floor's middle vertex went in, towards the axis, not out.
  const auto& floor = mesh.position(done.edit.added_vertices.back());
  EXPECT_LT(std::hypot(floor[0], floor[1]), std::hypot(centre[0], centre[1]) - 0.1);
  surface.refine(2);
  EXPECT_EQ(surface.refined_level(), 2);
}

TEST(SweepBossPocket, RefusalsNameTheParameterAndChangeNothing) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  const std::string before = digest(surface);
  FeatureParams off_surface = square_boss();
  for (auto& q : off_surface.section.points) q[2] = 2.0;  // floating above the grid
  FeatureParams on_boundary = square_boss();
  on_boundary.section.points = {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}};
  FeatureParams level = square_boss();
  level.directrix.curve = {{4.5, 4.5, 0}, {5.5, 4.5, 0}};  // along the surface: never leaves it
  FeatureParams collapse = square_boss();
  collapse.scaling.behaviour = Behaviour::monotone;
  collapse.scaling.k0 = 1.0;
  collapse.scaling.k1 = 0.0;
  const std::vector<std::pair<const FeatureParams*, std::string>> cases = {
      {&off_surface, "section"}, {&on_boundary, "section"}, {&level, "directrix.curve"}, {&collapse, "scaling"}};
  for (const auto& [params, parameter] : cases) {
    const InsertionResult result = insert_feature(surface, *params);
    ASSERT_EQ(result.diagnostics.size(), 1u) << parameter;
    EXPECT_EQ(result.diagnostics[0].code, DiagnosticCode::feature_not_buildable);
    EXPECT_EQ(result.diagnostics[0].parameter, parameter);
    EXPECT_FALSE(result.diagnostics[0].message.empty());
    EXPECT_EQ(digest(surface), before);
  }
}

}  // namespace
}  // namespace linea::sweep
