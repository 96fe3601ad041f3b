// Unit tests of the faces OpenSubdiv 3.5's Bfr would misread, and of their evaluation one level
// down.
#include <gtest/gtest.h>

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/far/primvarRefiner.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "core/io/mesh_io.h"
#include "core/subdiv/child_face_evaluation.h"
#include "core/subdiv/fold_hazard.h"
#include "core/subdiv/limit_evaluator.h"
#include "core/subdiv/osd_topology.h"
#include "core/subdiv/point_array.h"

namespace linea::subdiv {
namespace {

namespace Bfr = OpenSubdiv::Bfr;

// The input fuzz_obj found (less its junk lines): faces 0 and 2 fold round
// vertex 2 (an interior vertex of valence 2) and share the boundary vertices
// 1 and 3; the semi-sharp crease (0, 1) ends at vertex 1. Bfr's patch of
// either fold face read crease vertex pairs that were never written, and
// its limit points crashed (ASan SEGV in Vtr::Level::findEdge).
mesh::MeshData fuzz_found_fold() {
  std::istringstream obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 1 2 6 5\nf 2 3 4 8 7\nt crease 2/1/0 0 1 2.0\n");
  return io::read_obj(obj, "fold.obj");
}

// A 4 x 4 grid of unit quads, quad (qi, qj) split into two faces folded
// round a new vertex of valence 2 (vertex 25), with an optional crease.
mesh::MeshData grid_with_fold(int qi, int qj, int crease_from = -1, int crease_to = -1) {
  constexpr int n = 4;
  auto at = [](int i, int j) { return j * (n + 1) + i; };
  mesh::MeshData data;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      data.positions.insert(data.positions.end(), {double(i), double(j), 0.1 * i * j});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i == qi && j == qj) {
        const auto e = static_cast<int32_t>(data.positions.size() / 3);
        data.positions.insert(data.positions.end(), {i + 0.5, j + 0.5, 0.3});
        data.face_sizes.insert(data.face_sizes.end(), {4, 4});
        data.face_vertices.insert(data.face_vertices.end(), {a, b, c, e, a, e, c, d});
      } else {
        data.face_sizes.push_back(4);
        data.face_vertices.insert(data.face_vertices.end(), {a, b, c, d});
      }
    }
  }
  if (crease_from >= 0) data.creases.push_back({crease_from, crease_to, 2.0});
  return data;
}

std::vector<char> hazards_of(const mesh::MeshData& data) {
  return faces_with_fold_hazard(make_topology_refiner(data, {})->GetLevel(0));
}

int count(const std::vector<char>& flags) {
  int n = 0;
  for (char f : flags) n += f;
  return n;
}

TEST(FoldHazard, FlagsBothFoldFacesOfTheFuzzFoundMeshAndNoOther) {
  EXPECT_EQ(hazards_of(fuzz_found_fold()), (std::vector<char>{1, 0, 1}));
}

TEST(FoldHazard, AFoldAtTheBoundaryIsFlaggedOnlyWithACreaseAtItsCorners) {
  // Quad (1, 0) touches the boundary; its fold faces are 1 (with the
  // boundary edge (1, 2)) and 2 (no boundary edge).
  EXPECT_EQ(count(hazards_of(grid_with_fold(1, 0))), 0);
  const std::vector<char> creased = hazards_of(grid_with_fold(1, 0, 7, 12));  // (2, 1)-(2, 2)
  EXPECT_EQ(count(creased), 1);
  EXPECT_TRUE(creased[1]);
  EXPECT_EQ(count(hazards_of(grid_with_fold(1, 0, 18, 23))), 0);  // a crease two rings away
  // An interior fold with a crease at its corner (OpenSubdiv's catmark_val2_interior) is fine.
  EXPECT_EQ(count(hazards_of(grid_with_fold(1, 1, 12, 13))), 0);
}

