// Uniform Catmull-Clark refinement to level 2 of closed quad meshes (tori of
// 10k, 100k and 1M quads), timed three ways in one run:
//   linea    linea_surface_refine(s, 2) through the C ABI, on a surface made
//            once (refine(s, 0) first, untimed, drops the levels it holds);
//   osd      raw OpenSubdiv Far, written the way its tutorials do: the factory
//            from the arrays, RefineUniform (faces and vertices only in the
//            last level, as Linea asks), PrimvarRefinerReal<double> on the positions;
//   openmesh OpenMesh's own CatmullClarkT<PolyMesh, double> on a copy of a
//            mesh built once (the copy is not timed).
// Only the refinement is timed (UseManualTime). Each repetition starts with an
// untimed warm-up refinement; the repetitions of all cases are interleaved at
// random; and a "paired" benchmark per size runs the three back to back in
// rotating order and keeps the median of the per-round ratios. Afterwards a
// table of the medians and of the ratios linea/osd and openmesh/linea is
// printed (targets <= 1.1 and >= 2: printed, not asserted). A check first
// verifies that the three compute the same surface. See docs/performance.md.
//
// Environment: LINEA_BENCH_QUICK=1 (one iteration, one repetition),
// LINEA_BENCH_SYSTEM_MALLOC=1 (glibc's default malloc; see main),
// LINEA_BENCH_OPENMESH_1M_LEVELS=1 (OpenMesh refines 1M quads one level only).
#include <benchmark/benchmark.h>
#include <linea/linea.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

constexpr int kLevel = 2;

// ---------------------------------------------------------------------------
// The meshes: an n × m quad grid closed into a torus (every vertex valence 4).

struct QuadMesh {
  int n = 0, m = 0;
  std::vector<double> positions;  // 3 per vertex
  std::vector<int32_t> face_sizes;
  std::vector<int32_t> face_vertices;
  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t face_count() const { return face_sizes.size(); }
};

QuadMesh make_torus(int n, int m) {
  const double pi = std::acos(-1.0);
  const double major = 2.0, minor = 0.7;
  QuadMesh mesh;
  mesh.n = n;
  mesh.m = m;
  mesh.positions.reserve(3 * static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * pi * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2.0 * pi * j / m;
      // A slight bump keeps the positions from being too regular.
      const double r = minor * (1.0 + 0.05 * std::sin(3.0 * u) * std::cos(5.0 * v));
      mesh.positions.push_back((major + r * std::cos(v)) * std::cos(u));
      mesh.positions.push_back((major + r * std::cos(v)) * std::sin(u));
      mesh.positions.push_back(r * std::sin(v));
    }
  }
  const auto index = [m](int i, int j) { return static_cast<int32_t>(i * m + j); };
  mesh.face_sizes.assign(static_cast<std::size_t>(n) * m, 4);
  mesh.face_vertices.reserve(4 * static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    for (int j = 0; j < m; ++j) {
      const int j1 = (j + 1) % m;
      for (int32_t v : {index(i, j), index(i1, j), index(i1, j1), index(i, j1)})
        mesh.face_vertices.push_back(v);
    }
  }
  return mesh;
}

struct SizeCase {
  const char* label;
  int n, m;
  int iterations;   // per repetition (an untimed warm-up refinement comes first)
  int repetitions;  // interleaved at random with those of the other cases
  int rounds;       // of the paired benchmark (a multiple of 3: each order as often)
};

// 10k, 100k and 1M quads. Many short repetitions: on a shared 2-core machine
// the median of many interleaved samples is what stays put from run to run.
const std::array<SizeCase, 3> kSizes{{
    {"10k", 100, 100, 5, 15, 45},
    {"100k", 250, 400, 1, 11, 15},
    {"1M", 1000, 1000, 1, 5, 6},
}};

// ---------------------------------------------------------------------------
// Raw OpenSubdiv, as in far_tutorial_0: one buffer for all levels.

struct Vertex {
  Vertex() {}  // left uninitialised, as in the tutorials
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const Vertex& src, double weight) {
    p[0] += weight * src.p[0];
    p[1] += weight * src.p[1];
    p[2] += weight * src.p[2];
  }
  double p[3];
};

