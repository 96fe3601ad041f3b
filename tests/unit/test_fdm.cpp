// Unit tests of linea::fdm: bar network, equilibrium, constraints, solver and support test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/bspline/bspline_surface.h"
#include "core/error.h"
#include "core/fdm/bar_network.h"
#include "core/fdm/constraints.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/influence.h"
#include "core/fdm/solver.h"

namespace {

using linea::Error;
using linea::Status;
using linea::bspline::BSplineSurface;
using namespace linea::fdm;

const double kPi = 3.14159265358979323846;

// A planar count x count net on z = 0 over [0, 1]², clamped uniform knots.
BSplineSurface flat_patch(int count, int degree) {
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      points.push_back(
          {static_cast<double>(i) / (count - 1), static_cast<double>(j) / (count - 1), 0.0});
    }
  }
  return BSplineSurface::uniform(degree, degree, count, count, points);
}

// The message of the Error `f` throws, after checking its status.
template <class F>
std::string error_message(F&& f, Status expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no linea::Error thrown";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double dot(const Vec3& a, const Vec3& b) {
  return linea::subdiv::dot(a, b);
}

Vec3 unit(const Vec3& a) {
  return linea::subdiv::normalized(a);
}

Eigen::MatrixXd random_matrix(int rows, int cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) m(r, c) = d(rng);
  }
  return m;
}

// Dense Dl and Df built straight from the bar list, independently of the
// sparse assembly: the reference the sparse solve must reproduce.
struct DenseSystem {
  Eigen::MatrixXd dl;
  Eigen::MatrixXd df;
};

DenseSystem dense_system(const BarNetwork& net) {
  const std::vector<int> free = net.free_nodes();
  const std::vector<int> fixed = net.fixed_nodes();
  std::vector<int> free_col(static_cast<std::size_t>(net.node_count()), -1);
  std::vector<int> fixed_col(static_cast<std::size_t>(net.node_count()), -1);
  for (std::size_t a = 0; a < free.size(); ++a)
    free_col[static_cast<std::size_t>(free[a])] = static_cast<int>(a);
  for (std::size_t a = 0; a < fixed.size(); ++a)
    fixed_col[static_cast<std::size_t>(fixed[a])] = static_cast<int>(a);
  const int nb = net.bar_count();
  Eigen::MatrixXd cl = Eigen::MatrixXd::Zero(nb, static_cast<int>(free.size()));
  Eigen::MatrixXd cf = Eigen::MatrixXd::Zero(nb, static_cast<int>(fixed.size()));
  for (int b = 0; b < nb; ++b) {
    const Bar& bar = net.bars()[static_cast<std::size_t>(b)];
    const int ends[2] = {bar.first, bar.second};
    const double sign[2] = {1.0, -1.0};
    for (int e = 0; e < 2; ++e) {
      const auto k = static_cast<std::size_t>(ends[e]);
      if (free_col[k] >= 0) cl(b, free_col[k]) = sign[e];
      if (fixed_col[k] >= 0) cf(b, fixed_col[k]) = sign[e];
    }
  }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(net.force_densities().data(), nb);
  return {cl.transpose() * q.asDiagonal() * cl, cl.transpose() * q.asDiagonal() * cf};
}

// ---------------------------------------------------------------- network

TEST(BarNetwork, CountsBarsOfEachTopology) {
  const BarNetwork grid(4, 5);
  EXPECT_EQ(grid.bar_count(), 4 * 4 + 5 * 3);
  const BarNetwork diag(4, 5, Topology::diagonals);
  EXPECT_EQ(diag.bar_count(), 31 + 2 * 3 * 4);
  const BarNetwork all(4, 5, Topology::diagonals | Topology::second_neighbours);
  EXPECT_EQ(all.bar_count(), 31 + 24 + 4 * 3 + 5 * 2);
  for (const Bar& b : all.bars()) EXPECT_LT(b.first, b.second);
  for (double q : all.force_densities()) EXPECT_EQ(q, 1.0);
}

TEST(BarNetwork, BranchNodeMatrixSplitsIntoFreeAndFixedColumns) {
  BarNetwork net(3, 4, Topology::diagonals);
  net.fix_border();
  EXPECT_EQ(net.free_nodes(), (std::vector<int>{5, 6}));
  const Eigen::MatrixXd c = Eigen::MatrixXd(net.branch_node_matrix());
  ASSERT_EQ(c.rows(), net.bar_count());
  ASSERT_EQ(c.cols(), 12);
  EXPECT_EQ(c.rowwise().sum().cwiseAbs().maxCoeff(), 0.0);  // +1 and -1 per bar
  const Eigen::MatrixXd cl = Eigen::MatrixXd(net.free_columns());
  const Eigen::MatrixXd cf = Eigen::MatrixXd(net.fixed_columns());
  EXPECT_EQ(cl.cols(), 2);
  EXPECT_EQ(cf.cols(), 10);
  EXPECT_EQ(cl.col(0), c.col(5));
  EXPECT_EQ(cl.col(1), c.col(6));
  EXPECT_EQ(cf.col(0), c.col(0));
  EXPECT_EQ(cf.col(9), c.col(11));
}

