// Unit tests of feature insertion into the control mesh: topology, locality, heights, limit cross-section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/mesh/control_mesh.h"
#include "core/subdiv/surface.h"
#include "core/sweep/checks.h"
#include "core/sweep/feature_builder.h"
#include "core/sweep/insertion.h"
#include "core/sweep/pattern.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

// A tent of width 0.6 and height 0.4, drawn anywhere (here in the xz-plane at y = 5).
std::vector<Vec3> tent() { return {{-0.3, 5, 0}, {-0.15, 5, 0.4}, {0.15, 5, 0.4}, {0.3, 5, 0}}; }

FeatureParams rib_along_row(int row, int from, int to, int nx, FeatureClass c = FeatureClass::rib) {
  FeatureParams p;
  p.feature_class = c;
  p.section.points = tent();
  for (int i = from; i <= to; ++i) p.directrix.vertices.push_back(row * (nx + 1) + i);
  return p;
}

std::vector<Vec3> up_normals(std::size_t n) { return std::vector<Vec3>(n, Vec3{0, 0, 1}); }

struct Inserted {
  mesh::TopologyEdit report;
  FeatureEdit feature;
};

Inserted insert(mesh::ControlMesh& mesh, const FeatureParams& params, const std::vector<Vec3>& normals) {
  EXPECT_TRUE(check_feature(params, mesh).empty());
  Inserted result;
  result.feature = build_feature_edit(mesh, params, normals);
  result.report = mesh.replace_region(result.feature.edit);
  return result;
}

// Index after the edit of a vertex that existed before it.
int32_t after(const mesh::TopologyEdit& report, int32_t v) {
  for (const auto& [from, to] : report.moved_vertices)
    if (from == v) return to;
  return v;
}

TEST(SweepInsert, OpenRibOnAPlaneKeepsTopologyAndEverythingOutside) {
  const int nx = 10, ny = 6;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  const mesh::MeshData before = mesh.to_mesh_data();
  const FeatureParams params = rib_along_row(3, 2, 7, nx);
  const Inserted done = insert(mesh, params, up_normals(6));

  // A valid 2-manifold with the same Euler characteristic and one boundary.
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_EQ(s.components, 1u);
  // 6 directrix vertices go, 6 sections of 4 points come.
  EXPECT_EQ(s.vertices, before.vertex_count() - 6 + 24);
  // Every vertex off the directrix keeps its exact position under its mapped index.
  std::set<int32_t> directrix(params.directrix.vertices.begin(), params.directrix.vertices.end());
  for (int32_t v = 0; v < static_cast<int32_t>(before.vertex_count()); ++v) {
    if (directrix.count(v)) continue;
    const auto& p = mesh.position(after(done.report, v));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], before.positions[3 * v + c]) << "vertex " << v;
  }
  // The section copies stand on the plane at the directrix vertices, 0.4 high.
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& ids = done.report.added_vertices;
    EXPECT_DOUBLE_EQ(mesh.position(ids[4 * i + 1])[2], 0.4);
    EXPECT_DOUBLE_EQ(mesh.position(ids[4 * i])[2], 0.0);
    EXPECT_DOUBLE_EQ(mesh.position(ids[4 * i])[1], 3.3);  // S0 on the left of d (+y)
    EXPECT_DOUBLE_EQ(mesh.position(ids[4 * i + 3])[1], 2.7);
  }
  EXPECT_EQ(done.feature.influence_faces, (6u + 1) * 2);  // the strip of quads touching the directrix
}

// Across a regular strip Catmull-Clark converges to the uniform cubic
// B-spline of the section's control points: at the middle of a constant rib
// the limit height is 0.4 * 46/48.
TEST(SweepInsert, ConstantRibLimitCrossSectionIsTheSectionsBSpline) {
  const int nx = 12, ny = 6;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  const Inserted done = insert(mesh, rib_along_row(3, 2, 10, nx), up_normals(9));
  const subdiv::Surface surface(mesh.to_mesh_data(), {});
  // Mf's quads follow the 1-ring faces in the edit; the middle column's row 1..2 quad:
  const std::size_t ring_faces = done.feature.edit.new_faces.size() - (8 * 3 + 2 * 3);
  const std::size_t middle = ring_faces + 4 * 3 + 1;
  const int32_t face = done.report.added_faces[middle];
  const subdiv::LimitSample centre = surface.evaluate_limit(face, 0.5, 0.5);
  EXPECT_NEAR(centre.position[2], 0.4 * 46.0 / 48.0, 1e-9);
  EXPECT_NEAR(centre.position[1], 3.0, 1e-9);  // on the directrix, by symmetry
}