struct OsdResult {
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::vector<Vertex> vertices;  // all levels, level 0 first
  const Vertex* last_level() const {
    return vertices.data() + (vertices.size() - refiner->GetLevel(kLevel).GetNumVertices());
  }
};

// Topology of the last level: OpenSubdiv's default, its tutorials and Linea
// build only the face-vertices there (Linea builds the edges later, when
// creases or limit points of that level are asked for); full topology is
// the reference case osd_full.
enum class LastLevel { full, minimal };

// Not inlined, so that a profiler (callgrind --toggle-collect) can single it out.
__attribute__((noinline)) OsdResult refine_with_osd(const QuadMesh& mesh,
                                                    LastLevel last = LastLevel::minimal) {
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(mesh.vertex_count());
  descriptor.numFaces = static_cast<int>(mesh.face_count());
  descriptor.numVertsPerFace = mesh.face_sizes.data();
  descriptor.vertIndicesPerFace = mesh.face_vertices.data();

  Sdc::Options sdc_options;  // Linea's defaults
  sdc_options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  OsdResult result;
  result.refiner.reset(
      Factory::Create(descriptor, Factory::Options(Sdc::SCHEME_CATMARK, sdc_options)));
  Far::TopologyRefiner::UniformOptions uniform(kLevel);
  uniform.fullTopologyInLastLevel = last == LastLevel::full;
  result.refiner->RefineUniform(uniform);

  result.vertices.resize(static_cast<std::size_t>(result.refiner->GetNumVerticesTotal()));
  std::memcpy(static_cast<void*>(result.vertices.data()), mesh.positions.data(),
              mesh.positions.size() * sizeof(double));
  Far::PrimvarRefinerReal<double> primvar(*result.refiner);
  Vertex* src = result.vertices.data();
  for (int level = 1; level <= kLevel; ++level) {
    Vertex* dst = src + result.refiner->GetLevel(level - 1).GetNumVertices();
    primvar.Interpolate(level, src, dst);
    src = dst;
  }
  return result;
}

// ---------------------------------------------------------------------------
// OpenMesh.

struct PolyTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<PolyTraits>;

std::unique_ptr<PolyMesh> make_polymesh(const QuadMesh& mesh) {
  auto poly = std::make_unique<PolyMesh>();
  poly->reserve(mesh.vertex_count(), 2 * mesh.face_count(), mesh.face_count());
  std::vector<PolyMesh::VertexHandle> handles;
  handles.reserve(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const double* p = &mesh.positions[3 * v];
    handles.push_back(poly->add_vertex(PolyMesh::Point(p[0], p[1], p[2])));
  }
  std::vector<PolyMesh::VertexHandle> loop;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    loop.clear();
    for (int32_t k = 0; k < mesh.face_sizes[f]; ++k)
      loop.push_back(handles[static_cast<std::size_t>(mesh.face_vertices[offset + k])]);
    offset += static_cast<std::size_t>(mesh.face_sizes[f]);
    poly->add_face(loop);
  }
  return poly;
}

__attribute__((noinline)) void refine_with_openmesh(PolyMesh& mesh, int levels) {
  OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh, double> catmull_clark;
  catmull_clark.attach(mesh);
  catmull_clark(static_cast<std::size_t>(levels));
  catmull_clark.detach();
}

// ---------------------------------------------------------------------------
// Shared inputs, built once per size on first use.

void check(linea_status status, const char* what) {
  if (status != LINEA_OK) {
    std::fprintf(stderr, "bench_refine: %s failed: %s (%s)\n", what, linea_status_name(status),
                 linea_last_error_message());
    std::fflush(nullptr);
    std::_Exit(1);  // no static destructors: see release_fixtures()
  }
}

struct Fixture {
  QuadMesh mesh;
  linea_surface surface = nullptr;
  std::unique_ptr<PolyMesh> polymesh;

  linea_surface linea() {
    if (!surface) {
      check(linea_surface_create(nullptr, mesh.positions.data(), mesh.vertex_count(),
                                 mesh.face_sizes.data(), mesh.face_count(),
                                 mesh.face_vertices.data(), mesh.face_vertices.size(), &surface),
            "linea_surface_create");
    }
    return surface;
  }
  const PolyMesh& openmesh() {
    if (!polymesh) polymesh = make_polymesh(mesh);
    return *polymesh;
  }
};

