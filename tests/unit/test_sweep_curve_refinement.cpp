// Unit tests of a directrix curve that no edge path of the insertion level follows: inserted at a finer level.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/subdiv/surface.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/insertion.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

// A rib 0.2 wide (0.1 at its top) and 0.1 high along `curve`.
FeatureParams rib_on_curve(std::vector<Vec3> curve, double tolerance) {
  FeatureParams p;
  p.section.points = {{-0.1, 0, 0}, {-0.05, 0, 0.1}, {0.05, 0, 0.1}, {0.1, 0, 0}};
  p.directrix.snap_curve = std::move(curve);
  p.directrix.snap_tolerance = tolerance;
  return p;
}

// On a 4 x 4 grid of unit quads: half way between rows 1 and 2, through the
// middle of their faces; and the diagonal of faces (1, 1) and (2, 2).
const std::vector<Vec3> half_way = {{0.5, 1.5, 0}, {3.5, 1.5, 0}};
const std::vector<Vec3> diagonal = {{1, 1, 0}, {3, 3, 0}};

// Distance in the grid's plane from p to the segment ab.
double distance_in_plane(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double t = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

std::set<std::array<double, 3>> positions(const mesh::ControlMesh& mesh) {
  std::set<std::array<double, 3>> out;
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v) out.insert(mesh.position(v));
  return out;
}

// Level `level` of the surface `original` was, as a mesh of its own.
mesh::ControlMesh level_of(const subdiv::Surface& original, int32_t level) {
  subdiv::Surface refined(original);
  refined.refine(level);
  return mesh::ControlMesh(refined.level_mesh_data(level));
}

// The vertices of `after` that `level` did not have: the feature's.
std::vector<Vec3> feature_vertices(const mesh::ControlMesh& after, const mesh::ControlMesh& level) {
  const auto old = positions(level);
  std::vector<Vec3> added;
  for (int32_t v = 0; v < static_cast<int32_t>(after.vertex_count()); ++v)
    if (!old.count(after.position(v))) added.push_back(after.position(v));
  return added;
}

// 2-manifold (the mesh rebuilds from its own arrays, which checks it), one
// disc as the 4 x 4 grid was, and every coordinate finite.
void expect_a_sound_disc(const mesh::ControlMesh& mesh) {
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.boundary_loops, 1u);
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v)
    for (double c : mesh.position(v)) ASSERT_TRUE(std::isfinite(c)) << v;
}

struct Snapshot {
  mesh::MeshData data;
  int32_t refined_level;
  explicit Snapshot(const subdiv::Surface& s) : data(s.control_mesh().to_mesh_data()), refined_level(s.refined_level()) {}
  bool operator==(const Snapshot& o) const {
    return data.positions == o.data.positions && data.face_sizes == o.data.face_sizes &&
           data.face_vertices == o.data.face_vertices && refined_level == o.refined_level;
  }
};

TEST(SweepCurveRefinement, ACurveHalfWayBetweenRowsGoesIntoLevelOne) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  surface.refine(2);  // the stylist works at level 2
  const subdiv::Surface original(surface);
  // No edge path of the control mesh comes within 0.2 of the curve.
  EXPECT_THROW(snap_curve_to_edges(surface.control_mesh(), {half_way, false}, 0.2), Error);

  const InsertionResult done = insert_feature(surface, rib_on_curve(half_way, 0.2));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.insertion_level, 1);
  // Level 1's edges run along y = 1.5: its vertices from x = 0.5 to 3.5.
  const mesh::ControlMesh level_one = level_of(original, 1);
  ASSERT_EQ(done.directrix.size(), 7u);
  for (std::size_t i = 0; i < done.directrix.size(); ++i) {
    EXPECT_EQ(level_one.position(done.directrix[i])[0], 0.5 + 0.5 * static_cast<double>(i));
    EXPECT_EQ(level_one.position(done.directrix[i])[1], 1.5);
  }
  // Level 1 with the feature replaced the control mesh, refined back to the working density.
  const mesh::ControlMesh& mesh = surface.control_mesh();
  EXPECT_EQ(done.edit.removed_vertices.size(), 25u);
  EXPECT_EQ(mesh.vertex_count(), level_one.vertex_count() - 7 + 4 * 7);
  EXPECT_EQ(done.edit.added_vertices.size(), mesh.vertex_count());
  EXPECT_EQ(surface.refined_level(), 1);
  expect_a_sound_disc(mesh);
  // The cross-section stands on the curve: its foot 0.1 and its top 0.05 to either side.
  const std::vector<Vec3> added = feature_vertices(mesh, level_one);
  ASSERT_EQ(added.size(), 4u * 7u);
  for (const Vec3& p : added) {
    const bool top = p[2] == 0.1;
    EXPECT_TRUE(top || p[2] == 0.0) << p[2];
    EXPECT_NEAR(std::fabs(p[1] - 1.5), top ? 0.05 : 0.1, 1e-12);
    EXPECT_GE(p[0], 0.5 - 1e-12);
    EXPECT_LE(p[0], 3.5 + 1e-12);
  }
}

