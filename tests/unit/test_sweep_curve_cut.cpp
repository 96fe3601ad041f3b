// Unit tests of a directrix curve that follows no edge path, cut into the control mesh and ribbed in one edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "core/subdiv/vec3.h"
#include "core/sweep/curve_cut.h"
#include "core/sweep/curve_snapping.h"
#include "core/sweep/insertion.h"
#include "support/core_meshes.h"

namespace linea::sweep {
namespace {

using test::to_mesh_data;

// A rib 0.2 wide (0.1 at its top) and 0.1 high along `curve`.
FeatureParams rib_on_curve(std::vector<Vec3> curve, double tolerance, bool closed = false) {
  FeatureParams p;
  p.section.points = {{-0.1, 0, 0}, {-0.05, 0, 0.1}, {0.05, 0, 0.1}, {0.1, 0, 0}};
  p.directrix.snap_curve = std::move(curve);
  p.directrix.snap_tolerance = tolerance;
  p.directrix.closed = closed;
  return p;
}

// On an 11 x 5 grid of unit quads, from vertex (1, 1) to vertex (10, 4): it
// crosses the columns x = 2, 3, 5, 6, 8, 9 a third or two thirds up an edge
// and passes the vertices (4, 2) and (7, 3). No staircase of edges comes
// within 0.3 of it.
const std::vector<Vec3> slant = {{1, 1, 0}, {10, 4, 0}};
constexpr int slant_nx = 11, slant_ny = 5;

// An open tube of radius 2 round the z axis: 16 columns, rings at z = 0..6,
// vertex (ring r, column c) at index 16 r + c, faces facing out.
constexpr int tube_columns = 16, tube_rings = 7;
constexpr double tube_radius = 2.0;
constexpr double pi = 3.14159265358979323846;

mesh::MeshData tube() {
  mesh::MeshData m;
  for (int r = 0; r < tube_rings; ++r) {
    for (int c = 0; c < tube_columns; ++c) {
      const double angle = 2 * pi * c / tube_columns;
      m.positions.insert(m.positions.end(), {tube_radius * std::cos(angle), tube_radius * std::sin(angle), double(r)});
    }
  }
  for (int r = 0; r + 1 < tube_rings; ++r) {
    for (int c = 0; c < tube_columns; ++c) {
      const int n = (c + 1) % tube_columns;
      m.face_sizes.push_back(4);
      m.face_vertices.insert(m.face_vertices.end(), {r * tube_columns + c, r * tube_columns + n,
                                                     (r + 1) * tube_columns + n, (r + 1) * tube_columns + c});
    }
  }
  return m;
}

// A helix on the tube from vertex (1, 0) to vertex (3, 6): through the
// column c at height 1 + c / 3, through the vertex (2, 3).
std::vector<Vec3> helix() {
  std::vector<Vec3> points;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0, angle = t * 6 * 2 * pi / tube_columns;
    points.push_back({tube_radius * std::cos(angle), tube_radius * std::sin(angle), 1 + 2 * t});
  }
  return points;
}

double distance_to_curve(const std::vector<Vec3>& curve, bool closed, const Vec3& p) {
  return curves::closest_point({curve, closed}, p).distance;
}

// Positions of a mesh's vertices by index.
std::vector<Vec3> positions(const mesh::ControlMesh& mesh) {
  std::vector<Vec3> out;
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v) out.push_back(mesh.position(v));
  return out;
}

