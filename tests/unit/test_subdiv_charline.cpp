// Unit tests of the character line on a Catmull-Clark limit surface (linea::subdiv_charline).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/charline/character_line.h"
#include "core/curves/polyline.h"
#include "core/error.h"
#include "core/mesh/mesh_data.h"
#include "core/subdiv/surface.h"
#include "core/subdiv_charline/limit_stencils.h"
#include "core/subdiv_charline/mesh_equilibrium.h"
#include "core/subdiv_charline/subdiv_character_line.h"
#include "support/core_meshes.h"
#include "support/test_meshes.h"

namespace {

using linea::Error;
using linea::curves::Polyline;
using linea::curves::Vec3;
using linea::mesh::MeshData;
using namespace linea::subdiv_charline;
namespace charline = linea::charline;

const double kPi = 3.14159265358979323846;

Polyline circle(double cx, double cy, double radius, int count) {
  Polyline line;
  line.closed = true;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    line.points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), 0.0});
  }
  return line;
}

Polyline segment(const Vec3& a, const Vec3& b) {
  Polyline line;
  line.points = {a, b};
  return line;
}

charline::CharacterLineFeature feature(const Polyline& target, const Polyline& limiting) {
  charline::CharacterLineFeature f;
  charline::TargetLine t;
  t.target = target;
  t.count = 8;
  f.targets.push_back(t);
  f.limiting.line = limiting;
  f.limiting.count = 30;
  return f;
}

double diagonal(const std::vector<double>& p) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t k = 0; k < p.size(); k += 3)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], p[k + c]);
      hi[c] = std::max(hi[c], p[k + c]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

// The distance from `query` to the limit surface, measured with the
// library's own Surface::evaluate_limit (not the stencils under test): a
// dense 16 x 16 grid per face, then Gauss-Newton in the six nearest faces
// (a sample at a vertex is shared by all the faces round it).
class DenseDistance {
 public:
  explicit DenseDistance(const MeshData& data) : surface_(data, {}) {
    for (int f = 0; f < static_cast<int>(data.face_count()); ++f) {
      if (data.face_sizes[static_cast<std::size_t>(f)] != 4) continue;
      for (int a = 0; a <= 16; ++a)
        for (int b = 0; b <= 16; ++b) {
          const double s = a / 16.0, t = b / 16.0;
          samples_.push_back({f, s, t, surface_.evaluate_limit(f, s, t).position});
        }
    }
  }
  double operator()(const Vec3& q) const {
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t k = 0; k < samples_.size(); ++k) near.emplace_back(dist(samples_[k].p, q), k);
    std::partial_sort(near.begin(), near.begin() + 24, near.end());
    double best = near[0].first;
    std::vector<int> tried;
    for (std::size_t k = 0; k < 24 && tried.size() < 6; ++k) {
      const Sample& s0 = samples_[near[k].second];
      if (std::find(tried.begin(), tried.end(), s0.face) != tried.end()) continue;
      tried.push_back(s0.face);
      double s = s0.s, t = s0.t;
      for (int it = 0; it < 50; ++it) {
        const auto l = surface_.evaluate_limit(s0.face, s, t);
        Vec3 r{l.position[0] - q[0], l.position[1] - q[1], l.position[2] - q[2]};
        best = std::min(best, dist(l.position, q));
        const double a = dot(l.du, l.du), b = dot(l.du, l.dv), c = dot(l.dv, l.dv);
        const double gu = dot(l.du, r), gv = dot(l.dv, r), det = a * c - b * b;
        if (!(det > 0.0)) break;
        const double ns = std::clamp(s - (c * gu - b * gv) / det, 0.0, 1.0);
        const double nt = std::clamp(t - (a * gv - b * gu) / det, 0.0, 1.0);
        if (std::abs(ns - s) + std::abs(nt - t) < 1e-14) break;
        s = ns;
        t = nt;
      }
      best = std::min(best, dist(surface_.evaluate_limit(s0.face, s, t).position, q));
    }
    return best;
  }

 private:
  struct Sample {
    int face;
    double s, t;
    std::array<double, 3> p;
  };
  static double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  static double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const std::array<double, 3> d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return std::sqrt(dot(d, d));
  }
  linea::subdiv::Surface surface_;
  std::vector<Sample> samples_;
};