TEST(BarNetwork, ValidatesForceDensitiesAndFlags) {
  BarNetwork net(3, 3);
  std::string m =
      error_message([&] { net.set_uniform_force_density(0.0); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "force_density: 0")) << m;
  std::vector<double> q(static_cast<std::size_t>(net.bar_count()), 2.0);
  q[3] = std::nan("");
  m = error_message([&] { net.set_force_densities(q); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "force_densities: bar 3")) << m;
  EXPECT_TRUE(contains(m, "nan")) << m;
  q[3] = -1.0;
  m = error_message([&] { net.set_force_densities(q); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "q = -1")) << m;
  m = error_message([&] { net.set_force_densities({1.0, 2.0}); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "2 values given for 12 bars")) << m;
  m = error_message([&] { net.set_fixed(9); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "node: 9")) << m;
  m = error_message([&] { net.set_fixed(std::vector<bool>(4, true)); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "fixed: 4 flags given for 9 nodes")) << m;
  error_message([] { BarNetwork(0, 3); }, Status::invalid_argument);
  q[3] = 0.5;
  net.set_force_densities(q);
  EXPECT_EQ(net.force_densities()[3], 0.5);
}

// ------------------------------------------------------------ equilibrium

TEST(Equilibrium, MatchesADenseSolveOfTheSameSystem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> density(0.5, 2.0);
  BarNetwork net(6, 5, Topology::diagonals | Topology::second_neighbours);
  std::vector<double> q(static_cast<std::size_t>(net.bar_count()));
  for (double& x : q) x = density(rng);
  net.set_force_densities(q);
  net.fix_border();
  net.set_fixed(net.index(2, 2));

  const Equilibrium eq(net);
  ASSERT_EQ(eq.free_count(), 11);  // 4 x 3 interior minus one
  const DenseSystem dense = dense_system(net);
  EXPECT_LT((Eigen::MatrixXd(eq.dl()) - dense.dl).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((Eigen::MatrixXd(eq.df()) - dense.df).cwiseAbs().maxCoeff(), 1e-15);

  const Eigen::MatrixXd f = random_matrix(eq.free_count(), 3, rng);
  const Eigen::MatrixXd xf = random_matrix(eq.fixed_count(), 3, rng);
  const Eigen::MatrixXd xl = eq.free_positions(f, xf);
  const Eigen::MatrixXd reference = dense.dl.ldlt().solve(f - dense.df * xf);
  EXPECT_LT((xl - reference).cwiseAbs().maxCoeff(), 1e-12);
  // forces_for is the inverse map.
  EXPECT_LT((eq.forces_for(xl, xf) - f).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(eq.factorization_count(), 1);
}

TEST(Equilibrium, FreeNodesOfAPlanarlyFixedNetStayOnThePlane) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  BarNetwork net(9, 7, Topology::diagonals);
  net.fix_border();
  const Equilibrium eq(net);
  // Plane through m with normal n; fixed nodes anywhere on it.
  const Vec3 n = unit({0.3, -0.5, 0.8});
  const Vec3 e1 = unit(linea::subdiv::cross(n, {1.0, 0.0, 0.0}));
  const Vec3 e2 = linea::subdiv::cross(n, e1);
  const Vec3 m{0.2, 0.1, -0.4};
  std::vector<Vec3> points(static_cast<std::size_t>(net.node_count()));
  for (Vec3& p : points) {
    const double a = 3.0 * d(rng);
    const double b = 3.0 * d(rng);
    for (std::size_t c = 0; c < 3; ++c) p[c] = m[c] + a * e1[c] + b * e2[c];
  }
  const Eigen::MatrixXd xl =
      eq.free_positions(Eigen::MatrixXd::Zero(eq.free_count(), 3), eq.gather_fixed(points));
  for (Eigen::Index a = 0; a < xl.rows(); ++a) {
    const Vec3 p{xl(a, 0) - m[0], xl(a, 1) - m[1], xl(a, 2) - m[2]};
    EXPECT_NEAR(dot(p, n), 0.0, 1e-12);
  }
}

TEST(Equilibrium, UniformGridWithoutForcesIsTheDiscreteHarmonicInterpolant) {
  std::mt19937 rng(3);
  BarNetwork net(8, 6);
  net.fix_border();
  const Equilibrium eq(net);
  std::vector<Vec3> points(static_cast<std::size_t>(net.node_count()));
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (Vec3& p : points) p = {d(rng), d(rng), d(rng)};
  const Eigen::MatrixXd xf = eq.gather_fixed(points);
  const Eigen::MatrixXd xl = eq.free_positions(Eigen::MatrixXd::Zero(eq.free_count(), 3), xf);
  const std::vector<Vec3> solved = eq.scatter_free(points, xl);

  // Every free node is the mean of its four grid neighbours...
  for (int node : eq.free_nodes()) {
    const int i = node / 6;
    const int j = node % 6;
    for (std::size_t c = 0; c < 3; ++c) {
      const double mean = 0.25 * (solved[static_cast<std::size_t>(net.index(i - 1, j))][c] +
                                  solved[static_cast<std::size_t>(net.index(i + 1, j))][c] +
                                  solved[static_cast<std::size_t>(net.index(i, j - 1))][c] +
                                  solved[static_cast<std::size_t>(net.index(i, j + 1))][c]);
      EXPECT_NEAR(solved[static_cast<std::size_t>(node)][c], mean, 1e-12);
    }
  }
  // ... and the dense solve of the same system agrees.
  const DenseSystem dense = dense_system(net);
  const Eigen::MatrixXd reference = dense.dl.ldlt().solve(-dense.df * xf);
  EXPECT_LT((xl - reference).cwiseAbs().maxCoeff(), 1e-12);
  // Fixed nodes are copied, not recomputed.
  for (int node : eq.fixed_nodes()) {
    EXPECT_EQ(solved[static_cast<std::size_t>(node)], points[static_cast<std::size_t>(node)]);
  }
}

TEST(Equilibrium, ReportsFreeNodesWithoutAPathToAFixedNode) {
  BarNetwork net(3, 3);
  std::string m = error_message([&] { Equilibrium eq(net); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "network: 9 free nodes")) << m;
  EXPECT_TRUE(contains(m, "node 0 (i = 0, j = 0)")) << m;
  EXPECT_TRUE(contains(m, "no path of bars to a fixed node")) << m;
  EXPECT_TRUE(contains(m, "and 3 more")) << m;
  // One fixed node anchors the whole connected net.
  net.set_fixed(4);
  const Equilibrium eq(net);
  EXPECT_EQ(eq.free_count(), 8);
  // A single row of nodes is a chain: one fixed end anchors it.
  BarNetwork line(1, 3);
  line.set_fixed(0);
  EXPECT_EQ(Equilibrium(line).free_count(), 2);
}

// ------------------------------------------------------------ constraints

TEST(Constraints, LinearisationIsExactForTheCurrentNet) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  std::vector<Vec3> points = flat_patch(6, 3).control_points();
  for (Vec3& p : points) p[2] = d(rng);
  const BSplineSurface s = BSplineSurface::uniform(3, 3, 6, 6, points);
  ConstraintSet set;
  set.add_position(0.3, 0.6, {0.1, 0.2, 0.3});
  set.add_on_plane(0.7, 0.2, {{0.0, 0.0, 0.1}, {0.0, 1.0, 2.0}});
  set.add_plane_distance(0.5, 0.5, {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}, 0.25);
  set.add_tangency(0.25, 0.75, {{}, {1.0, 1.0, 1.0}}, "tip");
  ASSERT_EQ(set.row_count(), 7);
  EXPECT_EQ(set.first_row(3), 5);
  EXPECT_EQ(set.constraint_of_row(6), 3);

  const Linearisation lin = set.linearise(s);
  ASSERT_EQ(lin.jacobian.rows(), 7);
  ASSERT_EQ(lin.jacobian.cols(), 3 * 36);
  // G(x) = J x − b: J x − G is the same constant b for any net.
  Eigen::VectorXd x(3 * 36);
  for (int k = 0; k < 36; ++k) {
    for (int c = 0; c < 3; ++c)
      x(3 * k + c) = points[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)];
  }
  const auto sp = s.evaluate(0.3, 0.6);
  EXPECT_NEAR(lin.residuals(0), sp.position[0] - 0.1, 1e-15);
  EXPECT_NEAR(lin.residuals(2), sp.position[2] - 0.3, 1e-15);
  const Vec3 n1 = unit({0.0, 1.0, 2.0});
  const Vec3 p1 = s.point(0.7, 0.2);
  EXPECT_NEAR(lin.residuals(3), dot({p1[0], p1[1], p1[2] - 0.1}, n1), 1e-15);
  EXPECT_NEAR(lin.residuals(4), s.point(0.5, 0.5)[2] - 0.25, 1e-15);
  const auto tp = s.evaluate(0.25, 0.75);
  const Vec3 n3 = unit({1.0, 1.0, 1.0});
  EXPECT_NEAR(lin.residuals(5), dot(tp.du, n3), 1e-13);
  EXPECT_NEAR(lin.residuals(6), dot(tp.dv, n3), 1e-13);
  const Eigen::VectorXd b = lin.jacobian * x - lin.residuals;
  EXPECT_NEAR(b(4), 0.25, 1e-15);
  EXPECT_NEAR(b(5), 0.0, 1e-13);

  EXPECT_EQ(set.describe(3), "constraint 3 'tip' (tangency at (u, v) = (0.25, 0.75))");
  EXPECT_EQ(set.describe_row(2), "constraint 0 (position at (u, v) = (0.3, 0.6)), row z");
}

