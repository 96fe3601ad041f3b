// FDM speed: sparse vs dense Dl solves, the character-line solve and its growth with the net.
//
// Issue 4 asks for three figures, each against a baseline measured in the
// same run (printed at the end, not asserted: these machines are shared):
//  - the sparse solve of the equilibrium (Eigen's SimplicialLDLT, the
//    factor fdm::Equilibrium keeps) against a dense Cholesky (Eigen's LLT
//    and LDLT) of the same Dl, on 20 x 20 and 50 x 50 nets with every node
//    but the border free: factor + solve, and solve with a kept factor;
//  - the character-line solve (charline::apply_character_line, what the C
//    API runs) on a 50 x 50 degree-5 net with 40 constraint points to start
//    (10 on the target line, 30 on the limiting line), under 10 ms, with the
//    default options, with knot insertion off, and as one solve; and the
//    parts of the call (plan, Equilibrium, solve_adaptive, report);
//  - the growth of that call with the net: the same feature on 10 x 10 ...
//    80 x 80 nets, and the log-log slope of time against n (nodes), which
//    must be no worse than 1.3.
// Every case is timed around the call alone, by the wall clock (what Google
// Benchmark reports) and by this thread's CPU time (the summary gives both:
// on a busy machine the wall time includes waiting for a core).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "core/bspline/bspline_surface.h"
#include "core/charline/adaptive.h"
#include "core/charline/character_line.h"
#include "core/charline/feature.h"
#include "core/charline/report.h"
#include "core/fdm/bar_network.h"
#include "core/fdm/equilibrium.h"
#include "core/fdm/solver.h"

namespace {

using linea::bspline::BSplineSurface;
using linea::bspline::KnotVector;
using linea::curves::Polyline;
using linea::curves::Vec3;
namespace charline = linea::charline;
namespace fdm = linea::fdm;

constexpr double kPi = 3.14159265358979323846;
constexpr int kDegree = 5;
constexpr int kTargetPoints = 10;
constexpr int kLimitingPoints = 30;

bool quick() {
  return std::getenv("LINEA_BENCH_QUICK") != nullptr;
}
int iterations(int n) {
  return quick() ? 1 : n;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Wall-clock and this thread's CPU time from construction. On a shared
// machine the wall time includes waiting for a core; the CPU time does not.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = thread_cpu_seconds();
  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_seconds() const { return thread_cpu_seconds() - cpu; }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Milliseconds (wall, CPU) per case name, then per net size.
using Samples = std::map<std::string, std::map<int, std::vector<double>>>;
Samples& wall_samples() {
  static Samples all;
  return all;
}
Samples& cpu_samples() {
  static Samples all;
  return all;
}

void record(const std::string& name, int size, const Stopwatch& watch) {
  wall_samples()[name][size].push_back(watch.wall_seconds() * 1e3);
  cpu_samples()[name][size].push_back(watch.cpu_seconds() * 1e3);
}

double median_ms(const std::string& name, int size) {
  return median(wall_samples()[name][size]);
}
double median_cpu_ms(const std::string& name, int size) {
  return median(cpu_samples()[name][size]);
}

// Times `body` once per iteration (UseManualTime, the wall clock) and keeps the samples.
template <class Body>
void timed(benchmark::State& state, const std::string& name, int size, Body&& body) {
  for (auto _ : state) {
    const Stopwatch watch;
    body();
    state.SetIterationTime(watch.wall_seconds());
    record(name, size, watch);
  }
}

// ---------------------------------------------------------------- nets

// A planar degree-5 patch on z = 0 over [0, 1]² with its control points at
// the Greville abscissae (S(u, v) = (u, v, 0)), count x count points: the
// thesis's experiment (SPEC §3.8) at other net sizes.
BSplineSurface flat_patch(int count) {
  const KnotVector knots = KnotVector::clamped_uniform(kDegree, count);
  std::vector<double> greville(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int k = 1; k <= kDegree; ++k) sum += knots[static_cast<std::size_t>(i + k)];
    greville[static_cast<std::size_t>(i)] = sum / kDegree;
  }
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j)
      points.push_back(
          {greville[static_cast<std::size_t>(i)], greville[static_cast<std::size_t>(j)], 0.0});
  return BSplineSurface(knots, knots, points);
}