std::array<std::unique_ptr<Fixture>, kSizes.size()> fixtures;

Fixture& fixture(std::size_t size) {
  if (!fixtures[size]) {
    fixtures[size] = std::make_unique<Fixture>();
    fixtures[size]->mesh = make_torus(kSizes[size].n, kSizes[size].m);
  }
  return *fixtures[size];
}

// Surfaces are released from main, not from a static destructor: at exit
// Linea's own statics (handle registry, thread-local error message) may
// already be gone, and linea_surface_release would write into freed memory.
void release_fixtures() {
  for (auto& f : fixtures) {
    if (f) linea_surface_release(f->surface);
    f.reset();
  }
}

// ---------------------------------------------------------------------------
// Clocks and memory.

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Page faults of this thread: each is a first touch of a 4 KiB page.
long thread_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt + usage.ru_majflt;
}

// MiB first touched in the last timed section (see Stopwatch).
double last_fault_mib = 0.0;

// Wall time (for SetIterationTime) and this thread's CPU time of one timed
// section; the memory it first touched goes to last_fault_mib.
class Stopwatch {
 public:
  Stopwatch()
      : faults_(thread_page_faults()),
        wall_(std::chrono::steady_clock::now()),
        cpu_(thread_cpu_seconds()) {}
  void stop(double& wall_seconds, double& cpu_seconds) const {
    wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
    cpu_seconds = thread_cpu_seconds() - cpu_;
    last_fault_mib = static_cast<double>(thread_page_faults() - faults_) * 4096.0 / (1 << 20);
  }

 private:
  long faults_;
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

// A field of /proc/self/status in KiB ("VmRSS", "VmHWM"), or -1.
long status_kib(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(field) + ":";
  while (std::getline(status, line))
    if (line.compare(0, prefix.size(), prefix) == 0) return std::atol(line.c_str() + prefix.size());
  return -1;
}

// Peak resident set of the whole process since this object was made (VmHWM, reset
// through clear_refs): inputs of every size built so far are included.
class PeakMemory {
 public:
  PeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }
  double mib() const { return status_kib("VmHWM") / 1024.0; }
};

// Times `refine` (which returns wall and CPU seconds of its timed part) in the
// benchmark loop, after one untimed warm-up call.
template <typename Refine>
void run_timed(benchmark::State& state, Refine&& refine) {
  double wall = 0.0, cpu = 0.0, cpu_total = 0.0, fault_total = 0.0;
  refine(wall, cpu);  // warm-up
  const PeakMemory peak;
  for (auto _ : state) {
    refine(wall, cpu);
    state.SetIterationTime(wall);
    cpu_total += cpu;
    fault_total += last_fault_mib;
  }
  state.counters["cpu_ms"] =
      benchmark::Counter(1e3 * cpu_total, benchmark::Counter::kAvgIterations);
  // Fresh memory first touched while timed (~5 ms/MB on these VMs): ~0 when warm.
  state.counters["fault_MiB"] = benchmark::Counter(fault_total, benchmark::Counter::kAvgIterations);
  state.counters["rss_MiB"] = peak.mib();
}

// ---------------------------------------------------------------------------
// The benchmarks.

void bm_linea(benchmark::State& state, std::size_t size) {
  Fixture& f = fixture(size);
  const linea_surface s = f.linea();
  std::size_t vertices = 0;
  run_timed(state, [&](double& wall, double& cpu) {
    check(linea_surface_refine(s, 0), "linea_surface_refine(0)");  // drops the levels
    const Stopwatch watch;
    check(linea_surface_refine(s, kLevel), "linea_surface_refine(2)");
    watch.stop(wall, cpu);
  });
  check(linea_surface_level_counts(s, kLevel, &vertices, nullptr, nullptr), "level_counts");
  state.counters["verts"] = static_cast<double>(vertices);
}