TEST(Constraints, ValidatesInputs) {
  ConstraintSet set;
  std::string m =
      error_message([&] { set.add_position(std::nan(""), 0.5, {}); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "constraint 0 (position): (u, v) = (nan, 0.5)")) << m;
  m = error_message(
      [&] {
        set.add_tangency(0.5, 0.5, {{}, {0.0, 0.0, 0.0}});
      },
      Status::invalid_argument);
  EXPECT_TRUE(contains(m, "normal is the zero vector")) << m;
  EXPECT_TRUE(set.empty());
  set.add_position(1.5, 0.5, {});
  m = error_message([&] { set.linearise(flat_patch(5, 3)); }, Status::out_of_range);
  EXPECT_TRUE(contains(m, "constraint 0 (position at (u, v) = (1.5, 0.5)): u: 1.5")) << m;
}

// ----------------------------------------------------------------- solver

struct Patch {
  BSplineSurface surface;
  BarNetwork network;
};

// The seed-like test case: a flat degree-3 patch, two border rows fixed
// (position and tangency along the boundary stay).
Patch flat_case(int count = 10, Topology topology = Topology::grid) {
  Patch patch{flat_patch(count, 3), BarNetwork(count, count, topology)};
  patch.network.fix_border(2);
  return patch;
}

void expect_fixed_untouched(const Equilibrium& eq, const std::vector<Vec3>& before,
                            const std::vector<Vec3>& after) {
  ASSERT_EQ(before.size(), after.size());
  for (int node : eq.fixed_nodes()) {
    const auto k = static_cast<std::size_t>(node);
    EXPECT_EQ(before[k], after[k]) << "fixed node " << node << " moved";
  }
}