TEST(SweepInsert, GrooveGoesDownAndBumpVanishesAtItsEnds) {
  const int nx = 10, ny = 6;
  mesh::ControlMesh groove_mesh(to_mesh_data(test::flat_grid(nx, ny)));
  const Inserted groove = insert(groove_mesh, rib_along_row(3, 2, 7, nx, FeatureClass::groove), up_normals(6));
  EXPECT_DOUBLE_EQ(groove_mesh.position(groove.report.added_vertices[1])[2], -0.4);

  mesh::ControlMesh bump_mesh(to_mesh_data(test::flat_grid(nx, ny)));
  const mesh::MeshData before = bump_mesh.to_mesh_data();
  const FeatureParams bump = rib_along_row(3, 2, 7, nx, FeatureClass::bump);
  const Inserted done = insert(bump_mesh, bump, up_normals(6));
  // The endpoints stay (not split, not moved); the 4 interior vertices carry sections.
  EXPECT_EQ(done.report.removed_vertices.size(), 4u);
  for (int32_t end : {bump.directrix.vertices.front(), bump.directrix.vertices.back()}) {
    const auto& p = bump_mesh.position(after(done.report, end));
    EXPECT_EQ(p[0], before.positions[3 * end]);
    EXPECT_EQ(p[2], 0.0);
  }
  EXPECT_EQ(bump_mesh.summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
  EXPECT_NO_THROW(mesh::ControlMesh check(bump_mesh.to_mesh_data()));
}

TEST(SweepInsert, ClosedRibAroundATorusHasNoSeam) {
  const int nu = 12, nv = 8;
  mesh::ControlMesh mesh(to_mesh_data(test::torus(nu, nv)));
  FeatureParams p;
  p.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.15}, {0.1, 0, 0.15}, {0.2, 0, 0}};
  std::vector<Vec3> normals;
  for (int i = 0; i < nu; ++i) {  // the outer equator: j = 0, normals point away from the axis
    p.directrix.vertices.push_back(i);
    const auto& q = mesh.position(i);
    normals.push_back(subdiv::normalized({q[0], q[1], 0.0}));
  }
  p.directrix.closed = true;
  const Inserted done = insert(mesh, p, normals);
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.genus, 1);
  EXPECT_EQ(s.boundary_loops, 0u);
  EXPECT_EQ(s.vertices, 96u - 12 + 48);
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  // Every section apex stands 0.15 outside the torus's outer circle of radius 4.
  for (int i = 0; i < nu; ++i) {
    const auto& apex = mesh.position(done.report.added_vertices[4 * i + 1]);
    EXPECT_NEAR(std::hypot(apex[0], apex[1]), 4.0 + 0.15, 0.11);
  }
}

TEST(SweepInsert, CreaseOnTheFeatureBoundary) {
  const int nx = 10, ny = 6;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  FeatureParams p = rib_along_row(3, 2, 7, nx);
  p.crease_sharpness = 3.0;
  insert(mesh, p, up_normals(6));
  std::vector<mesh::CreaseEdge> creases;
  mesh.copy_creases(creases);
  EXPECT_EQ(creases.size(), 2u * 5 + 4);  // both long sides, and the sides of the end caps
  for (const auto& c : creases) EXPECT_EQ(c.sharpness, 3.0);
}