// The thesis's case: a slanted target line 0.05 above the plane inside a
// circular limiting line; 10 + 30 = 40 position constraint points to start
// with (the adaptive loop may add more; the summary prints how many).
charline::CharacterLineFeature feature() {
  charline::CharacterLineFeature f;
  charline::TargetLine target;
  target.target.points = {{0.3, 0.35, 0.05}, {0.7, 0.6, 0.05}};
  target.count = kTargetPoints;
  f.targets.push_back(target);
  Polyline circle;
  circle.closed = true;
  for (int k = 0; k < 30; ++k) {
    const double a = 2.0 * kPi * k / 30;
    circle.points.push_back({0.5 + 0.35 * std::cos(a), 0.5 + 0.35 * std::sin(a), 0.0});
  }
  f.limiting.line = circle;
  f.limiting.count = kLimitingPoints;
  return f;
}

// ------------------------------------------------- sparse vs dense solves

// An N x N grid network with every node but the border free: the largest
// Dl a net of that size gives ((N - 2)² free nodes), with the factor the
// Equilibrium keeps, the same Dl dense, and a right-hand side f − Df xf.
struct DlCase {
  explicit DlCase(int n) : network(make_network(n)), equilibrium(network) {
    dense = Eigen::MatrixXd(equilibrium.dl());
    const BSplineSurface patch = flat_patch(n);
    std::vector<Vec3> points = patch.control_points();
    for (Vec3& p : points) p[2] = 0.1 * std::sin(3.0 * p[0]) * std::cos(2.0 * p[1]);
    const Eigen::MatrixXd forces = Eigen::MatrixXd::Constant(equilibrium.free_count(), 3, 0.01);
    rhs = forces - equilibrium.df() * equilibrium.gather_fixed(points);
    llt.compute(dense);
    ldlt.compute(dense);
    // Both must solve the same system: compare them with the sparse solve.
    const Eigen::MatrixXd sparse = equilibrium.apply_inverse(rhs);
    const double scale = sparse.cwiseAbs().maxCoeff();
    llt_difference = (llt.solve(rhs) - sparse).cwiseAbs().maxCoeff() / scale;
    ldlt_difference = (ldlt.solve(rhs) - sparse).cwiseAbs().maxCoeff() / scale;
    if (!(llt_difference < 1e-9 && ldlt_difference < 1e-9)) {
      std::fprintf(stderr, "bench_fdm: the dense and sparse solves of the %d x %d net disagree\n",
                   n, n);
      std::exit(1);
    }
  }
  static fdm::BarNetwork make_network(int n) {
    fdm::BarNetwork net(n, n);
    net.fix_border(1);
    return net;
  }
  fdm::BarNetwork network;
  fdm::Equilibrium equilibrium;
  Eigen::MatrixXd dense;
  Eigen::MatrixXd rhs;  // nl x 3
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  double llt_difference = 0.0;  // max |dense - sparse| / max |sparse|
  double ldlt_difference = 0.0;
};

std::map<int, std::unique_ptr<DlCase>>& dl_cases() {
  static std::map<int, std::unique_ptr<DlCase>> cases;
  return cases;
}

DlCase& dl_case(int n) {
  auto& c = dl_cases()[n];
  if (!c) c = std::make_unique<DlCase>(n);
  return *c;
}

// Keeps the optimiser from dropping a result.
void keep(const Eigen::MatrixXd& m) {
  benchmark::DoNotOptimize(m.data()[0]);
}

void BM_sparse_factor_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "sparse factor+solve", n, [&] {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(c.equilibrium.dl());
    keep(factor.solve(c.rhs));
  });
  state.counters["free_nodes"] = c.equilibrium.free_count();
}

void BM_equilibrium_build_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "Equilibrium+solve", n, [&] {
    const fdm::Equilibrium eq(c.network);  // assembly, connectivity check, factor
    keep(eq.apply_inverse(c.rhs));
  });
}

void BM_dense_llt_factor_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "dense LLT factor+solve", n, [&] {
    const Eigen::LLT<Eigen::MatrixXd> factor(c.dense);
    keep(factor.solve(c.rhs));
  });
}

