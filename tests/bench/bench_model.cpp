// Editing one feature's scale on a 1M-quad model with 50 features: local rebuild against a full regeneration.
//
// The feature-model issue asks that re-evaluating after a scale edit of a
// feature whose area overlaps no other one take under 5 ms on 1M quads with
// 50 features, and that the ratio to a full regeneration be reported from
// the same run. The model is made once (untimed): a 1000 x 1000 flat grid
// with 50 constant 32-vertex ribs, 5 rows apart so that no rib reads another.
// Each iteration sets the scale of the middle rib (timed: the local rebuild),
// undoes and redoes it (timed: both done in place, as local rebuilds),
// suppresses the first rib (timed: a full regeneration, the base mesh copied
// and the 49 other ribs re-applied) and restores it, and suppresses the
// middle rib and restores it (the restore timed: a regeneration from the rib
// on, which copies the control mesh kept before it and re-applies the 25
// ribs from there, the cost every edit would have without the local path). All are wall-clock times around the C call alone; the table
// printed at the end gives the medians and their ratios (printed, not
// asserted: these machines are shared).
// A second benchmark then refines the model to level 1 and times the same
// edit with the refined output kept (the local rebuild plus the update of
// only the refined vertices that depend on the rib's moved vertices) against
// refining the whole surface to level 1 again, in the same run.
// A third inserts new ribs into the model refined to level 1 and undoes them
// (all timed, the refined levels kept and updated where a rib goes or went),
// against refining the whole surface to level 1 again in the same run.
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

std::vector<double> local_ms, full_ms, whole_ms, undo_ms, redo_ms;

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
    undo_ms.push_back(ms_since(undo_start));
    const auto redo_start = std::chrono::steady_clock::now();
    require_ok(linea_surface_redo(s), "redo");
    redo_ms.push_back(ms_since(redo_start));
    require_ok(linea_surface_undo(s), "undo");  // untimed: back to the model as made
    const auto whole_start = std::chrono::steady_clock::now();
    require_ok(linea_surface_feature_suppress(s, 0, 1), "suppress the first");
    whole_ms.push_back(ms_since(whole_start));
    require_ok(linea_surface_feature_suppress(s, 0, 0), "unsuppress the first");
    // Untimed: from the base again, keeping the checkpoint before the rib.
    require_ok(linea_surface_feature_suppress(s, feature, 1), "suppress");
    const auto full_start = std::chrono::steady_clock::now();
    require_ok(linea_surface_feature_suppress(s, feature, 0), "unsuppress");
    const double full = ms_since(full_start);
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

std::vector<double> insert_kept_ms, insert_plain_ms, undo_kept_ms, undo_plain_ms, rerefine_ms;
double first_insert_ms = 0.0;

