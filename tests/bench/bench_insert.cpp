// Insertion of the same 32-vertex constant rib into flat quad grids of 10k, 100k and 1M quads.
//
// A second case inserts a rib along a slanted curve that follows no edge
// path, so that every insertion cuts the grid along it first (13 directrix
// vertices, 8 of them on the 12 faces the cut splits).
//
// The sweep issue asks that insertion cost depend on the feature, not on the
// mesh: t(1M) / t(10k) <= 1.2 and under 1 ms. Each size gets one surface made
// once (untimed); every iteration inserts the rib along a fresh row of that
// surface (rows 4 apart, so no two 1-rings touch), timed by the wall clock
// around linea_surface_insert_sweep alone. The table printed at the end gives
// the medians and the ratios to the 10k case measured in the same run
// (printed, not asserted: these machines are shared).
#include <benchmark/benchmark.h>
#include <linea/linea.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "support/test_meshes.h"

namespace {

constexpr int kRibVertices = 32;
constexpr int kRowStep = 4;

struct Grid {
  int n = 0;  // n x n quads
  linea_surface surface = nullptr;
  int next_row = 2;
};

// The slanted curves go into grids of their own, on a lattice of fresh
// places (16 columns by 8 rows apart, so no two cuts or rings touch).
constexpr int kCutColumns = 12, kCutRows = 4, kCutStepX = 16, kCutStepY = 8;

struct CutGrid {
  int n = 0;
  linea_surface surface = nullptr;
  int next_x = 2, next_y = 2;
};

// A flat n x n grid of unit quads; vertex (i, j) has index j * (n + 1) + i.
linea_surface make_grid(int n) {
  const linea::test::TestMesh m = linea::test::flat_grid(n, n);
  linea_surface s = nullptr;
  if (linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                           m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(),
                           &s) != LINEA_OK) {
    std::fprintf(stderr, "bench_insert: %s\n", linea_last_error_message());
    std::exit(1);
  }
  return s;
}

Grid& grid(int n) {
  static std::map<int, std::unique_ptr<Grid>> grids;
  auto& g = grids[n];
  if (!g) {
    g = std::make_unique<Grid>();
    g->n = n;
    g->surface = make_grid(n);
  }
  return *g;
}

std::map<int, std::vector<double>>& samples() {
  static std::map<int, std::vector<double>> all;
  return all;
}

std::map<int, std::vector<double>>& cut_samples() {
  static std::map<int, std::vector<double>> all;
  return all;
}

void BM_insert_rib(benchmark::State& state) {
  Grid& g = grid(static_cast<int>(state.range(0)));
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  std::vector<int32_t> path(kRibVertices);
  for (auto _ : state) {
    if (g.next_row + 2 >= g.n) {
      state.SkipWithError("out of fresh rows");
      break;
    }
    const int first = (g.n - kRibVertices) / 2;
    for (int k = 0; k < kRibVertices; ++k) path[k] = g.next_row * (g.n + 1) + first + k;
    g.next_row += kRowStep;
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix = path.data();
    p.directrix_count = path.size();
    const auto start = std::chrono::steady_clock::now();
    const linea_status status = linea_surface_insert_sweep(g.surface, &p, nullptr, nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status != LINEA_OK) {
      state.SkipWithError(linea_last_error_message());
      break;
    }
    state.SetIterationTime(seconds);
    samples()[g.n].push_back(seconds * 1e3);
  }
  state.counters["quads"] = double(g.n) * g.n;
}
BENCHMARK(BM_insert_rib)->Arg(100)->Arg(316)->Arg(1000)->UseManualTime()->Iterations(20)->Unit(benchmark::kMicrosecond);

// A rib 0.2 wide along the segment from vertex (x, y) to (x + 12, y + 4):
// it crosses the columns between a third or two thirds up their edges.
void BM_insert_cut_rib(benchmark::State& state) {
  static std::map<int, std::unique_ptr<CutGrid>> grids;
  const int n = static_cast<int>(state.range(0));
  auto& g = grids[n];
  if (!g) {
    g = std::make_unique<CutGrid>();
    g->n = n;
    g->surface = make_grid(n);
  }
  const double section[] = {-0.1, 0, 0, -0.05, 0, 0.1, 0.05, 0, 0.1, 0.1, 0, 0};
  for (auto _ : state) {
    if (g->next_x + kCutColumns + 2 >= n) {
      g->next_x = 2;
      g->next_y += kCutStepY;
    }
    if (g->next_y + kCutRows + 2 >= n) {
      state.SkipWithError("out of fresh places");
      break;
    }
    const double x = g->next_x, y = g->next_y;
    const double curve[] = {x, y, 0, x + kCutColumns, y + kCutRows, 0};
    g->next_x += kCutStepX;
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix_curve = curve;
    p.directrix_curve_count = 2;
    p.snap_tolerance = 0.2;
    linea_edit edit = nullptr;
    const auto start = std::chrono::steady_clock::now();
    const linea_status status = linea_surface_insert_sweep(g->surface, &p, &edit, nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status != LINEA_OK) {
      state.SkipWithError(linea_last_error_message());
      break;
    }
    linea_edit_summary summary{};
    summary.struct_size = sizeof(summary);
    linea_edit_get_summary(edit, &summary);
    linea_edit_release(edit);
    if (summary.directrix_embedding != LINEA_DIRECTRIX_CUT) {
      state.SkipWithError("the curve was not cut into the grid");
      break;
    }
    state.SetIterationTime(seconds);
    cut_samples()[n].push_back(seconds * 1e3);
  }
  state.counters["quads"] = double(n) * n;
}
BENCHMARK(BM_insert_cut_rib)->Arg(100)->Arg(316)->Arg(1000)->UseManualTime()->Iterations(20)->Unit(benchmark::kMicrosecond);

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  const double base = median(samples()[100]);
  std::printf("\nInsertion of a %d-vertex constant rib (median of %zu insertions per size)\n", kRibVertices,
              samples()[100].size());
  std::printf("%10s %12s %14s\n", "quads", "median ms", "t / t(10k)");
  for (const auto& [n, v] : samples())
    std::printf("%10d %12.4f %14.3f\n", n * n, median(v), base > 0 ? median(v) / base : 0.0);
  const double cut_base = median(cut_samples()[100]);
  std::printf("\nInsertion of a rib along a slanted curve cut into the grid (median of %zu insertions per size)\n",
              cut_samples()[100].size());
  // The first insertion into each grid also makes the mesh's vertex grid
  // (one pass over its vertices, once per mesh), which the later ones reuse.
  std::printf("%10s %12s %14s %12s\n", "quads", "median ms", "t / t(10k)", "first ms");
  for (const auto& [n, v] : cut_samples())
    std::printf("%10d %12.4f %14.3f %12.4f\n", n * n, median(v), cut_base > 0 ? median(v) / cut_base : 0.0,
                v.empty() ? 0.0 : v.front());
  benchmark::Shutdown();
  return 0;
}