TEST(Solver, PullsTheCentreUpSymmetrically) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  const Vec3 p0 = patch.surface.point(0.5, 0.5);
  ConstraintSet set;
  set.add_position(0.5, 0.5, {p0[0], p0[1], 0.1});
  const SolveResult r = solve(eq, patch.surface, set);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  const BSplineSurface deformed = patch.surface.with_control_points(r.control_points);
  const Vec3 p = deformed.point(0.5, 0.5);
  EXPECT_NEAR(p[0], p0[0], 1e-10);
  EXPECT_NEAR(p[1], p0[1], 1e-10);
  EXPECT_NEAR(p[2], 0.1, 1e-10);
  EXPECT_LT(r.residual_norm, 1e-10);
  ASSERT_EQ(r.constraint_residuals.size(), 1u);
  EXPECT_LT(r.constraint_residuals[0], 1e-10);
  expect_fixed_untouched(eq, patch.surface.control_points(), r.control_points);
  EXPECT_GT(r.max_free_change, 0.1);  // the control points move further than the surface point

  // Mirror symmetries i -> 9 - i, j -> 9 - j and the swap i <-> j.
  const auto& x = r.control_points;
  auto at = [&](int i, int j) { return x[static_cast<std::size_t>(i * 10 + j)]; };
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      EXPECT_NEAR(at(i, j)[2], at(9 - i, j)[2], 1e-12);
      EXPECT_NEAR(at(i, j)[2], at(i, 9 - j)[2], 1e-12);
      EXPECT_NEAR(at(i, j)[2], at(j, i)[2], 1e-12);
      EXPECT_NEAR(at(i, j)[0] - 0.5, 0.5 - at(9 - i, j)[0], 1e-12);
      EXPECT_NEAR(at(i, j)[0], at(j, i)[1], 1e-12);
    }
  }
  // A pull upwards lifts every free node (a membrane under tension).
  for (int node : eq.free_nodes()) EXPECT_GT(x[static_cast<std::size_t>(node)][2], 0.0);
}

// ΔF = −Jᵀ (J Jᵀ)⁻¹ G with J = (∂G/∂xl) Dl⁻¹, all dense: the solver's
// compressed QR route must give the same forces.
void expect_dense_minimum_norm(const Patch& patch, const ConstraintSet& set) {
  const Equilibrium eq(patch.network);
  const SolveResult r = solve(eq, patch.surface, set);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);

  const Linearisation lin = set.linearise(patch.surface);
  const int nl = eq.free_count();
  const Eigen::MatrixXd dl_inv =
      Eigen::MatrixXd(eq.dl()).inverse();  // fine at this size, in a test
  const Eigen::MatrixXd jx = Eigen::MatrixXd(lin.jacobian);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(set.row_count(), 3 * nl);
  for (int a = 0; a < nl; ++a) {
    for (int b = 0; b < nl; ++b) {
      for (int c = 0; c < 3; ++c) {
        j.col(3 * a + c) +=
            jx.col(3 * eq.free_nodes()[static_cast<std::size_t>(b)] + c) * dl_inv(b, a);
      }
    }
  }
  const Eigen::VectorXd df_ref = -j.transpose() * (j * j.transpose()).ldlt().solve(lin.residuals);
  const Eigen::MatrixXd f0 = eq.forces_for(eq.gather_free(patch.surface.control_points()),
                                           eq.gather_fixed(patch.surface.control_points()));
  const Eigen::MatrixXd df = r.forces - f0;
  const double scale = df_ref.cwiseAbs().maxCoeff();
  for (int a = 0; a < nl; ++a) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(df(a, c), df_ref(3 * a + c), 1e-9 * scale);
  }
}

TEST(Solver, MatchesTheDenseMinimumNormFormula) {
  ConstraintSet set;
  set.add_position(0.45, 0.5, {0.45, 0.52, 0.05});
  set.add_tangency(0.45, 0.5, {{}, {0.2, 0.1, 1.0}});
  set.add_plane_distance(0.7, 0.3, {{}, {0.0, 0.3, 1.0}}, 0.01);
  expect_dense_minimum_norm(flat_case(7, Topology::diagonals), set);
}