void BM_dense_ldlt_factor_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "dense LDLT factor+solve", n, [&] {
    const Eigen::LDLT<Eigen::MatrixXd> factor(c.dense);
    keep(factor.solve(c.rhs));
  });
}

void BM_sparse_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "sparse solve", n, [&] { keep(c.equilibrium.apply_inverse(c.rhs)); });
}

void BM_dense_llt_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "dense LLT solve", n, [&] { keep(c.llt.solve(c.rhs)); });
}

void BM_dense_ldlt_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DlCase& c = dl_case(n);
  timed(state, "dense LDLT solve", n, [&] { keep(c.ldlt.solve(c.rhs)); });
}

BENCHMARK(BM_sparse_factor_solve)
    ->Arg(20)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_equilibrium_build_solve)
    ->Arg(20)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_llt_factor_solve)
    ->Arg(20)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_llt_factor_solve)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(5))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_ldlt_factor_solve)
    ->Arg(20)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_ldlt_factor_solve)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(5))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_sparse_solve)
    ->Arg(20)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(1000))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_llt_solve)
    ->Arg(20)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dense_ldlt_solve)
    ->Arg(20)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(200))
    ->Unit(benchmark::kMicrosecond);

// ------------------------------------------------ the character-line solve

// What one apply_character_line call did, for the summary.
struct CallFacts {
  int free_nodes = 0;
  int constraints = 0;  // position + tangency constraint points at the end
  int added = 0;
  int steps = 0;
  int iterations = 0;
  int knots = 0;
  double target_deviation = 0.0;
  double limiting_deviation = 0.0;
  std::string stop;
};
// By case name, then net size.
std::map<std::string, std::map<int, CallFacts>>& facts() {
  static std::map<std::string, std::map<int, CallFacts>> all;
  return all;
}

const char* const kKnotsAuto = "apply_character_line, knots auto";
const char* const kKnotsOff = "apply_character_line, knots off";
const char* const kOneSolve = "apply_character_line, one solve (max_steps 0, knots off)";

// range(0): the net is N x N; range(1): 2 = the defaults (max_refinements
// 2, what the C API's knots_auto asks for), 0 = knots off (the adaptive loop
// on the given net alone), -1 = knots off and max_steps 0 (one solve of the
// 40 points and the measurement: the same work on every net).
void BM_charline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  const std::string name = mode > 0 ? kKnotsAuto : mode == 0 ? kKnotsOff : kOneSolve;
  const int refinements = mode > 0 ? 2 : 0;
  charline::AdaptiveOptions options;
  if (mode < 0) options.max_steps = 0;
  // With a scratch slot, as the surface of a C API handle has: the calls
  // after the first reuse the solver's buffers.
  BSplineSurface surface = flat_patch(n);
  surface.keep_scratch();
  const charline::CharacterLineFeature f = feature();
  std::optional<charline::CharacterLineResult> last;
  timed(state, name, n,
        [&] { last.emplace(charline::apply_character_line(surface, f, options, refinements)); });
  if (!last) return;
  CallFacts& facts_n = facts()[name][n];
  const charline::FeatureReport& r = last->report;
  facts_n.free_nodes = r.free_nodes;
  facts_n.constraints = 0;
  for (const charline::LineReport& line : r.lines)
    facts_n.constraints += line.position_constraints + line.tangency_constraints;
  facts_n.added = r.constraints_added;
  facts_n.steps = r.adaptive_steps;
  facts_n.iterations = r.solve_iterations;
  facts_n.knots = r.knots_added;
  facts_n.target_deviation = r.lines.front().relative_deviation;
  facts_n.limiting_deviation = r.lines.back().relative_deviation;
  facts_n.stop = charline::stop_reason_name(r.stop);
  state.counters["nodes"] = double(n) * n;
  state.counters["free_nodes"] = r.free_nodes;
  state.counters["constraints"] = facts_n.constraints;
}
BENCHMARK(BM_charline)
    ->ArgsProduct({{10, 20, 40, 50, 80}, {2, 0, -1}})
    ->UseManualTime()
    ->Iterations(iterations(10))
    ->Unit(benchmark::kMillisecond);