TEST(SweepInsert, SectionWiderThanTheRingIsRefusedAndNothingChanges) {
  const int nx = 10, ny = 6;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  FeatureParams p = rib_along_row(3, 2, 7, nx);
  p.scaling.k = 5.0;  // 3 units wide on a grid of unit spacing
  try {
    build_feature_edit(mesh, p, up_normals(6));
    FAIL() << "a section wider than the 1-ring was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("wider than the directrix's 1-ring"), std::string::npos);
  }
}

TEST(SweepInsert, DirectrixThroughTheBoundaryIsRefused) {
  const int nx = 6, ny = 4;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  FeatureParams p = rib_along_row(2, 0, 3, nx);  // starts on the boundary
  EXPECT_THROW(build_feature_edit(mesh, p, up_normals(4)), Error);
}

// Everything a caller can read from a surface's control mesh, for "nothing changed" checks.
std::string digest(const subdiv::Surface& s) {
  const mesh::MeshData d = s.control_mesh().to_mesh_data();
  std::string out(reinterpret_cast<const char*>(d.positions.data()), d.positions.size() * sizeof(double));
  out.append(reinterpret_cast<const char*>(d.face_vertices.data()), d.face_vertices.size() * sizeof(int32_t));
  for (const auto& c : d.creases) out += std::to_string(c.v0) + "," + std::to_string(c.v1) + "," + std::to_string(c.sharpness) + ";";
  return out;
}

TEST(SweepInsertion, InsertsIntoASurfaceWithLimitNormals) {
  const int nx = 10, ny = 6;
  subdiv::Surface surface(to_mesh_data(test::grid(nx, ny, [](int i, int j) { return 0.05 * i - 0.02 * j * j; })), {});
  surface.refine(2);
  const InsertionResult result = insert_feature(surface, rib_along_row(3, 2, 7, nx));
  ASSERT_TRUE(result.diagnostics.empty()) << to_string(result.diagnostics.front());
  EXPECT_EQ(result.influence_faces, 14u);
  EXPECT_EQ(result.edit.removed_vertices.size(), 6u);
  EXPECT_EQ(result.edit.added_vertices.size(), 24u);
  EXPECT_GE(result.insert_ms, 0.0);
  EXPECT_EQ(surface.refined_level(), 2);  // kept, updated where the feature went (test_refined_topology)
  surface.refine(2);
  EXPECT_EQ(surface.control_mesh().summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
}

TEST(SweepInsertion, RefusedInsertionsReportAndChangeNothing) {
  const int nx = 10, ny = 6;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  const std::string before = digest(surface);
  std::set<DiagnosticCode> produced;

  FeatureParams wide = rib_along_row(3, 2, 7, nx);
  wide.scaling.k = 8.0;  // 4.8 wide: more than the 2-ring (two units each side)
  FeatureParams to_boundary = rib_along_row(3, 0, 4, nx);  // its first vertex is on the boundary
  FeatureParams boss = rib_along_row(3, 2, 7, nx, FeatureClass::boss);
  boss.section.points = {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.2, 0}, {0, 0.2, 0}};
  boss.section.closed = true;
  boss.directrix.curve = {{5, 3, 0}, {5, 3, 1}};
  FeatureParams level = rib_along_row(3, 2, 7, nx);
  level.insertion_level = subdiv::Surface::max_level + 1;
  FeatureParams bad = rib_along_row(3, 2, 7, nx);
  bad.scaling.k = -1.0;
  bad.directrix.vertices.push_back(9999);
  for (const FeatureParams* p : {&wide, &to_boundary, &boss, &level, &bad}) {
    const InsertionResult result = insert_feature(surface, *p);
    EXPECT_FALSE(result.diagnostics.empty());
    for (const auto& d : result.diagnostics) {
      produced.insert(d.code);
      EXPECT_FALSE(d.parameter.empty());
      EXPECT_FALSE(d.message.empty());
    }
    EXPECT_EQ(digest(surface), before);
  }
  EXPECT_TRUE(produced.count(DiagnosticCode::section_wider_than_ring));
  EXPECT_TRUE(produced.count(DiagnosticCode::feature_not_buildable));
  EXPECT_TRUE(produced.count(DiagnosticCode::negative_scale));
  EXPECT_TRUE(produced.count(DiagnosticCode::directrix_vertex_out_of_range));
  EXPECT_TRUE(produced.count(DiagnosticCode::insertion_level_invalid));
}