// 2-manifold (the mesh rebuilds from its own arrays, which checks it), the
// Euler characteristic and the number of boundary loops as given, every
// coordinate finite, and no face degenerate: at least 3 distinct vertices and an area.
void expect_sound(const mesh::ControlMesh& mesh, int32_t euler, std::size_t boundary_loops) {
  EXPECT_NO_THROW(mesh::ControlMesh check(mesh.to_mesh_data()));
  const mesh::TopologySummary s = mesh.summary(mesh::Scheme::catmull_clark);
  EXPECT_EQ(s.euler_characteristic, euler);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.boundary_loops, boundary_loops);
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.vertex_count()); ++v)
    for (double c : mesh.position(v)) ASSERT_TRUE(std::isfinite(c)) << v;
  for (int32_t f = 0; f < static_cast<int32_t>(mesh.face_count()); ++f) {
    const auto& loop = mesh.face(f);
    EXPECT_EQ(std::set<int32_t>(loop.begin(), loop.end()).size(), loop.size()) << f;
    Vec3 n{0, 0, 0};
    for (std::size_t k = 0; k < loop.size(); ++k)
      n = curves::add(n, subdiv::cross(mesh.position(loop[k]), mesh.position(loop[(k + 1) % loop.size()])));
    EXPECT_GT(curves::norm(n), 1e-6) << "face " << f << " has no area";
  }
}

// Every vertex the edit keeps has its exact coordinates under its index
// after the edit, and only the given vertices are removed.
void expect_kept_bit_identical(const std::vector<Vec3>& before, const mesh::ControlMesh& after,
                               const mesh::TopologyEdit& edit, const std::set<int32_t>& removed) {
  EXPECT_EQ(std::set<int32_t>(edit.removed_vertices.begin(), edit.removed_vertices.end()), removed);
  const std::unordered_map<int32_t, int32_t> moved(edit.moved_vertices.begin(), edit.moved_vertices.end());
  for (int32_t v = 0; v < static_cast<int32_t>(before.size()); ++v) {
    if (removed.count(v)) continue;
    const auto it = moved.find(v);
    const int32_t now = it == moved.end() ? v : it->second;
    ASSERT_LT(now, static_cast<int32_t>(after.vertex_count()));
    EXPECT_EQ(after.position(now), before[static_cast<std::size_t>(v)]) << v;
  }
}

// The original vertices on a directrix after a cut (the cut's new vertices
// are numbered from vertex_count on).
std::set<int32_t> mesh_vertices_of(const std::vector<int32_t>& directrix, std::size_t vertex_count) {
  std::set<int32_t> out;
  for (int32_t v : directrix)
    if (v < static_cast<int32_t>(vertex_count)) out.insert(v);
  return out;
}

// The largest height of the limit surface, refined 4 levels, where the
// plane through `origin` normal to `along` (horizontal) cuts it within
// `radius`, and how far across from the origin it is.
struct Peak {
  double height = -INFINITY;
  double across = 0.0;
};

Peak limit_peak(subdiv::Surface& surface, const Vec3& origin, const Vec3& along, double radius) {
  constexpr int level = 4;
  surface.refine(level);
  std::vector<double> flat(3 * surface.level_vertex_count(level));
  surface.limit_points(level, flat.data(), nullptr);
  std::vector<int32_t> sizes(surface.level_face_count(level)), loops(surface.level_face_vertex_count(level));
  surface.level_faces(level, sizes.data(), loops.data());
  const Vec3 normal = subdiv::normalized(along);
  const Vec3 across = subdiv::cross({0, 0, 1}, normal);
  auto point = [&](int32_t v) { return Vec3{flat[3 * v], flat[3 * v + 1], flat[3 * v + 2]}; };
  Peak peak;
  std::size_t at = 0;
  for (int32_t size : sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const Vec3 p = point(loops[at + k]), q = point(loops[at + (k + 1) % size]);
      const double dp = subdiv::dot(curves::sub(p, origin), normal), dq = subdiv::dot(curves::sub(q, origin), normal);
      if ((dp > 0) == (dq > 0) || dp == dq) continue;
      const Vec3 x = curves::lerp(p, q, dp / (dp - dq));
      if (curves::distance(x, origin) > radius || x[2] <= peak.height) continue;
      peak = {x[2], subdiv::dot(curves::sub(x, origin), across)};
    }
    at += static_cast<std::size_t>(size);
  }
  return peak;
}