TEST(Solver, MatchesTheDenseFormulaWithMoreBasisColumnsThanFreeNodes) {
  // 9 free nodes, 10 tangency constraints: 20 basis columns (β, γ each)
  // but only 9 independent directions per coordinate.
  Patch patch{flat_patch(5, 3), BarNetwork(5, 5)};
  patch.network.fix_border(1);
  ConstraintSet set;
  for (int k = 0; k < 10; ++k) {
    const double t = k / 9.0;
    set.add_tangency(0.15 + 0.7 * t, 0.2 + 0.6 * std::sin(3.0 * t),
                     {{}, {std::cos(5.0 * t), std::sin(5.0 * t), 1.5}});
  }
  ASSERT_EQ(set.row_count(), 20);
  expect_dense_minimum_norm(patch, set);
}

TEST(Solver, TangencyKeepsTheSurfaceInThePlaneDirections) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  const Vec3 n = unit({0.3, -0.2, 1.0});
  const Vec3 target{0.45, 0.55, 0.08};
  ConstraintSet set;
  set.add_position(0.45, 0.55, target);
  set.add_tangency(0.45, 0.55, {target, n});
  const SolveResult r = solve(eq, patch.surface, set);
  ASSERT_TRUE(r.converged);
  const auto sp = patch.surface.with_control_points(r.control_points).evaluate(0.45, 0.55);
  EXPECT_NEAR(dot(sp.du, n), 0.0, 1e-10);
  EXPECT_NEAR(dot(sp.dv, n), 0.0, 1e-10);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(sp.position[c], target[c], 1e-10);
  expect_fixed_untouched(eq, patch.surface.control_points(), r.control_points);
}

TEST(Solver, DistanceToAPlaneAndOnAPlane) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  set.add_plane_distance(0.4, 0.6, {{0.0, 0.0, 0.02}, {0.0, 0.0, 2.0}}, 0.05);
  const Plane tilted{{0.5, 0.5, 0.05}, {0.1, 0.1, 1.0}};
  set.add_on_plane(0.6, 0.4, tilted);
  const SolveResult r = solve(eq, patch.surface, set);
  ASSERT_TRUE(r.converged);
  const BSplineSurface s = patch.surface.with_control_points(r.control_points);
  EXPECT_NEAR(s.point(0.4, 0.6)[2], 0.07, 1e-10);
  const Vec3 p = s.point(0.6, 0.4);
  const Vec3 n = unit(tilted.normal);
  EXPECT_NEAR(dot({p[0] - 0.5, p[1] - 0.5, p[2] - 0.05}, n), 0.0, 1e-10);
  // One scalar row each: the minimum change moves nothing sideways
  // for the z-plane constraint, so x, y of its point barely move.
  EXPECT_LT(r.constraint_residuals[0], 1e-10);
  EXPECT_LT(r.constraint_residuals[1], 1e-10);
}

TEST(Solver, ALineOfEightPositionConstraints) {
  const Patch patch = flat_case(12);
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  std::vector<std::array<double, 2>> uv;
  std::vector<Vec3> targets;
  for (int k = 0; k < 8; ++k) {
    const double t = k / 7.0;
    const double u = 0.3 + 0.4 * t;
    const double v = 0.35 + 0.3 * t;  // slanted against the parameter lines
    const Vec3 p0 = patch.surface.point(u, v);
    const Vec3 target{p0[0], p0[1], 0.02 + 0.04 * std::sin(kPi * t)};
    set.add_position(u, v, target, "line point " + std::to_string(k));
    uv.push_back({u, v});
    targets.push_back(target);
  }
  const SolveResult r = solve(eq, patch.surface, set);
  ASSERT_TRUE(r.converged);
  const BSplineSurface s = patch.surface.with_control_points(r.control_points);
  for (std::size_t k = 0; k < 8; ++k) {
    const Vec3 p = s.point(uv[k][0], uv[k][1]);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(p[c], targets[k][c], 1e-10) << "point " << k;
  }
  expect_fixed_untouched(eq, patch.surface.control_points(), r.control_points);
}

TEST(Solver, RejectsTheSameConstraintTwiceAsRedundant) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.1});
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.1});
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "rank 3")) << m;
  EXPECT_TRUE(contains(m,
                       "constraint 1 (position at (u, v) = (0.5, 0.5)) is redundant with "
                       "constraint 0 (position at (u, v) = (0.5, 0.5))"))
      << m;
}

TEST(Solver, RejectsTwoTargetsForOnePointAsConflicting) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.1}, "high");
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.2}, "low");
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m,
                       "constraint 1 'low' (position at (u, v) = (0.5, 0.5)) conflicts with "
                       "constraint 0 'high'"))
      << m;
  EXPECT_TRUE(contains(m, "mismatch 0.1")) << m;
}

TEST(Solver, RejectsADistanceThatContradictsAPosition) {
  // Dependent through different kinds: z = 0.1 by position, z = 0.3 by plane distance.
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.1});
  set.add_plane_distance(0.5, 0.5, {{}, {0.0, 0.0, 1.0}}, 0.3);
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "conflicts with")) << m;
  EXPECT_TRUE(contains(m, "constraint 0")) << m;
  EXPECT_TRUE(contains(m, "constraint 1")) << m;
}