// A groove across two ribs (the thesis's Fig. 23): its directrix runs over
// the ribs' own section vertices, and every property still holds.
TEST(SweepInsertion, GrooveAcrossTwoRibs) {
  const int nx = 12, ny = 12;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  const auto first = insert_feature(surface, rib_along_row(4, 2, 10, nx));
  ASSERT_TRUE(first.diagnostics.empty());
  const auto second = insert_feature(surface, rib_along_row(8, 2, 10, nx));
  ASSERT_TRUE(second.diagnostics.empty());
  // Column x = 6 crosses both ribs: below, then r, S2, S1, l of each section copy, then above.
  auto section_vertex = [&](const InsertionResult& rib, int column, int row) {
    return rib.edit.added_vertices[static_cast<std::size_t>(4 * column + row)];
  };
  const int x = 6, column = x - 2;  // the ribs' directrices start at x = 2
  FeatureParams groove = rib_along_row(0, 0, 0, nx, FeatureClass::groove);
  groove.directrix.vertices = {2 * (nx + 1) + x, 3 * (nx + 1) + x};
  for (int row = 3; row >= 0; --row) groove.directrix.vertices.push_back(section_vertex(first, column, row));
  for (int j = 5; j <= 7; ++j) groove.directrix.vertices.push_back(j * (nx + 1) + x);
  for (int row = 3; row >= 0; --row) groove.directrix.vertices.push_back(section_vertex(second, column, row));
  for (int j = 9; j <= 10; ++j) groove.directrix.vertices.push_back(j * (nx + 1) + x);
  groove.section.points = {{-0.2, 0, 0}, {-0.1, 0, 0.1}, {0.1, 0, 0.1}, {0.2, 0, 0}};
  const auto crossing = insert_feature(surface, groove);
  ASSERT_TRUE(crossing.diagnostics.empty()) << to_string(crossing.diagnostics.front());
  const mesh::TopologySummary s = surface.control_mesh().summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_NO_THROW(mesh::ControlMesh check(surface.control_mesh().to_mesh_data()));
  // The groove dips below each rib's top and below the plane between them.
  double lowest_on_plane = 1.0;
  for (int32_t v : crossing.edit.added_vertices) {
    const auto& p = surface.control_mesh().position(v);
    if (std::fabs(p[1] - 6.0) < 0.5) lowest_on_plane = std::min(lowest_on_plane, p[2]);
  }
  EXPECT_NEAR(lowest_on_plane, -0.1, 1e-9);
  surface.refine(2);
  EXPECT_EQ(surface.refined_level(), 2);
}

TEST(SweepPattern, OneDefinitionAtSeveralSelections) {
  const int nx = 12, ny = 14;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  FeatureParams cavity = rib_along_row(0, 0, 0, nx, FeatureClass::cavity);
  std::vector<DirectrixParams> selections;
  for (int row : {3, 7, 11}) selections.push_back(rib_along_row(row, 3, 8, nx).directrix);
  const PatternResult done = insert_pattern(surface, cavity, selections);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  ASSERT_EQ(done.insertions.size(), 3u);
  for (const auto& member : done.insertions) {
    EXPECT_EQ(member.edit.removed_vertices.size(), 4u);  // the ends of a cavity stay
    EXPECT_DOUBLE_EQ(surface.control_mesh().position(member.edit.added_vertices[1])[2], -0.4);
  }
  EXPECT_EQ(surface.control_mesh().summary(mesh::Scheme::catmull_clark).euler_characteristic, 1);
}