double max_deviation(const MeshData& deformed, const Polyline& line, int samples) {
  const DenseDistance distance(deformed);
  double worst = 0.0;
  const double total = linea::curves::length(line);
  for (int k = 0; k <= samples; ++k)
    worst = std::max(worst, distance(linea::curves::point_at_length(line, total * k / samples)));
  return worst;
}

MeshData with_positions(MeshData data, const std::vector<double>& positions) {
  data.positions = positions;
  return data;
}

TEST(SubdivCharline, MeshBarsAreTheEdgesOnce) {
  const MeshData grid = linea::test::to_mesh_data(linea::test::flat_grid(3, 2));
  EXPECT_EQ(mesh_bars(grid).size(), 3u * 3u + 4u * 2u);  // horizontal + vertical edges
}

TEST(SubdivCharline, LimitStencilsReproduceTheLimitSurface) {
  const MeshData data =
      linea::test::to_mesh_data(linea::test::grid(6, 6, linea::test::bumpy_height));
  const LimitStencils stencils(data, {});
  const linea::subdiv::Surface surface(data, {});
  for (int face : {0, 14, 35}) {
    const LimitStencil s = stencils.stencil({face, 0.3, 0.7});
    const auto expected = surface.evaluate_limit(face, 0.3, 0.7);
    const Vec3 p = apply(s.p, s.nodes, data.positions);
    const Vec3 du = apply(s.du, s.nodes, data.positions);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(p[static_cast<std::size_t>(c)], expected.position[static_cast<std::size_t>(c)], 1e-12);
      EXPECT_NEAR(du[static_cast<std::size_t>(c)], expected.du[static_cast<std::size_t>(c)], 1e-12);
    }
    double sum = 0.0;
    for (double w : s.p) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12);  // an affine combination of the control points
  }
}

// The flat 12 x 12 grid, a circle of radius 4 round its centre, and a
// slanted target line raised above the plane.
struct FlatCase {
  MeshData data = linea::test::to_mesh_data(linea::test::flat_grid(12, 12));
  Polyline limiting = circle(6.0, 6.0, 4.0, 48);
  Polyline target = segment({4.0, 5.0, 0.3}, {8.0, 7.0, 0.6});
};

TEST(SubdivCharline, FlatGridReachesTheTargetWithinEpsilonMax) {
  const FlatCase c;
  charline::AdaptiveOptions options;
  options.epsilon_max = 1e-4;
  const SubdivCharacterLineResult r =
      apply_subdiv_character_line(c.data, {}, feature(c.target, c.limiting), options);
  EXPECT_EQ(r.report.stop, charline::StopReason::success) << r.report.stop_message;
  const double diag = diagonal(c.data.positions);
  const MeshData deformed = with_positions(c.data, r.positions);
  const double target_dev = max_deviation(deformed, c.target, 200) / diag;
  EXPECT_LE(target_dev, 1e-4);
  EXPECT_LE(r.report.lines[0].relative_deviation, 1e-4);
  // The line is raised by 0.3..0.6: the surface really moved to it.
  const double before = max_deviation(c.data, c.target, 20) / diag;
  EXPECT_GT(before, 0.01);
  // The limiting line stays on the original plane z = 0.
  EXPECT_LE(max_deviation(deformed, c.limiting, 200) / diag, 1e-4);
  std::printf("flat grid: target %.3g, limiting %.3g (report %.3g / %.3g), %d points added\n",
              target_dev, max_deviation(deformed, c.limiting, 200) / diag,
              r.report.lines[0].relative_deviation, r.report.lines[1].relative_deviation,
              r.report.constraints_added);
}

