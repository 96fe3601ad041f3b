// Editing one feature's scale on a 1M-quad model with 50 features: local rebuild against a full regeneration.
//
// The feature-model issue asks that re-evaluating after a scale edit of a
// feature whose area overlaps no other one take under 5 ms on 1M quads with
// 50 features, and that the ratio to a full regeneration be reported from
// the same run. The model is made once (untimed): a 1000 x 1000 flat grid
// with 50 constant 32-vertex ribs, 5 rows apart so that no rib reads another.
// Each iteration sets the scale of the middle rib (timed: the local rebuild)
// and undoes it (timed: undo regenerates the history from the base mesh, the
// cost every edit would have without the local path). Both are wall-clock
// times around the C call alone; the table printed at the end gives the
// medians and their ratio (printed, not asserted: these machines are shared).
// A second benchmark then refines the model to level 1 and times the same
// edit with the refined output kept (the local rebuild plus the update of
// only the refined vertices that depend on the rib's moved vertices) against
// refining the whole surface to level 1 again, in the same run.
#include <benchmark/benchmark.h>
#include <linea/linea.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "support/test_meshes.h"

namespace {

constexpr int kGrid = 1000;
constexpr int kFeatures = 50;
constexpr int kRibVertices = 32;
constexpr int kRowStep = 5;

void require_ok(linea_status status, const char* what) {
  if (status == LINEA_OK) return;
  std::fprintf(stderr, "bench_model: %s: %s\n", what, linea_last_error_message());
  std::exit(1);
}

linea_surface make_model() {
  const linea::test::TestMesh m = linea::test::flat_grid(kGrid, kGrid);
  linea_surface s = nullptr;
  require_ok(linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                                  m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), &s),
             "create");
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  std::vector<int32_t> path(kRibVertices);
  for (int f = 0; f < kFeatures; ++f) {
    const int row = 10 + kRowStep * f, first = (kGrid - kRibVertices) / 2;
    for (int k = 0; k < kRibVertices; ++k) path[k] = row * (kGrid + 1) + first + k;
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix = path.data();
    p.directrix_count = path.size();
    require_ok(linea_surface_insert_sweep(s, &p, nullptr, nullptr), "insert");
  }
  return s;
}

linea_surface model() {
  static linea_surface s = make_model();
  return s;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> local_ms, full_ms;

void BM_edit_scale(benchmark::State& state) {
  linea_surface s = model();
  const std::size_t feature = kFeatures / 2;
  int step = 0;
  for (auto _ : state) {
    linea_sweep_params p;
    require_ok(linea_surface_feature_params(s, feature, &p), "params");
    p.k = (step++ % 2 == 0) ? 1.25 : 0.8;
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_feature_set_params(s, feature, &p, nullptr), "set_params");
    const double local = ms_since(start);
    const auto undo_start = std::chrono::steady_clock::now();
    require_ok(linea_surface_undo(s), "undo");
    const double full = ms_since(undo_start);
    state.SetIterationTime(local / 1e3);
    local_ms.push_back(local);
    full_ms.push_back(full);
  }
  state.counters["quads"] = double(kGrid) * kGrid;
  state.counters["features"] = kFeatures;
}
BENCHMARK(BM_edit_scale)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

constexpr int32_t kRefinedLevel = 1;
std::vector<double> refined_local_ms, refinement_ms;

int32_t refined_level(linea_surface s) {
  linea_surface_info info{};
  info.struct_size = sizeof(info);
  require_ok(linea_surface_get_info(s, &info), "info");
  return info.refined_level;
}

void BM_edit_scale_refined(benchmark::State& state) {
  linea_surface s = model();
  const std::size_t feature = kFeatures / 2;
  require_ok(linea_surface_refine(s, kRefinedLevel), "refine");
  int step = 0;
  for (auto _ : state) {
    linea_sweep_params p;
    require_ok(linea_surface_feature_params(s, feature, &p), "params");
    p.k = (step++ % 2 == 0) ? 1.25 : 0.8;
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_feature_set_params(s, feature, &p, nullptr), "set_params");
    const double local = ms_since(start);
    if (refined_level(s) != kRefinedLevel) {
      std::fprintf(stderr, "bench_model: the edit dropped the refined levels\n");
      std::exit(1);
    }
    require_ok(linea_surface_refine(s, 0), "drop the levels");
    const auto refine_start = std::chrono::steady_clock::now();
    require_ok(linea_surface_refine(s, kRefinedLevel), "refine");
    const double full = ms_since(refine_start);
    require_ok(linea_surface_undo(s), "undo");  // untimed: back to the model as made
    state.SetIterationTime(local / 1e3);
    refined_local_ms.push_back(local);
    refinement_ms.push_back(full);
  }
  state.counters["quads"] = double(kGrid) * kGrid;
  state.counters["level"] = kRefinedLevel;
}
BENCHMARK(BM_edit_scale_refined)->UseManualTime()->Iterations(6)->Unit(benchmark::kMillisecond);

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  const double local = median(local_ms), full = median(full_ms);
  std::printf("\nScale edit of feature %d of %d on %d quads (median of %zu edits)\n", kFeatures / 2, kFeatures,
              kGrid * kGrid, local_ms.size());
  std::printf("%-28s %12s\n", "", "median ms");
  std::printf("%-28s %12.3f\n", "local rebuild (set_params)", local);
  std::printf("%-28s %12.3f\n", "full regeneration (undo)", full);
  std::printf("%-28s %12.1f\n", "full / local", local > 0 ? full / local : 0.0);
  const double refined_local = median(refined_local_ms), refinement = median(refinement_ms);
  std::printf("\nThe same edit on the surface refined to level %d (median of %zu edits)\n", kRefinedLevel,
              refined_local_ms.size());
  std::printf("%-40s %12s\n", "", "median ms");
  std::printf("%-40s %12.3f\n", "edit, refined output updated locally", refined_local);
  std::printf("%-40s %12.3f\n", "full refinement to the level", refinement);
  std::printf("%-40s %12.1f\n", "full refinement / local update",
              refined_local > 0 ? refinement / refined_local : 0.0);
  benchmark::Shutdown();
  return 0;
}