// The parts of apply_character_line on one net, each timed alone in the
// order the call runs them (no knot insertion happens on these nets, so
// one pass is the whole call), and inside solve_adaptive the solves and the
// deviation measurements it repeats.
std::string& parts_stop() {
  static std::string text;
  return text;
}

void BM_charline_parts(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BSplineSurface surface = flat_patch(n);
  const charline::CharacterLineFeature f = feature();
  const charline::AdaptiveOptions options;
  for (auto _ : state) {
    Stopwatch watch;
    charline::FeaturePlan plan = charline::plan_feature(surface, f);
    record("  plan_feature", n, watch);

    watch = Stopwatch();
    const fdm::Equilibrium eq(charline::build_network(surface, f, plan));
    record("  network + Equilibrium", n, watch);

    const charline::FeaturePlan planned = plan;
    watch = Stopwatch();
    const charline::AdaptiveResult adaptive = charline::solve_adaptive(eq, surface, plan, options);
    const double adaptive_s = watch.wall_seconds();
    record("  solve_adaptive", n, watch);
    parts_stop() = std::string(charline::stop_reason_name(adaptive.reason)) + " after " +
                   std::to_string(adaptive.steps_tried) + " insertion step(s), " +
                   std::to_string(adaptive.total_iterations) + " solver iterations, " +
                   std::to_string(eq.free_count()) + " free nodes: " + adaptive.message;

    const BSplineSurface deformed = surface.with_control_points(adaptive.solve.control_points);
    watch = Stopwatch();
    const charline::FeatureReport report = charline::make_report(deformed, plan, eq, adaptive, 0.0);
    record("  make_report", n, watch);
    benchmark::DoNotOptimize(report.gaussian_max);

    // Inside solve_adaptive: one fdm::solve of the first plan and of the
    // last, and one measurement of every line's deviation.
    watch = Stopwatch();
    const fdm::SolveResult first = fdm::solve(eq, surface, charline::build_constraints(planned));
    record("    fdm::solve, first plan", n, watch);
    watch = Stopwatch();
    const fdm::SolveResult final_solve = fdm::solve(eq, surface, charline::build_constraints(plan));
    record("    fdm::solve, final plan", n, watch);
    benchmark::DoNotOptimize(first.residual_norm + final_solve.residual_norm);
    watch = Stopwatch();
    for (const charline::PlannedLine& line : plan.lines)
      benchmark::DoNotOptimize(
          charline::measure_deviation(deformed, line, options.samples_per_interval).max_distance);
    record("    measure_deviation, all lines", n, watch);
    state.SetIterationTime(adaptive_s);
  }
}
BENCHMARK(BM_charline_parts)
    ->Arg(50)
    ->UseManualTime()
    ->Iterations(iterations(10))
    ->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------- summary