TEST(SweepCurveCut, TheCutPutsAVertexOnEveryCrossedEdgeAndSplitsOnlyTheCrossedFaces) {
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(slant_nx, slant_ny)));
  const auto vertex = [](int i, int j) { return j * (slant_nx + 1) + i; };
  // No edge path follows the curve within 0.2: snapping refuses it.
  EXPECT_THROW(snap_curve_to_edges(mesh, {slant, false}, 0.2), Error);
  const CurveCut cut = cut_along_curve(mesh, {slant, false}, 0.2);
  const auto base = static_cast<int32_t>(mesh.vertex_count());
  ASSERT_EQ(cut.edit.new_vertices.size(), 6u);
  EXPECT_TRUE(cut.edit.remove_vertices.empty());
  const std::vector<int32_t> expected = {vertex(1, 1), base, base + 1, vertex(4, 2), base + 2,
                                         base + 3,     vertex(7, 3), base + 4, base + 5, vertex(10, 4)};
  EXPECT_EQ(cut.path, expected);
  EXPECT_FALSE(cut.closed);
  // The new vertices lie on the curve and on the control mesh's edges x = 2, 3, 5, 6, 8, 9.
  const double columns[] = {2, 3, 5, 6, 8, 9};
  for (std::size_t t = 0; t < cut.edit.new_vertices.size(); ++t) {
    const Vec3& p = cut.edit.new_vertices[t];
    EXPECT_LE(distance_to_curve(slant, false, p), 1e-9) << t;
    EXPECT_NEAR(p[0], columns[t], 1e-12);
    EXPECT_EQ(p[2], 0.0);
  }
  // Nine crossed faces, each cut in two: a triangle where the cut leaves a corner.
  EXPECT_EQ(cut.edit.remove_faces.size(), 9u);
  EXPECT_EQ(cut.edit.new_faces.size(), 18u);
  for (int32_t f : cut.edit.remove_faces) {  // the unit quads the curve runs through: their centres within 0.71
    Vec3 centre{0, 0, 0};
    for (int32_t v : mesh.face(f)) centre = curves::add_scaled(centre, mesh.position(v), 0.25);
    EXPECT_LT(distance_to_curve(slant, false, centre), 0.71) << "face " << f;
  }
  mesh::ControlMesh cut_mesh(mesh);
  const mesh::TopologyEdit applied = cut_mesh.replace_region(cut.edit);
  EXPECT_EQ(applied.vertices_after, mesh.vertex_count() + 6);
  expect_sound(cut_mesh, 1, 1);
  // The path runs along edges of the cut mesh.
  for (std::size_t i = 0; i + 1 < cut.path.size(); ++i) {
    const auto at = [&](int32_t v) { return v < base ? v : applied.added_vertices[static_cast<std::size_t>(v - base)]; };
    EXPECT_TRUE(cut_mesh.has_edge(at(cut.path[i]), at(cut.path[i + 1]))) << i;
  }
}