// The limit positions of the vertices of level 1 by OpenSubdiv's limit masks
// (Far, not Bfr): the limit at every corner, edge midpoint and centre of a
// Catmull-Clark control face. The masks are taken three levels down, where
// a crease of sharpness 2 has decayed (Far's masks are exact there; on a
// still semi-sharp crease they are not), through each vertex's descendants.
std::vector<double> level_one_limit_points(const mesh::MeshData& data,
                                           OpenSubdiv::Far::TopologyRefiner& refiner) {
  constexpr int depth = 3;
  OpenSubdiv::Far::TopologyRefiner::UniformOptions uniform(depth);
  uniform.fullTopologyInLastLevel = true;  // Limit() needs it
  refiner.RefineUniform(uniform);
  OpenSubdiv::Far::PrimvarRefinerReal<double> primvar(refiner);
  std::vector<std::vector<double>> levels(depth + 1);
  levels[0] = data.positions;
  for (int level = 1; level <= depth; ++level) {
    levels[level].resize(3 * static_cast<std::size_t>(refiner.GetLevel(level).GetNumVertices()));
    const PointArray from{levels[level - 1].data()};
    PointArray to{levels[level].data()};
    primvar.Interpolate(level, from, to);
  }
  std::vector<double> deepest(levels[depth].size());
  PointArray last{levels[depth].data()};
  PointArray limit{deepest.data()};
  primvar.Limit(last, limit);
  std::vector<double> out(levels[1].size());
  for (int v = 0; v < refiner.GetLevel(1).GetNumVertices(); ++v) {
    int descendant = v;
    for (int level = 1; level < depth; ++level)
      descendant = refiner.GetLevel(level).GetVertexChildVertex(descendant);
    for (int c = 0; c < 3; ++c) out[3 * v + c] = deepest[3 * descendant + c];
  }
  return out;
}

void expect_near_point(const std::array<double, 3>& got, const std::vector<double>& points,
                       int index, double tolerance) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], points[3 * index + c], tolerance) << "coordinate " << c;
}

// Every face, the fold faces included, at its corners, edge midpoints and
// centre, against Far's limit masks of the refined vertices there. Next to
// a vertex of valence 2 and a semi-sharp crease Bfr's patches approximate
// the limit surface (its default depth of isolation): on these unit-sized
// meshes its own patches of the faces that are not flagged miss Far's
// limit by up to 2e-3, and the flagged ones, one level down, by up to 5e-3;
// a face evaluated on the wrong child, or in a turned frame, misses by a
// sizeable part of the face.
void expect_limit_matches_far(const mesh::MeshData& data) {
  constexpr double tolerance = 1e-2;
  const LimitEvaluator evaluator(data, {});
  auto refiner = make_topology_refiner(data, {});
  const std::vector<double> limit = level_one_limit_points(data, *refiner);
  const auto& base = refiner->GetLevel(0);
  for (int face = 0; face < base.GetNumFaces(); ++face) {
    SCOPED_TRACE("face " + std::to_string(face));
    const auto corners = base.GetFaceVertices(face);
    const auto edges = base.GetFaceEdges(face);
    const Bfr::Parameterization param(refiner->GetSchemeType(), corners.size());
    for (int k = 0; k < corners.size(); ++k) {
      double uv[2];
      param.GetVertexCoord(k, uv);
      expect_near_point(evaluator.evaluate(face, uv[0], uv[1]).position, limit,
                        base.GetVertexChildVertex(corners[k]), tolerance);
      param.GetEdgeCoord(k, 0.5, uv);
      expect_near_point(evaluator.evaluate(face, uv[0], uv[1]).position, limit,
                        base.GetEdgeChildVertex(edges[k]), tolerance);
    }
    double centre[2];
    param.GetCenterCoord(centre);
    expect_near_point(evaluator.evaluate(face, centre[0], centre[1]).position, limit,
                      base.GetFaceChildVertex(face), tolerance);
  }
}

TEST(FoldHazard, TheFuzzFoundMeshEvaluatesOneLevelDownOnItsLimitSurface) {
  expect_limit_matches_far(fuzz_found_fold());
}

TEST(FoldHazard, AGridFoldWithACreaseEvaluatesOneLevelDownOnItsLimitSurface) {
  expect_limit_matches_far(grid_with_fold(1, 0, 7, 12));
  expect_limit_matches_far(grid_with_fold(2, 0, 2, 3));
}