// The least-squares slope of log t against log n.
double log_log_slope(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(points.size());
  for (const auto& [n, t] : points) {
    const double x = std::log(n), y = std::log(t);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// "wall / cpu" medians of a case, in ms.
std::string both(const std::string& name, int n) {
  char text[64];
  std::snprintf(text, sizeof text, "%9.3f %9.3f", median_ms(name, n), median_cpu_ms(name, n));
  return text;
}

// Dense over sparse, from the CPU-time medians.
double cpu_ratio(const std::string& dense, const std::string& sparse, int n) {
  return median_cpu_ms(dense, n) / median_cpu_ms(sparse, n);
}

void print_growth(const std::string& name, bool cpu) {
  std::vector<std::pair<double, double>> points;
  for (const auto& [n, f] : facts()[name])
    if (n != 50)
      points.push_back({double(n) * n, cpu ? median_cpu_ms(name, n) : median_ms(name, n)});
  if (points.size() < 2) return;
  std::printf("  %s: time ~ n^%.2f over %zu nets (10, 20, 40, 80; n = nodes); local exponents",
              cpu ? "cpu " : "wall", log_log_slope(points), points.size());
  for (std::size_t k = 1; k < points.size(); ++k)
    std::printf(" %.2f", std::log(points[k].second / points[k - 1].second) /
                             std::log(points[k].first / points[k - 1].first));
  std::printf("\n");
}

void print_summary() {
  if (!dl_cases().empty()) {
    std::printf(
        "\nSparse (SimplicialLDLT, the Equilibrium's kept factor) vs dense Cholesky of the same "
        "Dl:\n"
        "N x N grid net, border fixed, 3 right-hand sides (x, y, z); medians in ms, wall / cpu;\n"
        "ratios dense / sparse of the CPU medians\n");
    std::printf("%6s %5s %-22s %19s %19s %19s %7s %7s\n", "net", "free", "", "sparse", "dense LLT",
                "dense LDLT", "LLT/sp", "LDLT/sp");
    for (const auto& [n, c] : dl_cases()) {
      const int free = c->equilibrium.free_count();
      std::printf("%3dx%-2d %5d %-22s %s %s %s %7.1f %7.1f\n", n, n, free, "factor + solve",
                  both("sparse factor+solve", n).c_str(), both("dense LLT factor+solve", n).c_str(),
                  both("dense LDLT factor+solve", n).c_str(),
                  cpu_ratio("dense LLT factor+solve", "sparse factor+solve", n),
                  cpu_ratio("dense LDLT factor+solve", "sparse factor+solve", n));
      std::printf("%3dx%-2d %5d %-22s %s %s %s %7.1f %7.1f\n", n, n, free, "solve, factor kept",
                  both("sparse solve", n).c_str(), both("dense LLT solve", n).c_str(),
                  both("dense LDLT solve", n).c_str(),
                  cpu_ratio("dense LLT solve", "sparse solve", n),
                  cpu_ratio("dense LDLT solve", "sparse solve", n));
      std::printf("%3dx%-2d %5d %-22s %s\n", n, n, free, "Equilibrium + solve",
                  both("Equilibrium+solve", n).c_str());
      std::printf("%3dx%-2d       dense solutions - sparse: %.1e (LLT), %.1e (LDLT), relative\n", n,
                  n, c->llt_difference, c->ldlt_difference);
    }
  }

  for (const char* name : {kKnotsAuto, kKnotsOff, kOneSolve}) {
    if (facts()[name].empty()) continue;
    std::printf(
        "\n%s: degree %d, one target + one limiting line, %d + %d = %d constraint points to "
        "start,\n"
        "epsilon_max 1e-4; medians in ms; points = constraint points at the end\n",
        name, kDegree, kTargetPoints, kLimitingPoints, kTargetPoints + kLimitingPoints);
    std::printf("%6s %6s %6s %19s %6s %6s %6s %6s %6s %9s %9s  %s\n", "net", "nodes", "free",
                "wall       cpu", "points", "added", "steps", "iters", "knots", "tgt dev",
                "lim dev", "stop");
    for (const auto& [n, f] : facts()[name]) {
      std::printf("%3dx%-2d %6d %6d %s %6d %6d %6d %6d %6d %9.2e %9.2e  %s\n", n, n, n * n,
                  f.free_nodes, both(name, n).c_str(), f.constraints, f.added, f.steps,
                  f.iterations, f.knots, f.target_deviation, f.limiting_deviation, f.stop.c_str());
    }
    if (facts()[name].count(50))
      std::printf("  50 x 50: %.1f ms wall, %.1f ms cpu per call (target: under 10 ms)\n",
                  median_ms(name, 50), median_cpu_ms(name, 50));
    print_growth(name, false);
    print_growth(name, true);
  }
  std::printf("  (growth target: no worse than n^1.3)\n");

  if (!wall_samples()["  solve_adaptive"].empty()) {
    std::printf(
        "\nThe 50 x 50 call by parts (knots off; each part timed alone; medians in ms, wall / "
        "cpu):\n");
    for (const char* part : {"  plan_feature", "  network + Equilibrium", "  solve_adaptive",
                             "  make_report", "    fdm::solve, first plan",
                             "    fdm::solve, final plan", "    measure_deviation, all lines"})
      std::printf("%-36s %s\n", part, both(part, 50).c_str());
    std::printf("solve_adaptive stopped with %s\n", parts_stop().c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  print_summary();
  benchmark::Shutdown();
  return 0;
}