TEST(SubdivCharline, FixedAndOutsideNodesNeverMoveAndTopologyStays) {
  const FlatCase c;
  const SubdivCharacterLineResult r =
      apply_subdiv_character_line(c.data, {}, feature(c.target, c.limiting));
  ASSERT_EQ(r.positions.size(), c.data.positions.size());
  int moved = 0, fixed = 0;
  for (std::size_t v = 0; v < c.data.vertex_count(); ++v) {
    const double x = c.data.positions[3 * v], y = c.data.positions[3 * v + 1];
    const bool far = std::hypot(x - 6.0, y - 6.0) > 4.0 + 2.0 * std::sqrt(2.0) + 1e-9;
    if (far) EXPECT_TRUE(r.plan.fixed[v]) << "vertex " << v << " is outside the stencils' reach";
    if (r.plan.fixed[v]) {
      ++fixed;
      for (int k = 0; k < 3; ++k)  // bit-identical, not merely close
        EXPECT_EQ(r.positions[3 * v + k], c.data.positions[3 * v + k]) << "vertex " << v;
    } else if (std::abs(r.positions[3 * v + 2]) > 1e-3) {
      ++moved;
    }
  }
  EXPECT_GT(fixed, 0);
  EXPECT_GT(moved, 4);
  EXPECT_EQ(r.report.free_nodes + r.report.fixed_nodes, static_cast<int>(c.data.vertex_count()));
  // Only positions come back: the caller's faces stay valid as they are.
  EXPECT_NO_THROW(linea::subdiv::Surface(with_positions(c.data, r.positions), {}));
}