// Ribs along rows clear of the model's 50 (rows 10..255), one more per
// iteration (timed, the levels kept), then every one of them undone (timed
// one by one: each undo reverts the last rib's edit in place, and the levels
// follow the inverse edit where the rib went).
void BM_insert_refined(benchmark::State& state) {
  linea_surface s = model();
  require_ok(linea_surface_refine(s, kRefinedLevel), "refine");
  const double section[] = {-0.3, 0, 0, -0.15, 0, 0.4, 0.15, 0, 0.4, 0.3, 0, 0};
  std::vector<int32_t> path(kRibVertices);
  std::vector<std::size_t> counts(1);
  require_ok(linea_surface_level_counts(s, kRefinedLevel, &counts[0], nullptr, nullptr), "counts");
  int row = 600;
  for (auto _ : state) {
    const int first = (kGrid - kRibVertices) / 2;
    for (int k = 0; k < kRibVertices; ++k) path[k] = row * (kGrid + 1) + first + k;
    row += kRowStep;
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix = path.data();
    p.directrix_count = path.size();
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_insert_sweep(s, &p, nullptr, nullptr), "insert");
    const double insert = ms_since(start);
    std::size_t now = 0;
    if (refined_level(s) != kRefinedLevel ||
        linea_surface_level_counts(s, kRefinedLevel, &now, nullptr, nullptr) != LINEA_OK || now <= counts.back()) {
      std::fprintf(stderr, "bench_model: the insertion did not keep the refined levels\n");
      std::exit(1);
    }
    counts.push_back(now);
    state.SetIterationTime(insert / 1e3);
    // The first insertion also moves the levels' topology out of OpenSubdiv's refiner (once).
    if (first_insert_ms == 0.0) first_insert_ms = insert;
    else insert_kept_ms.push_back(insert);
  }
  for (std::size_t k = counts.size() - 1; k > 0; --k) {
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_undo(s), "undo");
    undo_kept_ms.push_back(ms_since(start));
    std::size_t now = 0;
    if (refined_level(s) != kRefinedLevel ||
        linea_surface_level_counts(s, kRefinedLevel, &now, nullptr, nullptr) != LINEA_OK || now != counts[k - 1]) {
      std::fprintf(stderr, "bench_model: the undo did not keep the refined levels\n");
      std::exit(1);
    }
  }
  // The same undos without refined levels: what a regeneration costs by itself.
  require_ok(linea_surface_refine(s, 0), "drop the levels");
  row = 600;
  for (std::size_t k = 1; k < counts.size(); ++k, row += kRowStep) {
    const int first = (kGrid - kRibVertices) / 2;
    for (int i = 0; i < kRibVertices; ++i) path[i] = row * (kGrid + 1) + first + i;
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix = path.data();
    p.directrix_count = path.size();
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_insert_sweep(s, &p, nullptr, nullptr), "insert");
    insert_plain_ms.push_back(ms_since(start));
  }
  for (std::size_t k = 1; k < counts.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_undo(s), "undo");
    undo_plain_ms.push_back(ms_since(start));
  }
  // What the insertion and the undo each cost on top before, when they dropped the levels.
  for (int k = 0; k < 3; ++k) {
    require_ok(linea_surface_refine(s, 0), "drop the levels");
    const auto start = std::chrono::steady_clock::now();
    require_ok(linea_surface_refine(s, kRefinedLevel), "refine");
    rerefine_ms.push_back(ms_since(start));
  }
  state.counters["quads"] = double(kGrid) * kGrid;
  state.counters["level"] = kRefinedLevel;
}
BENCHMARK(BM_insert_refined)->UseManualTime()->Iterations(8)->Unit(benchmark::kMillisecond);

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
  std::printf("%-40s %12s\n", "", "median ms");
  std::printf("%-40s %12.3f\n", "local rebuild (set_params)", local);
  std::printf("%-40s %12.3f\n", "its undo (in place)", median(undo_ms));
  std::printf("%-40s %12.3f\n", "its redo (in place)", median(redo_ms));
  std::printf("%-40s %12.3f\n", "regeneration from the rib (unsuppress)", full);
  std::printf("%-40s %12.1f\n", "regeneration / local rebuild", local > 0 ? full / local : 0.0);
  const double whole = median(whole_ms);
  std::printf("%-40s %12.3f\n", "full regeneration (suppress the first)", whole);
  std::printf("%-40s %12.1f\n", "full regeneration / local rebuild", local > 0 ? whole / local : 0.0);
  const double refined_local = median(refined_local_ms), refinement = median(refinement_ms);
  std::printf("\nThe same edit on the surface refined to level %d (median of %zu edits)\n", kRefinedLevel,
              refined_local_ms.size());
  std::printf("%-40s %12s\n", "", "median ms");
  std::printf("%-40s %12.3f\n", "edit, refined output updated locally", refined_local);
  std::printf("%-40s %12.3f\n", "full refinement to the level", refinement);
  std::printf("%-40s %12.1f\n", "full refinement / local update",
              refined_local > 0 ? refinement / refined_local : 0.0);
  const double inserted = median(insert_kept_ms), undone = median(undo_kept_ms), again = median(rerefine_ms);
  std::printf("\nRibs inserted into the model refined to level %d and undone (median of %zu insertions, %zu undos)\n",
              kRefinedLevel, insert_kept_ms.size(), undo_kept_ms.size());
  std::printf("%-40s %12s\n", "", "median ms");
  std::printf("%-40s %12.3f\n", "insertion, levels kept (the first)", first_insert_ms);
  std::printf("%-40s %12.3f\n", "insertion, levels kept (later)", inserted);
  std::printf("%-40s %12.3f\n", "insertion into an unrefined surface", median(insert_plain_ms));
  std::printf("%-40s %12.3f\n", "undo, levels kept", undone);
  std::printf("%-40s %12.3f\n", "undo of an unrefined surface", median(undo_plain_ms));
  std::printf("%-40s %12.3f\n", "full refinement to the level", again);
  std::printf("%-40s %12.1f\n", "full refinement / insertion", inserted > 0 ? again / inserted : 0.0);
  benchmark::Shutdown();
  return 0;
}