// A 5 x 5 grid of quads over [0, 5]^2 with bumps; with a pentagon, quad
// (2, 0) gets an extra vertex on its boundary edge, so that every corner of
// the pentagon is a regular vertex (only its centre is extraordinary).
mesh::MeshData bumpy_grid(bool with_pentagon) {
  constexpr int n = 5;
  auto at = [](int i, int j) { return j * (n + 1) + i; };
  mesh::MeshData data;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      data.positions.insert(data.positions.end(),
                            {double(i), double(j), std::sin(0.9 * i) * std::cos(0.7 * j)});
  const int extra = (n + 1) * (n + 1);
  if (with_pentagon) data.positions.insert(data.positions.end(), {2.5, -0.1, 0.6});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (with_pentagon && i == 2 && j == 0) {
        data.face_sizes.push_back(5);
        data.face_vertices.insert(data.face_vertices.end(), {a, extra, b, c, d});
      } else {
        data.face_sizes.push_back(4);
        data.face_vertices.insert(data.face_vertices.end(), {a, b, c, d});
      }
    }
  }
  return data;
}

// Samples (a, b) over the face, or over each sub-face (normalised) of an N-gon.
template <typename Check>
void for_each_sample(const mesh::MeshData& data, int face, const std::vector<double>& steps,
                     Check check) {
  const Bfr::Parameterization param(OpenSubdiv::Sdc::SCHEME_CATMARK, data.face_sizes[face]);
  for (int sub = 0; sub < (param.HasSubFaces() ? param.GetFaceSize() : 1); ++sub) {
    for (double a : steps) {
      for (double b : steps) {
        double uv[2] = {a, b};
        if (param.HasSubFaces()) param.ConvertNormalizedSubFaceToCoord(sub, uv, uv);
        check(param, uv[0], uv[1]);
      }
    }
  }
}

struct Tolerances {
  double position, first, second;  // second < 0: second derivatives not compared
};

// One level down against Bfr's own patch of `face` at the samples `steps`.
void expect_down_matches_bfr(const mesh::MeshData& data, int face, const std::vector<double>& steps,
                             const Tolerances& tolerance) {
  SCOPED_TRACE("face " + std::to_string(face));
  const LimitEvaluator direct(data, {});
  const ChildFaceEvaluation down(data, {});
  for_each_sample(data, face, steps, [&](const Bfr::Parameterization& param, double u, double v) {
    const LimitSecondSample want = direct.evaluate_second(face, u, v);
    const LimitSecondSample got = down.evaluate(face, param, u, v);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got.position[c], want.position[c], tolerance.position);
      EXPECT_NEAR(got.du[c], want.du[c], tolerance.first);
      EXPECT_NEAR(got.dv[c], want.dv[c], tolerance.first);
      if (tolerance.second < 0.0) continue;
      EXPECT_NEAR(got.duu[c], want.duu[c], tolerance.second);
      EXPECT_NEAR(got.duv[c], want.duv[c], tolerance.second);
      EXPECT_NEAR(got.dvv[c], want.dvv[c], tolerance.second);
    }
  });
}

// The evaluation one level down against Bfr's own patches where those are
// exact (regular quads: bicubic B-spline patches): the same points, first
// and second derivatives in the parent's (u, v), in all four quadrants.
TEST(ChildFaceEvaluation, MatchesBfrOnRegularQuads) {
  const mesh::MeshData data = bumpy_grid(false);
  for (int face = 0; face < static_cast<int>(data.face_count()); ++face)
    expect_down_matches_bfr(data, face, {0.0, 0.13, 0.5, 0.77, 1.0}, {1e-12, 1e-11, 1e-9});
}

// On a pentagon Bfr's patch is itself an approximation around the centre
// (an extraordinary point of valence 5; one level finer the approximation
// is closer), so the two are compared on the half of each sub-face at the
// pentagon's corner, where both are exact, to 1e-9; a wrong sub-face or a
// turned frame would miss by the size of the face.
TEST(ChildFaceEvaluation, FollowsThePentagonsSubFaces) {
  const mesh::MeshData data = bumpy_grid(true);
  ASSERT_EQ(data.face_sizes[2], 5);
  expect_down_matches_bfr(data, 2, {0.0, 0.1, 0.25, 0.4}, {1e-9, 1e-9, -1.0});
}

}  // namespace
}  // namespace linea::subdiv