TEST(SweepPattern, OverlappingOrInvalidMembersRefuseTheWholePattern) {
  const int nx = 12, ny = 14;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(nx, ny)), {});
  const std::string before = digest(surface);
  const FeatureParams rib = rib_along_row(0, 0, 0, nx);
  const PatternResult close = insert_pattern(surface, rib, {rib_along_row(3, 2, 6, nx).directrix,
                                                            rib_along_row(5, 2, 6, nx).directrix});
  ASSERT_EQ(close.diagnostics.size(), 2u);  // each member names the other
  EXPECT_EQ(close.diagnostics[0].parameter, "selections[0].directrix");
  EXPECT_NE(close.diagnostics[0].message.find("too close to selection 1"), std::string::npos);
  EXPECT_EQ(close.diagnostics[1].parameter, "selections[1].directrix");
  const PatternResult invalid = insert_pattern(surface, rib, {rib_along_row(3, 2, 6, nx).directrix, {{1, 50}, false, {}}});
  ASSERT_FALSE(invalid.diagnostics.empty());
  EXPECT_EQ(invalid.diagnostics[0].parameter.rfind("selections[1].", 0), 0u);
  EXPECT_TRUE(insert_pattern(surface, rib, {}).insertions.empty());
  EXPECT_EQ(digest(surface), before);
}

// Monotone and mixed heights follow sf by arc length: copy i stands 0.4 * sf(t_i) high.
TEST(SweepInsert, MonotoneAndMixedHeightsFollowArcLength) {
  const int nx = 12, ny = 6;
  mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(nx, ny)));
  FeatureParams monotone = rib_along_row(3, 1, 9, nx);  // 9 vertices, 8 unit edges
  monotone.scaling.behaviour = Behaviour::monotone;
  monotone.scaling.k0 = 0.5;
  monotone.scaling.k1 = 1.5;
  monotone.scaling.scale_width = false;  // height only: the width stays inside the 1-ring
  const Inserted done = insert(mesh, monotone, up_normals(9));
  for (int i = 0; i < 9; ++i) {
    const double sf = 0.5 + 1.0 * i / 8.0;
    EXPECT_NEAR(mesh.position(done.report.added_vertices[4 * i + 1])[2], 0.4 * sf, 1e-14) << i;
    EXPECT_NEAR(mesh.position(done.report.added_vertices[4 * i])[1], 3.3, 1e-14);  // width unscaled
  }

  mesh::ControlMesh mixed_mesh(to_mesh_data(test::flat_grid(nx, ny)));
  FeatureParams mixed = rib_along_row(3, 1, 9, nx);
  mixed.scaling.behaviour = Behaviour::mixed;
  mixed.scaling.portions = {{0, PortionLaw::monotone, 0.5, 1.0}, {4, PortionLaw::monotone, 1.0, 0.5}};
  const Inserted peak = insert(mixed_mesh, mixed, up_normals(9));
  for (int i = 0; i < 9; ++i) {
    const double sf = i <= 4 ? 0.5 + 0.5 * i / 4.0 : 1.0 - 0.5 * (i - 4) / 4.0;
    EXPECT_NEAR(mixed_mesh.position(peak.report.added_vertices[4 * i + 1])[2], 0.4 * sf, 1e-14) << i;
  }
}

// Creases outside the influence area survive; one on a ring edge follows its side.
TEST(SweepInsert, CreasesOutsideTheAreaSurvive) {
  const int nx = 10, ny = 6;
  mesh::MeshData data = to_mesh_data(test::flat_grid(nx, ny));
  const int32_t far_a = 0 * (nx + 1) + 1, far_b = 0 * (nx + 1) + 2;       // on the boundary, far away
  const int32_t ring_a = 3 * (nx + 1) + 4, ring_b = 4 * (nx + 1) + 4;     // leaves the directrix upwards
  data.creases = {{far_a, far_b, 2.0}, {ring_a, ring_b, 1.5}};
  mesh::ControlMesh mesh(data);
  const Inserted done = insert(mesh, rib_along_row(3, 2, 7, nx), up_normals(6));
  EXPECT_EQ(mesh.edge_sharpness(after(done.report, far_a), after(done.report, far_b)), 2.0);
  // Vertex (4, 3) was split: the crease now starts at its left section end (row 0 of column 2).
  const int32_t left_end = done.report.added_vertices[4 * 2];
  EXPECT_EQ(mesh.edge_sharpness(left_end, after(done.report, ring_b)), 1.5);
}

}  // namespace
}  // namespace linea::sweep