void bm_osd(benchmark::State& state, std::size_t size, LastLevel last) {
  Fixture& f = fixture(size);
  std::size_t vertices = 0;
  run_timed(state, [&](double& wall, double& cpu) {
    const Stopwatch watch;
    OsdResult result = refine_with_osd(f.mesh, last);
    watch.stop(wall, cpu);
    benchmark::DoNotOptimize(result.vertices.data());
    vertices = static_cast<std::size_t>(result.refiner->GetLevel(kLevel).GetNumVertices());
  });  // the refiner and the buffer are freed outside the timed part
  state.counters["verts"] = static_cast<double>(vertices);
}

void bm_openmesh(benchmark::State& state, std::size_t size, int levels) {
  Fixture& f = fixture(size);
  const PolyMesh& base = f.openmesh();
  std::size_t vertices = 0;
  run_timed(state, [&](double& wall, double& cpu) {
    PolyMesh copy = base;  // not timed
    const Stopwatch watch;
    refine_with_openmesh(copy, levels);
    watch.stop(wall, cpu);
    vertices = copy.n_vertices();
  });  // the copy is freed outside the timed part
  state.counters["verts"] = static_cast<double>(vertices);
}

// Paired rounds: each iteration refines with all three, back to back, in an
// order that rotates, and keeps the ratios of their CPU times. A burst of load
// from other processes then falls on the three alike, and the median of the
// per-round ratios stays put where ratios of separate medians do not.
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

void bm_paired(benchmark::State& state, std::size_t size, int om_levels) {
  Fixture& f = fixture(size);
  const linea_surface s = f.linea();
  const PolyMesh& base = f.openmesh();
  double wall = 0.0, cpu = 0.0;
  const auto linea = [&] {
    check(linea_surface_refine(s, 0), "linea_surface_refine(0)");
    const Stopwatch watch;
    check(linea_surface_refine(s, kLevel), "linea_surface_refine(2)");
    watch.stop(wall, cpu);
    check(linea_surface_refine(s, 0), "linea_surface_refine(0)");  // same memory as the others
  };
  const auto osd = [&] {
    const Stopwatch watch;
    OsdResult result = refine_with_osd(f.mesh);
    watch.stop(wall, cpu);
    benchmark::DoNotOptimize(result.vertices.data());
  };
  const auto openmesh = [&] {
    PolyMesh copy = base;
    const Stopwatch watch;
    refine_with_openmesh(copy, om_levels);
    watch.stop(wall, cpu);
  };
  const std::array<std::function<void()>, 3> libraries{linea, osd, openmesh};
  for (const auto& run : libraries) run();  // warm-up
  std::vector<double> linea_osd, openmesh_linea, linea_osd_wall, openmesh_linea_wall;
  std::size_t round = 0;
  for (auto _ : state) {
    std::array<double, 3> cpu_ms{}, wall_ms{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t which = (round + k) % 3;
      libraries[which]();
      cpu_ms[which] = 1e3 * cpu;
      wall_ms[which] = 1e3 * wall;
    }
    ++round;
    state.SetIterationTime(1e-3 * (wall_ms[0] + wall_ms[1] + wall_ms[2]));
    linea_osd.push_back(cpu_ms[0] / cpu_ms[1]);
    openmesh_linea.push_back(cpu_ms[2] / cpu_ms[0]);
    linea_osd_wall.push_back(wall_ms[0] / wall_ms[1]);
    openmesh_linea_wall.push_back(wall_ms[2] / wall_ms[0]);
  }
  state.counters["linea/osd"] = median(linea_osd);
  state.counters["openmesh/linea"] = median(openmesh_linea);
  state.counters["linea/osd_wall"] = median(linea_osd_wall);
  state.counters["openmesh/linea_wall"] = median(openmesh_linea_wall);
}

// ---------------------------------------------------------------------------
// The three must compute the same surface: checked once on the 10k torus.

std::vector<std::array<long long, 3>> quantized_sorted(const double* xyz, std::size_t count) {
  std::vector<std::array<long long, 3>> points(count);
  for (std::size_t v = 0; v < count; ++v)
    for (int k = 0; k < 3; ++k) points[v][k] = std::llround(xyz[3 * v + k] * 1e8);
  std::sort(points.begin(), points.end());
  return points;
}