TEST(SweepCurveRefinement, ADiagonalAcrossFacesGoesIntoLevelTwo) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const subdiv::Surface original(surface);
  FeatureParams rib = rib_on_curve(diagonal, 0.2);
  rib.insertion_level = 0;
  // A staircase of level-k edges strays h / sqrt(2) from the diagonal: 0.35 at
  // level 1 (h = 0.5), 0.18 at level 2.
  const InsertionResult done = insert_feature(surface, rib);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.insertion_level, 2);
  const mesh::ControlMesh level_two = level_of(original, 2);
  EXPECT_EQ(done.directrix.size(), 17u);  // 16 edges a quarter long, from (1, 1) to (3, 3)
  for (int32_t v : done.directrix) EXPECT_LE(distance_in_plane(level_two.position(v), diagonal[0], diagonal[1]), 0.2);
  expect_a_sound_disc(surface.control_mesh());
  EXPECT_EQ(surface.refined_level(), 0);
  // Every vertex of the section copies lies within the tolerance of the curve
  // offset by its place in the section: the foot at 0.1, the top at 0.05.
  const std::vector<Vec3> added = feature_vertices(surface.control_mesh(), level_two);
  ASSERT_EQ(added.size(), 4u * 17u);
  for (const Vec3& p : added) {
    const bool top = std::fabs(p[2] - 0.1) < 1e-12;
    EXPECT_TRUE(top || p[2] == 0.0) << p[2];
    EXPECT_LE(distance_in_plane(p, diagonal[0], diagonal[1]), 0.2 + (top ? 0.05 : 0.1));
  }
}

TEST(SweepCurveRefinement, AnAskedLevelIsRefinedFurtherAndGivesTheFinerLevelsInsertion) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  surface.refine(3);
  subdiv::Surface direct(surface);
  FeatureParams rib = rib_on_curve(diagonal, 0.2);
  rib.insertion_level = 1;
  const InsertionResult refined = insert_feature(surface, rib);
  ASSERT_TRUE(refined.diagnostics.empty()) << to_string(refined.diagnostics.front());
  EXPECT_EQ(refined.insertion_level, 2);
  EXPECT_EQ(surface.refined_level(), 1);  // back to the density of level 3
  // The same, bit for bit, as the insertion asked for at level 2.
  rib.insertion_level = 2;
  const InsertionResult asked = insert_feature(direct, rib);
  ASSERT_TRUE(asked.diagnostics.empty());
  EXPECT_EQ(asked.directrix, refined.directrix);
  EXPECT_TRUE(Snapshot(surface) == Snapshot(direct));
}

TEST(SweepCurveRefinement, ACurveFarFromTheSurfaceIsRefusedAndChangesNothing) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  surface.refine(1);
  const Snapshot before(surface);
  const InsertionResult refused = insert_feature(surface, rib_on_curve({{0.5, 1.5, 5}, {3.5, 1.5, 5}}, 0.2));
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::feature_not_buildable);
  EXPECT_EQ(refused.diagnostics[0].parameter, "directrix_curve");
  EXPECT_NE(refused.diagnostics[0].message.find("at level 0, nor at any finer level down to level 3"),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_TRUE(Snapshot(surface) == before);
}