TEST(SweepCurveCut, ASlantedCurveAcrossAGridIsCutAndRibbedInOneLocalEdit) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(slant_nx, slant_ny)), {});
  const std::vector<Vec3> before = positions(surface.control_mesh());
  const std::size_t faces_before = surface.control_mesh().face_count();
  const InsertionResult done = insert_feature(surface, rib_on_curve(slant, 0.2));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::cut);
  EXPECT_EQ(done.insertion_level, 0);
  EXPECT_EQ(done.directrix, cut_along_curve(mesh::ControlMesh(to_mesh_data(test::flat_grid(slant_nx, slant_ny))),
                                            {slant, false}, 0.2)
                                .path);
  ASSERT_EQ(done.directrix.size(), 10u);
  const mesh::ControlMesh& mesh = surface.control_mesh();
  expect_sound(mesh, 1, 1);
  // Only the directrix's own vertices go (the cut's are replaced by the
  // feature's columns in the same edit): 10 columns of 4 come.
  expect_kept_bit_identical(before, mesh, done.edit, mesh_vertices_of(done.directrix, before.size()));
  EXPECT_EQ(done.edit.added_vertices.size(), 4u * 10u);
  EXPECT_EQ(done.edit.vertices_after, before.size() - 4 + 4 * 10);
  // The faces replaced are the cut ones and the ring round the path, all near the curve.
  EXPECT_EQ(done.edit.removed_faces.size(), done.influence_faces);
  for (int32_t f : done.edit.removed_faces) {
    const std::vector<int32_t> corners = mesh::ControlMesh(to_mesh_data(test::flat_grid(slant_nx, slant_ny))).face(f);
    double nearest = INFINITY;
    for (int32_t v : corners) nearest = std::min(nearest, distance_to_curve(slant, false, before[static_cast<std::size_t>(v)]));
    EXPECT_LT(nearest, 1.0) << "face " << f;
  }
  EXPECT_LT(done.edit.removed_faces.size(), faces_before / 2);
  // Every section copy stands on the curve: its feet 0.1 to either side, its top 0.05.
  for (int32_t v : done.edit.added_vertices) {
    const Vec3& p = mesh.position(v);
    const bool top = std::fabs(p[2] - 0.1) < 1e-12;
    EXPECT_TRUE(top || std::fabs(p[2]) < 1e-12) << p[2];
    EXPECT_NEAR(distance_to_curve(slant, false, {p[0], p[1], 0}), top ? 0.05 : 0.1, 1e-9);
  }
  // After refinement, the rib's height at mid-curve is the B-spline of the
  // section's points: 0.1 * 46 / 48 at its middle, within 2 % of its size.
  const Peak peak = limit_peak(surface, {5.5, 2.5, 0}, {3, 1, 0}, 0.5);
  EXPECT_NEAR(peak.height, 0.1 * 46 / 48, 0.02 * 0.2);
  EXPECT_NEAR(peak.across, 0.0, 0.02);
}

TEST(SweepCurveCut, TheCutIsDeterministic) {
  subdiv::Surface first(to_mesh_data(test::flat_grid(slant_nx, slant_ny)), {});
  subdiv::Surface second(first);
  const InsertionResult a = insert_feature(first, rib_on_curve(slant, 0.2));
  const InsertionResult b = insert_feature(second, rib_on_curve(slant, 0.2));
  ASSERT_TRUE(a.diagnostics.empty() && b.diagnostics.empty());
  const mesh::MeshData x = first.control_mesh().to_mesh_data(), y = second.control_mesh().to_mesh_data();
  EXPECT_EQ(x.positions, y.positions);
  EXPECT_EQ(x.face_sizes, y.face_sizes);
  EXPECT_EQ(x.face_vertices, y.face_vertices);
  EXPECT_EQ(a.directrix, b.directrix);
}

TEST(SweepCurveCut, TheFeatureModelCutsAgainWhenItRegenerates) {
  // A rib along row 4, then the cut rib, then suppressing and restoring the
  // first: the model replays the cut from the stored curve.
  subdiv::Surface surface(to_mesh_data(test::flat_grid(slant_nx, slant_ny)), {});
  model::FeatureModel model;
  FeatureParams row = rib_on_curve({}, 0.0);
  row.directrix.vertices = {4 * 12 + 1, 4 * 12 + 2, 4 * 12 + 3};
  ASSERT_TRUE(model.insert_sweep(surface, row).diagnostics.empty());
  const mesh::MeshData with_row = surface.control_mesh().to_mesh_data();
  const InsertionResult cut = model.insert_sweep(surface, rib_on_curve(slant, 0.2));
  ASSERT_TRUE(cut.diagnostics.empty()) << to_string(cut.diagnostics.front());
  EXPECT_EQ(cut.embedding, DirectrixEmbedding::cut);
  const mesh::MeshData both = surface.control_mesh().to_mesh_data();
  model.set_suppressed(surface, 0, true);
  EXPECT_EQ(model.applied(1).state, model::EntryState::active);
  EXPECT_EQ(surface.control_mesh().vertex_count(), 72u - 4 + 40);  // the grid with the cut rib alone
  model.set_suppressed(surface, 0, false);
  const mesh::MeshData again = surface.control_mesh().to_mesh_data();
  EXPECT_EQ(again.positions, both.positions);
  EXPECT_EQ(again.face_sizes, both.face_sizes);
  EXPECT_EQ(again.face_vertices, both.face_vertices);
  model.undo(surface);
  model.undo(surface);
  model.undo(surface);  // the cut rib: the surface with the row alone
  EXPECT_EQ(surface.control_mesh().to_mesh_data().positions, with_row.positions);
  EXPECT_EQ(surface.control_mesh().to_mesh_data().face_vertices, with_row.face_vertices);
}