TEST(SubdivCharline, ExtraordinaryVertexInsideTheArea) {
  // A 6 x 6 grid whose middle quad is split by a diagonal, refined once:
  // every face is a quad, with valence-3 and valence-5 vertices at (6, 6).
  linea::test::TestMesh coarse = linea::test::flat_grid(6, 6);
  for (auto& x : coarse.positions) x *= 2.0;
  const int split = 2 * 6 + 2;  // face (2, 2) over [4, 6]²: its diagonal ends at (6, 6)
  std::vector<int32_t> sizes, loops;
  for (std::size_t f = 0, o = 0; f < coarse.face_sizes.size(); o += 4, ++f) {
    const int32_t* q = &coarse.face_vertices[o];
    if (static_cast<int>(f) == split) {
      sizes.insert(sizes.end(), {3, 3});
      loops.insert(loops.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    } else {
      sizes.push_back(4);
      loops.insert(loops.end(), q, q + 4);
    }
  }
  MeshData base;
  base.positions = coarse.positions;
  base.face_sizes = sizes;
  base.face_vertices = loops;
  linea::subdiv::Surface refined(base, {});
  refined.refine(1);
  MeshData data = refined.level_mesh_data(1);
  data.scheme.reset();
  data.boundary.reset();
  // Valences of the refined mesh: some vertex inside the area is not 4.
  std::vector<int> valence(data.vertex_count(), 0);
  for (const auto& bar : mesh_bars(data)) {
    ++valence[static_cast<std::size_t>(bar.first)];
    ++valence[static_cast<std::size_t>(bar.second)];
  }
  int extraordinary = 0;
  for (std::size_t v = 0; v < data.vertex_count(); ++v) {
    const double x = data.positions[3 * v], y = data.positions[3 * v + 1];
    if (std::hypot(x - 6.0, y - 6.0) < 2.5 && valence[v] != 4) ++extraordinary;
  }
  ASSERT_GE(extraordinary, 2);

  const Polyline limiting = circle(6.0, 6.0, 4.0, 48);
  const Polyline target = segment({4.5, 5.0, 0.3}, {7.5, 7.0, 0.5});
  charline::AdaptiveOptions options;
  options.epsilon_max = 1e-4;
  auto f = feature(target, limiting);
  const SubdivCharacterLineResult r = apply_subdiv_character_line(data, {}, f, options);
  EXPECT_EQ(r.report.stop, charline::StopReason::success) << r.report.stop_message;
  const double dev = max_deviation(with_positions(data, r.positions), target, 200) /
                     diagonal(data.positions);
  EXPECT_LE(dev, 1e-4);
  std::printf("extraordinary vertex: target %.3g, limiting %.3g (%s)\n", dev,
              r.report.lines[1].relative_deviation, r.report.stop_message.c_str());
}

TEST(SubdivCharline, SymmetricCaseGivesASymmetricResult) {
  // Grid, circle and a diagonal target are all symmetric under both
  // diagonal mirrors (x, y) -> (y, x) and (x, y) -> (12 - y, 12 - x).
  const FlatCase c;
  const Polyline target = segment({4.5, 4.5, 0.4}, {7.5, 7.5, 0.4});
  auto f = feature(target, c.limiting);
  f.limiting.count = 32;  // points at multiples of 11.25°: the mirrors map them onto each other
  charline::AdaptiveOptions options;
  options.epsilon_max = 1e-4;
  const SubdivCharacterLineResult r = apply_subdiv_character_line(c.data, {}, f, options);
  auto at = [&](int i, int j, int k) { return r.positions[3 * static_cast<std::size_t>(j * 13 + i) + k]; };
  double asymmetry = 0.0;
  for (int j = 0; j <= 12; ++j) {
    for (int i = 0; i <= 12; ++i) {
      asymmetry = std::max(asymmetry, std::abs(at(i, j, 0) - at(j, i, 1)));
      asymmetry = std::max(asymmetry, std::abs(at(i, j, 2) - at(j, i, 2)));
      asymmetry = std::max(asymmetry, std::abs(at(i, j, 0) - (12.0 - at(12 - j, 12 - i, 1))));
      asymmetry = std::max(asymmetry, std::abs(at(i, j, 2) - at(12 - j, 12 - i, 2)));
    }
  }
  EXPECT_LT(asymmetry, 1e-9);
  EXPECT_GT(at(6, 6, 2), 0.3);  // and it did move
  EXPECT_LE(r.report.lines[0].relative_deviation, 1e-4) << r.report.stop_message;
}

TEST(SubdivCharline, PositionAndTangencyHoldAtTheConstraintPoints) {
  const FlatCase c;
  auto f = feature(c.target, c.limiting);
  f.targets[0].condition = charline::Condition::position_tangency;
  f.limiting.tangency = true;
  charline::AdaptiveOptions options;
  options.max_steps = 0;  // the planned points only: each must hold to round-off
  const SubdivCharacterLineResult r = apply_subdiv_character_line(c.data, {}, f, options);
  const linea::subdiv::Surface deformed(with_positions(c.data, r.positions), {});
  int tangencies = 0;
  for (const SubdivLine& line : r.plan.lines) {
    for (const SubdivPoint& p : line.points) {
      const auto l = deformed.evaluate_limit(p.where.face, p.where.s, p.where.t);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(l.position[static_cast<std::size_t>(k)], p.target[static_cast<std::size_t>(k)], 1e-10);
      if (!p.tangency) continue;
      ++tangencies;
      double du = 0.0, dv = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        du += l.du[k] * p.normal[k];
        dv += l.dv[k] * p.normal[k];
      }
      EXPECT_NEAR(du, 0.0, 1e-10);
      EXPECT_NEAR(dv, 0.0, 1e-10);
    }
  }
  EXPECT_EQ(tangencies, 8 + 30);
  EXPECT_EQ(r.report.lines[0].tangency_constraints, 8);
}

TEST(SubdivCharline, BadInputNamesTheParameter) {
  const FlatCase c;
  auto message = [&](charline::CharacterLineFeature f) {
    try {
      apply_subdiv_character_line(c.data, {}, f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Polyline open = c.limiting;
  open.closed = false;
  EXPECT_NE(message(feature(c.target, open)).find("limiting.line: is not closed"), std::string::npos);
  Polyline high = c.limiting;
  for (auto& p : high.points) p[2] = 5.0;
  EXPECT_NE(message(feature(c.target, high)).find("from the limit surface"), std::string::npos);
  EXPECT_NE(message(feature(segment({0.5, 0.5, 0.2}, {1.5, 1.0, 0.2}), c.limiting))
                .find("targets[0].target: constraint point 0"),
            std::string::npos);
  const Polyline tiny = circle(6.0, 6.0, 0.3, 12);
  auto many = feature(segment({5.9, 6.0, 0.1}, {6.1, 6.0, 0.1}), tiny);
  many.targets[0].count = 40;
  many.limiting.count = 60;
  EXPECT_NE(message(many).find("limiting.line: its area frees"), std::string::npos) << message(many);
}

}  // namespace