bool check_agreement() {
  Fixture& f = fixture(0);
  const linea_surface s = f.linea();
  check(linea_surface_refine(s, kLevel), "linea_surface_refine(2)");
  std::size_t vertex_count = 0, face_count = 0;
  check(linea_surface_level_counts(s, kLevel, &vertex_count, &face_count, nullptr), "level_counts");
  std::vector<double> linea_positions(3 * vertex_count);
  check(linea_surface_level_positions(s, kLevel, linea_positions.data(), vertex_count),
        "level_positions");
  check(linea_surface_refine(s, 0), "linea_surface_refine(0)");
  linea_surface_info info{};
  info.struct_size = sizeof(info);
  check(linea_surface_get_info(s, &info), "get_info");
  const bool dropped = info.refined_level == 0 &&
                       linea_surface_level_counts(s, kLevel, &vertex_count, nullptr, nullptr) ==
                           LINEA_ERROR_OUT_OF_RANGE;

  const OsdResult osd = refine_with_osd(f.mesh);
  const std::size_t osd_count =
      static_cast<std::size_t>(osd.refiner->GetLevel(kLevel).GetNumVertices());
  double max_diff = osd_count == vertex_count ? 0.0 : INFINITY;
  if (osd_count == vertex_count) {
    const double* p = osd.last_level()->p;
    for (std::size_t i = 0; i < 3 * vertex_count; ++i)
      max_diff = std::max(max_diff, std::abs(p[i] - linea_positions[i]));
  }

  PolyMesh om = f.openmesh();
  refine_with_openmesh(om, kLevel);
  std::vector<double> om_positions;
  for (auto vh : om.vertices())
    for (int k = 0; k < 3; ++k) om_positions.push_back(om.point(vh)[k]);
  const bool om_same_counts = om.n_vertices() == vertex_count && om.n_faces() == face_count;
  const bool om_same_points =
      om_same_counts && quantized_sorted(om_positions.data(), om.n_vertices()) ==
                            quantized_sorted(linea_positions.data(), vertex_count);

  std::printf(
      "check (10k torus, level %d): refine(0) drops the levels: %s; "
      "linea vs osd: %zu vertices, max |diff| %.3g; openmesh: %zu vertices, %zu faces, "
      "same points (1e-8): %s\n",
      kLevel, dropped ? "yes" : "NO", vertex_count, max_diff, om.n_vertices(), om.n_faces(),
      om_same_points ? "yes" : "NO");
  return dropped && max_diff <= 1e-12 && om_same_points;
}

// ---------------------------------------------------------------------------
// Statistics collected from the aggregates the console reporter prints.

struct Stats {
  double wall_ms = NAN;     // median over the repetitions of the wall time
  double cpu_ms = NAN;      // median of this thread's CPU time
  double cpu_min_ms = NAN;  // fastest repetition's CPU time
  double rss_mib = NAN;     // median of the process's peak resident set
  int repetitions = 0;
  // Of the paired benchmark: medians of the per-round CPU-time ratios.
  double paired_linea_osd = NAN;
  double paired_openmesh_linea = NAN;
  int rounds = 0;
};

double counter(const benchmark::BenchmarkReporter::Run& run, const char* name) {
  const auto it = run.counters.find(name);
  return it == run.counters.end() ? NAN : it->second.value;
}

class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  explicit CollectingReporter(bool color)
      : benchmark::ConsoleReporter(color ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      Stats& stats = results[run.run_name.function_name];
      // With one repetition there are no aggregates: the run is its own median.
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (single || (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")) {
        stats.wall_ms =
            run.GetAdjustedRealTime() * 1e3 / benchmark::GetTimeUnitMultiplier(run.time_unit);
        stats.cpu_ms = counter(run, "cpu_ms");
        stats.rss_mib = counter(run, "rss_MiB");
        stats.repetitions = static_cast<int>(run.repetitions);
      }
      if (single || (run.run_type == Run::RT_Aggregate && run.aggregate_name == "min"))
        stats.cpu_min_ms = counter(run, "cpu_ms");
      if (single) {  // the paired benchmark runs once
        stats.paired_linea_osd = counter(run, "linea/osd");
        stats.paired_openmesh_linea = counter(run, "openmesh/linea");
        stats.rounds = static_cast<int>(run.iterations);
      }
    }
  }
  std::map<std::string, Stats> results;
};