TEST(Solver, RejectsMoreConstraintRowsThanFreeUnknowns) {
  Patch patch{flat_patch(5, 3), BarNetwork(5, 5)};
  patch.network.fix_border(1);  // 3 x 3 free nodes: 27 unknowns
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  for (int k = 0; k < 10; ++k) set.add_position(0.1 + 0.08 * k, 0.5, {0.0, 0.0, 0.1});
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m,
                       "over-constrained: 30 constraint equations (10 constraints) but only 27 "
                       "free unknowns (9 free control points x 3)"))
      << m;
}

TEST(Solver, RejectsAConstraintOnFixedControlPointsOnly) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  ConstraintSet set;
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.1});
  // At the corner only node (0, 0) has a non-zero basis function.
  set.add_position(0.0, 0.0, {0.0, 0.0, 0.1}, "corner");
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m,
                       "constraint 1 'corner' (position at (u, v) = (0, 0)) depends only on "
                       "fixed control points"))
      << m;
}

TEST(Solver, NoConstraintsChangeNothing) {
  const Patch patch = flat_case();
  const Equilibrium eq(patch.network);
  const SolveResult r = solve(eq, patch.surface, ConstraintSet{});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.control_points, patch.surface.control_points());
  EXPECT_EQ(r.max_free_change, 0.0);
}

TEST(Solver, AllNodesFixedMeansNothingCanMove) {
  Patch patch{flat_patch(5, 3), BarNetwork(5, 5)};
  patch.network.set_fixed(std::vector<bool>(25, true));
  const Equilibrium eq(patch.network);
  EXPECT_EQ(eq.factorization_count(), 0);
  EXPECT_EQ(solve(eq, patch.surface, ConstraintSet{}).control_points,
            patch.surface.control_points());
  ConstraintSet set;
  set.add_on_plane(0.5, 0.5, {{0.0, 0.0, 0.1}, {0.0, 0.0, 1.0}});
  const std::string m =
      error_message([&] { solve(eq, patch.surface, set); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m,
                       "over-constrained: 1 constraint equation (1 constraint) but only 0 free "
                       "unknowns (0 free control points x 3)"))
      << m;
}

TEST(Solver, RationalSurfacesAreLinearInTheirControlPointsToo) {
  const BSplineSurface flat = flat_patch(8, 3);
  std::vector<double> weights(64, 1.0);
  for (int k = 0; k < 64; ++k)
    weights[static_cast<std::size_t>(k)] = 1.0 + 0.5 * ((k * 7) % 5) / 4.0;
  const BSplineSurface s = BSplineSurface::uniform(3, 3, 8, 8, flat.control_points(), weights);
  BarNetwork net(8, 8);
  net.fix_border(2);
  const Equilibrium eq(net);
  ConstraintSet set;
  const Vec3 target{0.4, 0.55, 0.07};
  set.add_position(0.45, 0.5, target);
  set.add_tangency(0.45, 0.5, {{}, {0.1, 0.0, 1.0}});
  const SolveResult r = solve(eq, s, set);
  ASSERT_TRUE(r.converged);
  const auto sp = s.with_control_points(r.control_points).evaluate(0.45, 0.5);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(sp.position[c], target[c], 1e-10);
  EXPECT_NEAR(dot(sp.du, unit({0.1, 0.0, 1.0})), 0.0, 1e-10);
  EXPECT_NEAR(dot(sp.dv, unit({0.1, 0.0, 1.0})), 0.0, 1e-10);
}

TEST(Solver, OneFactorServesSeveralSolves) {
  const Patch patch = flat_case(10, Topology::diagonals | Topology::second_neighbours);
  const Equilibrium eq(patch.network);
  ConstraintSet first;
  first.add_position(0.5, 0.5, {0.5, 0.5, 0.1});
  ConstraintSet second;
  second.add_plane_distance(0.35, 0.6, {{}, {0.0, 0.0, 1.0}}, -0.04);
  second.add_tangency(0.35, 0.6, {{}, {0.0, 0.0, 1.0}});
  const SolveResult a = solve(eq, patch.surface, first);
  const SolveResult b = solve(eq, patch.surface, second);
  EXPECT_EQ(eq.factorization_count(), 1);
  EXPECT_NEAR(patch.surface.with_control_points(a.control_points).point(0.5, 0.5)[2], 0.1, 1e-10);
  const auto sp = patch.surface.with_control_points(b.control_points).evaluate(0.35, 0.6);
  EXPECT_NEAR(sp.position[2], -0.04, 1e-10);
  EXPECT_NEAR(sp.du[2], 0.0, 1e-10);
  EXPECT_NEAR(sp.dv[2], 0.0, 1e-10);
  // The second solve did not inherit anything from the first: a fresh
  // equilibrium gives the very same net.
  const Equilibrium fresh(patch.network);
  EXPECT_EQ(solve(fresh, patch.surface, second).control_points, b.control_points);
  // And solving a deformed surface again with its own constraint is a no-op.
  const SolveResult again = solve(eq, patch.surface.with_control_points(a.control_points), first);
  EXPECT_EQ(again.iterations, 0);
}