TEST(SweepCurveCut, AnAskedLevelIsCutThere) {
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 3)), {});
  surface.refine(1);
  // At level 1 (half-unit quads) the slant from (0.5, 0.5) to (5, 2) is the
  // grid slant above, halved.
  FeatureParams rib = rib_on_curve({{0.5, 0.5, 0}, {5, 2, 0}}, 0.1);
  rib.scaling.alpha = 0.5;
  rib.insertion_level = 1;
  const InsertionResult done = insert_feature(surface, rib);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::cut);
  EXPECT_EQ(done.insertion_level, 1);
  EXPECT_EQ(done.directrix.size(), 10u);
  EXPECT_EQ(surface.refined_level(), 0);
  expect_sound(surface.control_mesh(), 1, 1);
}

TEST(SweepCurveCut, ASectionTooWideForTheCutRingGoesToACoarserLevelsCut) {
  // The slant from (1, 1) to (4, 2) of a 6 x 4 grid follows no edge path of
  // level 1 (half-unit quads) nor of level 0. A section 0.5 wide does not fit
  // the ring of the cut at level 1; the cut at level 0, twice as wide, holds it.
  subdiv::Surface surface(to_mesh_data(test::flat_grid(6, 4)), {});
  surface.refine(1);
  FeatureParams rib = rib_on_curve({{1, 1, 0}, {4, 2, 0}}, 0.1);
  rib.scaling.alpha = 2.5;
  rib.insertion_level = 1;
  subdiv::Surface at_level_one(surface);
  const InsertionResult done = insert_feature(surface, rib);
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::cut);
  EXPECT_EQ(done.insertion_level, 0);
  EXPECT_EQ(surface.refined_level(), 1);  // back to the density the surface had
  ASSERT_EQ(done.directrix.size(), 4u);   // (1, 1), two cut vertices, (4, 2)
  EXPECT_EQ(done.directrix.front(), 8);
  EXPECT_EQ(done.directrix.back(), 18);
  expect_sound(surface.control_mesh(), 1, 1);
  // The same curve asked at level 0 gives the same surface.
  subdiv::Surface direct(to_mesh_data(test::flat_grid(6, 4)), {});
  direct.refine(1);
  rib.insertion_level = 0;
  ASSERT_TRUE(insert_feature(direct, rib).diagnostics.empty());
  EXPECT_EQ(direct.control_mesh().to_mesh_data().positions, surface.control_mesh().to_mesh_data().positions);
  EXPECT_EQ(direct.control_mesh().to_mesh_data().face_vertices, surface.control_mesh().to_mesh_data().face_vertices);
  // Narrow enough for level 1's cut, it stays there.
  rib.scaling.alpha = 1.0;
  rib.insertion_level = 1;
  const InsertionResult narrow = insert_feature(at_level_one, rib);
  ASSERT_TRUE(narrow.diagnostics.empty()) << to_string(narrow.diagnostics.front());
  EXPECT_EQ(narrow.insertion_level, 1);
  EXPECT_EQ(narrow.embedding, DirectrixEmbedding::cut);
}