std::string name(const char* library, const SizeCase& size) {
  return std::string("refine") + std::to_string(kLevel) + "/" + library + "/" + size.label;
}

void print_ratios(const std::map<std::string, Stats>& results, int openmesh_1m_levels,
                  bool system_malloc) {
  std::printf("\nUniform Catmull-Clark to level %d (times in ms)\n", kLevel);
  std::printf("%-14s | %-29s | %-22s | %-22s\n", "", "  medians of the wall time",
              "      linea / osd", "    openmesh / linea");
  std::printf("%-5s %8s | %9s %9s %9s | %6s %6s %8s | %6s %6s %8s\n", "size", "quads", "linea",
              "osd", "openmesh", "wall", "cpu", "paired", "wall", "cpu", "paired");
  for (const SizeCase& size : kSizes) {
    const auto find = [&](const char* library) {
      const auto it = results.find(name(library, size));
      return it == results.end() ? Stats{} : it->second;
    };
    const Stats linea = find("linea"), osd = find("osd"), om = find("openmesh");
    const Stats paired = find("paired");
    if (!linea.repetitions && !osd.repetitions && !om.repetitions && !paired.rounds) continue;
    const bool om_partial = std::strcmp(size.label, "1M") == 0 && openmesh_1m_levels != kLevel;
    std::printf("%-5s %8d | %9.2f %9.2f %9.2f | %6.3f %6.3f %8.3f | %6.2f %6.2f %8.2f%s\n",
                size.label, size.n * size.m, linea.wall_ms, osd.wall_ms, om.wall_ms,
                linea.wall_ms / osd.wall_ms, linea.cpu_ms / osd.cpu_ms, paired.paired_linea_osd,
                om.wall_ms / linea.wall_ms, om.cpu_ms / linea.cpu_ms, paired.paired_openmesh_linea,
                om_partial ? " *" : "");
  }
  if (openmesh_1m_levels != kLevel)
    std::printf("* openmesh at 1M refined %d level(s) only (memory)\n", openmesh_1m_levels);
  std::printf(
      "wall, cpu: ratios of the medians of separate interleaved repetitions (cpu: this\n"
      "thread's CPU time); paired: median of the ratios of CPU times within rounds that\n"
      "run all three back to back (the steadiest figure on a loaded machine).\n");
  std::printf("repetitions:");
  for (const SizeCase& size : kSizes) {
    const auto it = results.find(name("linea", size));
    const auto pt = results.find(name("paired", size));
    if (it != results.end() || pt != results.end())
      std::printf(" %s %d (paired rounds %d);", size.label,
                  it == results.end() ? 0 : it->second.repetitions,
                  pt == results.end() ? 0 : pt->second.rounds);
  }
  std::printf("\npeak resident set of the process while timing, median MiB (%s):\n ",
              system_malloc ? "glibc gives large blocks back, so mostly the case's own peak"
                            : "the heap is kept, so it includes what earlier cases left");
  for (const auto& [key, stats] : results)
    if (stats.repetitions && key.find("/paired/") == std::string::npos)
      std::printf(" %s %.0f;", key.c_str(), stats.rss_mib);
  std::printf("\ntargets (printed, not asserted): linea/osd <= 1.10, openmesh/linea >= 2.0\n");

  std::printf(
      "\nFor reference, osd_full: the same refinement with full topology in the last level\n"
      "(what Linea asked for before it built the last level's edges on demand)\n");
  std::printf("%-5s | %11s | %-13s | %-13s\n", "", "wall median", "osd / full",
              "openmesh / full");
  std::printf("%-5s | %11s | %6s %6s | %6s %6s\n", "size", "osd_full", "wall", "cpu", "wall",
              "cpu");
  for (const SizeCase& size : kSizes) {
    const auto it = results.find(name("osd_full", size));
    if (it == results.end()) continue;
    const Stats& minimal = it->second;
    const auto find = [&](const char* library) {
      const auto found = results.find(name(library, size));
      return found == results.end() ? Stats{} : found->second;
    };
    const Stats osd = find("osd"), om = find("openmesh");
    std::printf("%-5s | %11.2f | %6.2f %6.2f | %6.2f %6.2f\n", size.label, minimal.wall_ms,
                osd.wall_ms / minimal.wall_ms, osd.cpu_ms / minimal.cpu_ms,
                om.wall_ms / minimal.wall_ms, om.cpu_ms / minimal.cpu_ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // On these VMs the first touch of memory fresh from the kernel costs ~5 ms/MB
  // (60x a write to resident memory), so whatever malloc gives back to the
  // kernel and takes again decides the timings, and that depends on the
  // allocator's history (which case ran before). By default the heap is kept:
  // no mmap'd chunks, no trimming; after the warm-up every case reuses resident
  // memory and the comparison is of the computation. LINEA_BENCH_SYSTEM_MALLOC=1
  // keeps glibc's defaults.
  const bool system_malloc = std::getenv("LINEA_BENCH_SYSTEM_MALLOC") != nullptr;
  if (!system_malloc) {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, -1);
  }
  // OpenMesh at 1M quads: LINEA_BENCH_OPENMESH_1M_LEVELS=1 if level 2 needs too much memory.
  int openmesh_1m_levels = kLevel;
  if (const char* env = std::getenv("LINEA_BENCH_OPENMESH_1M_LEVELS"))
    openmesh_1m_levels = std::atoi(env);
  // LINEA_BENCH_QUICK=1: one iteration, one repetition (smoke runs, profilers).
  const bool quick = std::getenv("LINEA_BENCH_QUICK") != nullptr;

  // A reporter given to RunSpecifiedBenchmarks ignores --benchmark_color
  // (which Initialize consumes): colour only on a terminal, unless told otherwise.
  bool color = isatty(STDOUT_FILENO) != 0;
  bool interleave_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--benchmark_color=", 0) == 0) {
      const std::string value = arg.substr(18);
      color = value == "true" || value == "yes" || value == "1" || (value == "auto" && color);
    }
    if (arg.rfind("--benchmark_enable_random_interleaving", 0) == 0) interleave_given = true;
  }
  // The repetitions of the nine cases are interleaved at random by default, so
  // that the load of other processes on the machine falls on all of them alike.
  std::vector<char*> args(argv, argv + argc);
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  if (!interleave_given) args.insert(args.begin() + 1, interleave);
  argc = static_cast<int>(args.size());
  args.push_back(nullptr);
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::printf("malloc: %s\n", system_malloc ? "glibc defaults (LINEA_BENCH_SYSTEM_MALLOC)"
                                            : "heap kept resident (M_MMAP_MAX=0, no trim)");
  const bool agree = check_agreement();
  if (!agree)
    std::printf("WARNING: the three refinements disagree; the timings compare different work\n");

  const auto min_of = [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  };
  for (std::size_t i = 0; i < kSizes.size(); ++i) {
    const SizeCase& size = kSizes[i];
    const int om_levels = std::strcmp(size.label, "1M") == 0 ? openmesh_1m_levels : kLevel;
    benchmark::internal::Benchmark* cases[] = {
        benchmark::RegisterBenchmark(name("linea", size).c_str(), bm_linea, i),
        benchmark::RegisterBenchmark(name("osd", size).c_str(), bm_osd, i, LastLevel::minimal),
        // For reference: the same with full topology in the last level.
        benchmark::RegisterBenchmark(name("osd_full", size).c_str(), bm_osd, i, LastLevel::full),
        benchmark::RegisterBenchmark(name("openmesh", size).c_str(), bm_openmesh, i, om_levels),
    };
    for (auto* b : cases) {
      b->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(quick ? 1 : size.iterations)
          ->Repetitions(quick ? 1 : size.repetitions)
          ->ComputeStatistics("min", min_of)
          ->ReportAggregatesOnly(true);
    }
    benchmark::RegisterBenchmark(name("paired", size).c_str(), bm_paired, i, om_levels)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(quick ? 1 : size.rounds)
        ->Repetitions(1);
  }

  CollectingReporter reporter(color);
  std::fflush(stdout);  // the benchmark's context goes to stderr
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_ratios(reporter.results, openmesh_1m_levels, system_malloc);
  release_fixtures();
  benchmark::Shutdown();
  return agree ? 0 : 2;
}