TEST(Solver, RejectsAMismatchedNetAndBadOptions) {
  const Patch patch = flat_case();
  BarNetwork small(5, 5);
  small.fix_border();
  const Equilibrium eq(small);
  std::string m =
      error_message([&] { solve(eq, patch.surface, ConstraintSet{}); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "surface: its 10 x 10 control net does not match the 5 x 5 bar network"))
      << m;
  const Equilibrium right(patch.network);
  SolveOptions o;
  o.max_iterations = 0;
  m = error_message([&] { solve(right, patch.surface, ConstraintSet{}, o); },
                    Status::invalid_argument);
  EXPECT_TRUE(contains(m, "options: max_iterations 0")) << m;
}

// -------------------------------------------------------------- influence

// Degree 3, 10 x 10: U = V = {0,0,0,0, 1/7, ..., 6/7, 1,1,1,1}; basis
// function i is non-zero on (u_i, u_{i+4}), so on the first span [0, 1/7)
// only i = 0..3 are, on [1/7, 2/7) i = 1..4.
TEST(Influence, CornerAreaFreesExactlyTheSupportingControlPoints) {
  const BSplineSurface s = flat_patch(10, 3);
  // Samples inside the first knot cell.
  std::vector<ParamPoint> samples;
  for (int a = 0; a <= 4; ++a) {
    for (int b = 0; b <= 4; ++b) samples.push_back({0.02 + 0.025 * a, 0.01 + 0.025 * b});
  }
  std::vector<bool> fixed = fixed_outside_samples(s, samples);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      EXPECT_EQ(fixed[static_cast<std::size_t>(s.index(i, j))], !(i <= 3 && j <= 3))
          << i << ", " << j;
    }
  }

  // A triangle reaching into the second span in u and in v, but never into
  // the cell [1/7, 2/7)²: u + v <= 0.22 < 2/7.
  const std::vector<ParamPoint> triangle{{0.02, 0.02}, {0.2, 0.02}, {0.02, 0.2}};
  fixed = fixed_outside_polygon(s, triangle);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const bool free = (i <= 4 && j <= 3) || (i <= 3 && j <= 4);
      EXPECT_EQ(fixed[static_cast<std::size_t>(s.index(i, j))], !free) << i << ", " << j;
    }
  }
  // The same by dense sampling agrees with the exact test here.
  EXPECT_EQ(fixed_outside_samples(s, sample_polygon(s, triangle, 16)), fixed);

  // A polygon enclosing a support completely, with no vertex in it.
  const std::vector<ParamPoint> big{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  for (bool f : fixed_outside_polygon(s, big)) EXPECT_FALSE(f);
}

// A small area inside the net: the supports beside its bounding box stay
// fixed, and those ending exactly on its border (a knot) as well.
TEST(Influence, SmallInnerAreaFreesOnlyTheSupportsOverIt) {
  const BSplineSurface s = flat_patch(10, 3);
  // u in the span [knot 5, knot 6), v across [knot 6, knot 8).
  const std::vector<ParamPoint> square{{0.3, 0.5}, {0.4, 0.5}, {0.4, 0.6}, {0.3, 0.6}};
  std::vector<bool> fixed = fixed_outside_polygon(s, square);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const bool free = i >= 2 && i <= 5 && j >= 3 && j <= 7;
      EXPECT_EQ(fixed[static_cast<std::size_t>(s.index(i, j))], !free) << i << ", " << j;
    }
  }
  // The cell [knot 5, knot 6] x [knot 6, knot 7] itself: supports that end
  // or start on its sides do not meet it (open supports).
  const double u0 = s.knots_u()[5], u1 = s.knots_u()[6];
  const double v0 = s.knots_v()[6], v1 = s.knots_v()[7];
  const std::vector<ParamPoint> cell{{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  fixed = fixed_outside_polygon(s, cell);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const bool free = i >= 2 && i <= 5 && j >= 3 && j <= 6;
      EXPECT_EQ(fixed[static_cast<std::size_t>(s.index(i, j))], !free) << i << ", " << j;
    }
  }
  // The same as dense sampling of the area finds.
  EXPECT_EQ(fixed_outside_samples(s, sample_polygon(s, square, 16)),
            fixed_outside_polygon(s, square));
}