TEST(SweepCurveCut, AHelixOnATubeIsCut) {
  subdiv::Surface surface(tube(), {});
  const std::vector<Vec3> before = positions(surface.control_mesh());
  const std::vector<Vec3> curve = helix();
  EXPECT_THROW(snap_curve_to_edges(surface.control_mesh(), {curve, false}, 0.1), Error);
  const InsertionResult done = insert_feature(surface, rib_on_curve(curve, 0.1));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::cut);
  // Columns 0..6: the vertices (1, 0), (2, 3), (3, 6) and four cut ones.
  ASSERT_EQ(done.directrix.size(), 7u);
  EXPECT_EQ(mesh_vertices_of(done.directrix, before.size()),
            (std::set<int32_t>{tube_columns, 2 * tube_columns + 3, 3 * tube_columns + 6}));
  expect_sound(surface.control_mesh(), 0, 2);
  expect_kept_bit_identical(before, surface.control_mesh(), done.edit, mesh_vertices_of(done.directrix, before.size()));
  // The cut vertices are on the tube's columns (radius 2), on the helix.
  const CurveCut cut = cut_along_curve(mesh::ControlMesh(tube()), {curve, false}, 0.1);
  for (const Vec3& p : cut.edit.new_vertices) {
    EXPECT_NEAR(std::hypot(p[0], p[1]), tube_radius, 1e-12);
    EXPECT_LE(distance_to_curve(curve, false, p), 1e-3);
  }
  // The rib stands out of the tube: its top 0.1 out, its feet on the tube.
  for (int32_t v : done.edit.added_vertices) {
    const Vec3& p = surface.control_mesh().position(v);
    EXPECT_GE(std::hypot(p[0], p[1]), tube_radius * std::cos(pi / tube_columns) - 1e-9);
    EXPECT_LE(std::hypot(p[0], p[1]), tube_radius + 0.1 + 0.005);
  }
}

TEST(SweepCurveCut, AClosedCurveIsCutRoundAndRibbed) {
  // A slanted quadrilateral through the vertices (2, 2), (5, 3), (4, 6), (1, 5) of an 8 x 8 grid.
  const std::vector<Vec3> loop = {{2, 2, 0}, {5, 3, 0}, {4, 6, 0}, {1, 5, 0}};
  subdiv::Surface surface(to_mesh_data(test::flat_grid(8, 8)), {});
  const std::vector<Vec3> before = positions(surface.control_mesh());
  const InsertionResult done = insert_feature(surface, rib_on_curve(loop, 0.2, true));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::cut);
  ASSERT_EQ(done.directrix.size(), 12u);  // 4 corners, 2 cut vertices on each side
  EXPECT_EQ(done.directrix.front(), 2 * 9 + 2);
  expect_sound(surface.control_mesh(), 1, 1);
  expect_kept_bit_identical(before, surface.control_mesh(), done.edit, {2 * 9 + 2, 3 * 9 + 5, 6 * 9 + 4, 5 * 9 + 1});
  EXPECT_EQ(done.edit.added_vertices.size(), 4u * 12u);
  const CurveCut cut = cut_along_curve(mesh::ControlMesh(to_mesh_data(test::flat_grid(8, 8))), {loop, true}, 0.2);
  EXPECT_TRUE(cut.closed);
  for (const Vec3& p : cut.edit.new_vertices) EXPECT_LE(distance_to_curve(loop, true, p), 1e-9);
}