TEST(SweepCurveRefinement, TheDepthIsCountedFromTheInsertionLevel) {
  // Within 0.05 of the diagonal only from level 4 on (h / sqrt(2) = 0.044).
  FeatureParams rib = rib_on_curve(diagonal, 0.05);
  rib.scaling.alpha = 0.2;  // narrow enough for level 4's ring
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const Snapshot before(surface);
  rib.insertion_level = 0;
  const InsertionResult refused = insert_feature(surface, rib);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].parameter, "directrix_curve");
  EXPECT_NE(refused.diagnostics[0].message.find("down to level 3 (3 levels finer than the insertion level"),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_TRUE(Snapshot(surface) == before);
  rib.insertion_level = 1;
  const InsertionResult done = insert_feature(surface, rib);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.insertion_level, 4);
  expect_a_sound_disc(surface.control_mesh());
}

TEST(SweepCurveRefinement, NoLevelWithMoreThanTheFaceLimitIsBuilt) {
  // 16900 quads: level 2 has 270400 faces, level 3 would have 1081600.
  subdiv::Surface surface(to_mesh_data(test::flat_grid(130, 130)), {});
  const Snapshot before(surface);
  const std::vector<Vec3> across = {{10, 10, 0}, {12, 12, 0}};  // needs level 3 within 0.1
  const InsertionResult refused = insert_feature(surface, rib_on_curve(across, 0.1));
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].parameter, "directrix_curve");
  EXPECT_NE(refused.diagnostics[0].message.find("down to level 2 (level 3 would have 1081600 faces, more than the " +
                                                std::to_string(max_curve_refinement_faces)),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_TRUE(Snapshot(surface) == before);
}

TEST(SweepCurveRefinement, TheCurvesLevelWinsOverTheSectionsWidth) {
  // The curve snaps first at level 1, whose 2-ring (a unit each side) the
  // 2.4-wide section does not fit; level 0's ring would, but its edges miss the curve.
  FeatureParams wide = rib_on_curve(half_way, 0.2);
  wide.scaling.alpha = 12.0;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const Snapshot before(surface);
  const InsertionResult refused = insert_feature(surface, wide);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_EQ(refused.diagnostics[0].parameter, "section");
  EXPECT_NE(refused.diagnostics[0].message.find("at level 1, the first level whose edges follow the directrix curve"),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_TRUE(Snapshot(surface) == before);
}

TEST(SweepCurveRefinement, AMixedBehaviourIsNotRefined) {
  FeatureParams mixed = rib_on_curve(half_way, 0.2);
  mixed.scaling.behaviour = Behaviour::mixed;
  mixed.scaling.portions = {{0, PortionLaw::constant, 1.0, 1.0}, {3, PortionLaw::constant, 1.0, 1.0}};
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const Snapshot before(surface);
  const InsertionResult refused = insert_feature(surface, mixed);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].parameter, "directrix_curve");
  EXPECT_NE(refused.diagnostics[0].message.find("not tried for a mixed behaviour"), std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_TRUE(Snapshot(surface) == before);
}

TEST(SweepCurveRefinement, AClosedCurveThroughFaceCentresGoesIntoLevelOne) {
  const std::vector<Vec3> loop = {{1.5, 1.5, 0}, {2.5, 1.5, 0}, {2.5, 2.5, 0}, {1.5, 2.5, 0}};
  FeatureParams ring = rib_on_curve(loop, 0.2);
  ring.directrix.closed = true;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const InsertionResult done = insert_feature(surface, ring);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.insertion_level, 1);
  EXPECT_EQ(done.directrix.size(), 8u);  // round the square of level 1's edges
  expect_a_sound_disc(surface.control_mesh());
}

TEST(SweepCurveRefinement, AVertexPathIsNeverRefined) {
  // A vertex path that does not fit stays refused at its own level.
  FeatureParams rib = rib_on_curve({}, 0.0);
  rib.directrix.vertices = {6, 7, 8};
  rib.scaling.alpha = 20.0;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  const InsertionResult refused = insert_feature(surface, rib);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_EQ(refused.diagnostics[0].message.find("directrix curve"), std::string::npos) << refused.diagnostics[0].message;
  EXPECT_EQ(surface.control_mesh().vertex_count(), 25u);
}

}  // namespace
}  // namespace linea::sweep