TEST(Influence, ThresholdFixesControlPointsOfNegligibleInfluence) {
  const BSplineSurface s = flat_patch(10, 3);
  std::vector<ParamPoint> samples;
  for (int a = 0; a <= 10; ++a) {
    for (int b = 0; b <= 10; ++b) samples.push_back({0.005 * a, 0.005 * b});  // [0, 0.05]²
  }
  const std::vector<double> influence = max_influence(s, samples);
  // On the first span N_3(u) = u³ / (u4 u5 u6) = (343 / 6) u³; its max over
  // [0, 0.05] times max N_0(v) = N_0(0) = 1.
  EXPECT_NEAR(influence[static_cast<std::size_t>(s.index(3, 0))], 343.0 / 6.0 * 0.05 * 0.05 * 0.05,
              1e-14);
  EXPECT_EQ(influence[static_cast<std::size_t>(s.index(0, 0))], 1.0);
  EXPECT_EQ(influence[static_cast<std::size_t>(s.index(4, 0))], 0.0);

  const std::vector<bool> binary = fixed_outside_samples(s, samples, 0.0);
  const std::vector<bool> refined = fixed_outside_samples(s, samples, 0.01);
  EXPECT_FALSE(binary[static_cast<std::size_t>(s.index(3, 0))]);
  EXPECT_TRUE(refined[static_cast<std::size_t>(s.index(3, 0))]);  // 0.00715 < 0.01
  EXPECT_FALSE(refined[static_cast<std::size_t>(s.index(0, 0))]);
  for (std::size_t k = 0; k < influence.size(); ++k) {
    EXPECT_EQ(refined[k], !(influence[k] > 0.01));
    if (!binary[k]) continue;
    EXPECT_TRUE(refined[k]);  // refining only ever fixes more
  }
  std::string m =
      error_message([&] { fixed_outside_samples(s, samples, 1.0); }, Status::invalid_argument);
  EXPECT_TRUE(contains(m, "threshold: 1")) << m;
  m = error_message(
      [&] {
        fixed_outside_polygon(s, {{0.1, 0.1}, {0.2, 0.1}});
      },
      Status::invalid_argument);
  EXPECT_TRUE(contains(m, "polygon: 2 vertices")) << m;
  m = error_message([&] { fixed_outside_samples(s, {{0.5, 1.5}}); }, Status::out_of_range);
  EXPECT_TRUE(contains(m, "samples[0]: v: 1.5")) << m;
}

TEST(Influence, FixedFlagsDriveASolveThatStaysInsideTheArea) {
  const BSplineSurface s = flat_patch(12, 3);
  // A square area in the middle: 9 spans of 1/9, u_i = (i - 3) / 9; the
  // supports (u_i, u_i+4) meeting (0.45, 0.55) are i = 4..7, whose union
  // is (1/9, 8/9).
  const std::vector<ParamPoint> area{{0.45, 0.45}, {0.55, 0.45}, {0.55, 0.55}, {0.45, 0.55}};
  BarNetwork net(12, 12);
  net.set_fixed(fixed_outside_polygon(s, area));
  const Equilibrium eq(net);
  EXPECT_EQ(eq.free_nodes(),
            (std::vector<int>{52, 53, 54, 55, 64, 65, 66, 67, 76, 77, 78, 79, 88, 89, 90, 91}));
  ConstraintSet set;
  set.add_position(0.5, 0.5, {0.5, 0.5, 0.05});
  const SolveResult r = solve(eq, s, set);
  ASSERT_TRUE(r.converged);
  const BSplineSurface d = s.with_control_points(r.control_points);
  // Outside the union of the free supports the surface has not moved at all.
  EXPECT_EQ(d.point(0.1, 0.5)[2], 0.0);
  EXPECT_EQ(d.point(0.5, 0.9)[2], 0.0);
  EXPECT_GT(d.point(0.2, 0.5)[2], 0.0);
  EXPECT_NEAR(d.point(0.5, 0.5)[2], 0.05, 1e-10);
}

// The factored form's W holds, column by column, each point's basis
// weights as basis_weights gives them (α; β and γ for a tangency).
TEST(ConstraintSet, WeightColumnsAreTheBasisWeightsOfEachPoint) {
  std::vector<double> weights(64, 1.0);
  for (int k = 0; k < 64; ++k) weights[static_cast<std::size_t>(k)] = 1.0 + 0.25 * (k % 3);
  const BSplineSurface s =
      BSplineSurface::uniform(3, 2, 8, 8, flat_patch(8, 3).control_points(), weights);
  ConstraintSet set;
  set.add_position(0.3, 0.6, {0.1, 0.2, 0.3});
  set.add_tangency(0.25, 0.75, {{}, {1.0, 1.0, 1.0}});
  set.add_on_plane(1.0, 0.0, {{0.0, 0.0, 0.1}, {0.0, 1.0, 2.0}});
  const Linearisation lin = set.linearise_factored(s);
  ASSERT_EQ(lin.weights.cols(), 4);
  const std::vector<std::pair<int, int>> column_of{{0, 0}, {1, 1}, {1, 2}, {2, 0}};
  const double at[3][2] = {{0.3, 0.6}, {0.25, 0.75}, {1.0, 0.0}};
  for (int c = 0; c < 4; ++c) {
    const auto [k, which] = column_of[static_cast<std::size_t>(c)];
    const linea::bspline::BasisWeights w = s.basis_weights(at[k][0], at[k][1]);
    const std::vector<double>& want = which == 0 ? w.alpha : which == 1 ? w.beta : w.gamma;
    Eigen::VectorXd dense = Eigen::VectorXd::Zero(64);
    for (std::size_t m = 0; m < w.indices.size(); ++m) dense(w.indices[m]) = want[m];
    EXPECT_EQ(lin.weights.col(c).nonZeros(), static_cast<Eigen::Index>(w.indices.size()));
    EXPECT_EQ(Eigen::VectorXd(lin.weights.col(c)), dense) << "column " << c;
  }
  EXPECT_EQ(lin.weight_of_row, (std::vector<int>{0, 0, 0, 1, 2, 3}));
}

}  // namespace