TEST(SweepCurveCut, ACurveThatCrossesAFaceTwiceIsRefinedInstead) {
  // A hook round the vertex (2, 2) of a 4 x 4 grid along level 1's edges:
  // out of face (1, 1) and back into it from above.
  const std::vector<Vec3> hook = {{1, 1, 0},     {1.5, 1, 0},   {1.5, 1.5, 0}, {2.5, 1.5, 0}, {2.5, 2.5, 0},
                                  {1.5, 2.5, 0}, {1.5, 2, 0}, {2, 2, 0}};
  subdiv::Surface surface(to_mesh_data(test::flat_grid(4, 4)), {});
  try {
    cut_along_curve(surface.control_mesh(), {hook, false}, 0.2);
    ADD_FAILURE() << "the hook was cut";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("crosses face 5 twice"), std::string::npos) << error.what();
  }
  const InsertionResult done = insert_feature(surface, rib_on_curve(hook, 0.2));
  ASSERT_TRUE(done.diagnostics.empty()) << to_string(done.diagnostics.front());
  EXPECT_EQ(done.embedding, DirectrixEmbedding::refined);
  EXPECT_EQ(done.insertion_level, 1);
  expect_sound(surface.control_mesh(), 1, 1);
}

TEST(SweepCurveCut, ACurveThatLeavesTheMeshIsNotCut) {
  // From (1, 1) out across the grid's bottom boundary and back to (3, 1).
  const std::vector<Vec3> out_and_back = {{1, 1, 0}, {2, -0.5, 0}, {3, 1, 0}};
  const mesh::ControlMesh mesh(to_mesh_data(test::flat_grid(4, 4)));
  try {
    cut_along_curve(mesh, {out_and_back, false}, 0.2);
    ADD_FAILURE() << "the curve was cut";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("leaves the mesh across the boundary edge"), std::string::npos)
        << error.what();
  }
}

TEST(SweepCurveCut, ARefusedCutIsNamedWhenNothingTakesTheCurve) {
  // The slant needs the cut; a mixed behaviour is neither cut nor refined.
  FeatureParams mixed = rib_on_curve(slant, 0.2);
  mixed.scaling.behaviour = Behaviour::mixed;
  mixed.scaling.portions = {{0, PortionLaw::constant, 1.0, 1.0}, {3, PortionLaw::constant, 1.0, 1.0}};
  subdiv::Surface surface(to_mesh_data(test::flat_grid(slant_nx, slant_ny)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const InsertionResult refused = insert_feature(surface, mixed);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  EXPECT_EQ(refused.diagnostics[0].parameter, "directrix_curve");
  EXPECT_NE(refused.diagnostics[0].message.find("the mesh was not cut along it either (a mixed behaviour"),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_EQ(surface.control_mesh().to_mesh_data().positions, before.positions);
  EXPECT_EQ(surface.control_mesh().to_mesh_data().face_vertices, before.face_vertices);
}

TEST(SweepCurveCut, ASectionTooWideForTheCutFacesGoesToTheRefinedLevelsAndIsRefused) {
  // The cut faces hold a third of a unit each side of the curve at most; a
  // section 2 wide does not fit them, nor any finer level's ring.
  FeatureParams wide = rib_on_curve(slant, 0.2);
  wide.scaling.alpha = 10.0;
  subdiv::Surface surface(to_mesh_data(test::flat_grid(slant_nx, slant_ny)), {});
  const mesh::MeshData before = surface.control_mesh().to_mesh_data();
  const InsertionResult refused = insert_feature(surface, wide);
  ASSERT_EQ(refused.diagnostics.size(), 1u);
  // Level 2's staircase is the first to follow the curve within 0.2, and its ring is narrower still.
  EXPECT_EQ(refused.diagnostics[0].code, DiagnosticCode::section_wider_than_ring);
  EXPECT_NE(refused.diagnostics[0].message.find("at level 2, the first level whose edges follow the directrix curve"),
            std::string::npos)
      << refused.diagnostics[0].message;
  EXPECT_EQ(surface.control_mesh().to_mesh_data().positions, before.positions);
  EXPECT_EQ(surface.control_mesh().to_mesh_data().face_vertices, before.face_vertices);
}

}  // namespace
}  // namespace linea::sweep
