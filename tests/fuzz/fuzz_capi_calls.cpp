// libFuzzer target: the input decoded into a sequence of C API calls on a few live and dead handles.
//
// Each step picks an operation and its parameters from the input: create
// (from built-in meshes or from raw arrays), refine, creases, sweep
// insertion (single, pattern, generated pattern) with random classes,
// behaviours, sections and directrices walked along the mesh's edges or
// made up, clone, release, queries with small buffers, B-spline surfaces
// and character lines, and calls with released, NULL and wrong-kind
// handles. Beyond "no crash", every failed call must leave a message and
// leave its handle bit-identical (hashed before and after).
#include <linea/linea.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "capi/handle_hash.h"
#include "support/test_meshes.h"

namespace {

using linea::test::TestMesh;

// A finding: abort so that libFuzzer stores the input.
void require(bool condition) {
  if (!condition) std::abort();
}

void require_message(linea_status status) {
  require(status == LINEA_OK || linea_last_error_message()[0] != '\0');
}

double any_double(FuzzedDataProvider& in, double scale) {
  switch (in.ConsumeIntegralInRange<int>(0, 15)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 0.0;
    case 4: return -scale;
    case 5: return 1e300;
    default: return scale * in.ConsumeFloatingPointInRange<double>(-2.0, 2.0);
  }
}

int32_t any_index(FuzzedDataProvider& in, size_t count) {
  switch (in.ConsumeIntegralInRange<int>(0, 9)) {
    case 0: return -1;
    case 1: return static_cast<int32_t>(count);
    case 2: return std::numeric_limits<int32_t>::max();
    default: return count ? in.ConsumeIntegralInRange<int32_t>(0, static_cast<int32_t>(count) - 1) : 0;
  }
}

// Some sizes are absurd on purpose: the library must refuse them, not allocate them.
size_t any_count(FuzzedDataProvider& in, size_t real) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0: return 0;
    case 1: return real ? real - 1 : 0;
    case 2: return std::numeric_limits<size_t>::max() / 2;
    default: return real;
  }
}

TestMesh builtin_mesh(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: return linea::test::cube();
    case 1: return linea::test::torus(in.ConsumeIntegralInRange(3, 8), in.ConsumeIntegralInRange(3, 6));
    case 2: return linea::test::octahedron();
    case 3: return linea::test::mixed_polygons();
    case 4: return linea::test::uv_sphere(in.ConsumeIntegralInRange(3, 6), in.ConsumeIntegralInRange(3, 8));
    default: {
      const double a = in.ConsumeFloatingPointInRange<double>(-0.2, 0.2);
      return linea::test::grid(in.ConsumeIntegralInRange(1, 10), in.ConsumeIntegralInRange(1, 8),
                               [a](int i, int j) { return a * i * j; });
    }
  }
}

// Random arrays with mostly valid indices: exercises the mesh checks.
TestMesh raw_mesh(FuzzedDataProvider& in) {
  TestMesh m;
  const int nv = in.ConsumeIntegralInRange(0, 12);
  for (int v = 0; v < nv; ++v) m.add_vertex(any_double(in, 1), any_double(in, 1), any_double(in, 1));
  const int nf = in.ConsumeIntegralInRange(0, 10);
  for (int f = 0; f < nf; ++f) {
    const int size = in.ConsumeIntegralInRange(1, 6);
    m.face_sizes.push_back(in.ConsumeBool() ? size : any_index(in, 8));
    for (int k = 0; k < size; ++k) m.face_vertices.push_back(any_index(in, nv));
  }
  return m;
}

struct Neighbours {
  std::vector<std::vector<int32_t>> of;
  double mean_edge = 1.0;
};

Neighbours neighbours_of(linea_surface s) {
  Neighbours n;
  size_t nv = 0, nf = 0, nfv = 0;
  if (linea_surface_level_counts(s, 0, &nv, &nf, &nfv) != LINEA_OK) return n;
  std::vector<double> p(3 * nv);
  std::vector<int32_t> sizes(nf), verts(nfv);
  require(linea_surface_level_positions(s, 0, p.data(), nv) == LINEA_OK);
  require(linea_surface_level_faces(s, 0, sizes.data(), nf, verts.data(), nfv) == LINEA_OK);
  n.of.resize(nv);
  double total = 0;
  size_t offset = 0, edges = 0;
  for (size_t f = 0; f < nf; ++f) {
    for (int32_t k = 0; k < sizes[f]; ++k) {
      const int32_t a = verts[offset + k], b = verts[offset + (k + 1) % sizes[f]];
      n.of[a].push_back(b);
      total += std::hypot(p[3 * a] - p[3 * b], p[3 * a + 1] - p[3 * b + 1], p[3 * a + 2] - p[3 * b + 2]);
      ++edges;
    }
    offset += sizes[f];
  }
  if (edges) n.mean_edge = total / edges;
  return n;
}

// A path walked along edges from a random vertex, sometimes spoilt on purpose.
std::vector<int32_t> directrix(FuzzedDataProvider& in, const Neighbours& n) {
  std::vector<int32_t> path;
  if (n.of.empty()) return path;
  const int length = in.ConsumeIntegralInRange(1, 8);
  int32_t v = in.ConsumeIntegralInRange<int32_t>(0, static_cast<int32_t>(n.of.size()) - 1);
  path.push_back(v);
  for (int i = 1; i < length && !n.of[v].empty(); ++i) {
    v = n.of[v][in.ConsumeIntegralInRange<size_t>(0, n.of[v].size() - 1)];
    path.push_back(v);
  }
  if (in.ConsumeIntegralInRange(0, 7) == 0 && !path.empty())
    path[in.ConsumeIntegralInRange<size_t>(0, path.size() - 1)] = any_index(in, n.of.size());
  return path;
}

// Everything a sweep call borrows, kept alive for the call.
struct SweepInput {
  linea_sweep_params params;
  std::vector<double> section;
  std::vector<int32_t> path;
  std::vector<linea_portion> portions;
  std::vector<double> curve;
};

void fill_sweep(FuzzedDataProvider& in, const Neighbours& n, SweepInput& s) {
  linea_sweep_params_init(&s.params);
  linea_sweep_params& p = s.params;
  p.feature_class = static_cast<linea_feature_class>(in.ConsumeIntegralInRange(-1, 6));
  const double w = n.mean_edge * in.ConsumeFloatingPointInRange<double>(0.05, 1.5);
  s.section = {-w, 0, 0, -w / 2, 0, w, w / 2, 0, w, w, 0, 0};
  const int extra = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < extra; ++i) s.section[in.ConsumeIntegralInRange(0, 11)] = any_double(in, w);
  p.section_points = in.ConsumeIntegralInRange(0, 15) ? s.section.data() : nullptr;
  p.section_point_count = in.ConsumeIntegralInRange<size_t>(0, 4);
  p.section_kind = static_cast<linea_section_kind>(in.ConsumeIntegralInRange(-1, 2));
  p.section_closed = in.ConsumeIntegralInRange(0, 7) == 0;
  s.path = directrix(in, n);
  p.directrix = s.path.data();
  p.directrix_count = in.ConsumeIntegralInRange(0, 15) ? s.path.size() : any_count(in, s.path.size());
  p.directrix_closed = in.ConsumeIntegralInRange(0, 5) == 0;
  p.behaviour = static_cast<linea_behaviour>(in.ConsumeIntegralInRange(-1, 3));
  p.k = in.ConsumeBool() ? 1.0 : any_double(in, 1);
  p.k0 = in.ConsumeBool() ? 0.5 : any_double(in, 1);
  p.k1 = in.ConsumeBool() ? 1.5 : any_double(in, 1);
  const int portions = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < portions; ++i) {
    s.portions.push_back({in.ConsumeIntegralInRange<int32_t>(-1, 8),
                          static_cast<linea_portion_law>(in.ConsumeIntegralInRange(-1, 2)),
                          any_double(in, 1), any_double(in, 1)});
  }
  p.portions = s.portions.data();
  p.portion_count = in.ConsumeIntegralInRange(0, 7) ? s.portions.size() : any_count(in, s.portions.size());
  if (in.ConsumeIntegralInRange(0, 7) == 0) p.alpha = any_double(in, 1);
  p.scale_width = in.ConsumeIntegralInRange(0, 3) != 0;
  p.scale_height = in.ConsumeIntegralInRange(0, 3) != 0;
  p.insertion_level = in.ConsumeIntegralInRange(-2, 2);
  p.crease_sharpness = in.ConsumeBool() ? 0.0 : any_double(in, 5);
  if (in.ConsumeIntegralInRange(0, 5) == 0) {
    // A polyline through the path's vertices instead of the path itself.
    for (int i = 0; i < 3 * in.ConsumeIntegralInRange(2, 5); ++i) s.curve.push_back(any_double(in, 1));
    p.directrix_count = 0;
    p.directrix_curve = s.curve.data();
    p.directrix_curve_count = s.curve.size() / 3;
    p.snap_tolerance = any_double(in, n.mean_edge);
  }
  if (in.ConsumeIntegralInRange(0, 15) == 0) p.struct_size = in.ConsumeIntegral<size_t>();
}

class Driver {
 public:
  explicit Driver(FuzzedDataProvider& in) : in_(in) {}
  ~Driver() {
    for (linea_surface s : surfaces_) linea_surface_release(s);
    for (linea_bspline b : bsplines_) linea_bspline_release(b);
    for (linea_edit e : edits_) linea_edit_release(e);
    for (linea_diagnostics d : diagnostics_) linea_diagnostics_release(d);
  }

  void step() {
    switch (in_.ConsumeIntegralInRange(0, 17)) {
      case 0: create_builtin(); break;
      case 1: create_raw(); break;
      case 2: refine(); break;
      case 3: creases(); break;
      case 4: case 5: insert(); break;
      case 6: insert_pattern(); break;
      case 7: insert_generated(); break;
      case 8: clone(); break;
      case 9: release(); break;
      case 10: misuse(); break;
      case 11: bspline_create(); break;
      case 12: charline(); break;
      case 13: limit(); break;
      case 14: check(); break;
      case 15: edit_queries(); break;
      case 16: diagnostics_queries(); break;
      default: level_queries(); break;
    }
  }

 private:
  // A live surface (or NULL when there is none).
  linea_surface surface() {
    if (surfaces_.empty()) return nullptr;
    return surfaces_[in_.ConsumeIntegralInRange<size_t>(0, surfaces_.size() - 1)];
  }

  // Runs a call that may change `s`; when it fails, `s` must be as it was.
  template <typename Call>
  linea_status changing(linea_surface s, Call call) {
    const uint64_t before = s ? linea::test::surface_hash(s) : 0;
    const linea_status status = call();
    require_message(status);
    if (status != LINEA_OK && s) require(linea::test::surface_hash(s) == before);
    return status;
  }

  void keep(linea_surface s) {
    if (surfaces_.size() >= 4) {
      linea_surface_release(s);
      return;
    }
    surfaces_.push_back(s);
  }

  void create_builtin() {
    const TestMesh m = builtin_mesh(in_);
    linea_surface_options options;
    linea_surface_options_init(&options);
    options.scheme = static_cast<linea_scheme>(in_.ConsumeIntegralInRange(-1, 3));
    options.boundary = static_cast<linea_boundary>(in_.ConsumeIntegralInRange(-1, 3));
    if (in_.ConsumeIntegralInRange(0, 7) == 0) options.struct_size = in_.ConsumeIntegral<uint8_t>();
    linea_surface s = nullptr;
    const linea_status status = linea_surface_create(
        in_.ConsumeBool() ? &options : nullptr, m.positions.data(), m.vertex_count(),
        m.face_sizes.data(), m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), &s);
    require_message(status);
    require((status == LINEA_OK) == (s != nullptr));
    if (s) keep(s);
  }

  void create_raw() {
    const TestMesh m = raw_mesh(in_);
    linea_surface s = nullptr;
    const linea_status status = linea_surface_create(
        nullptr, in_.ConsumeIntegralInRange(0, 9) ? m.positions.data() : nullptr,
        any_count(in_, m.vertex_count()), m.face_sizes.data(), any_count(in_, m.face_sizes.size()),
        m.face_vertices.data(), any_count(in_, m.face_vertices.size()), &s);
    require_message(status);
    require((status == LINEA_OK) == (s != nullptr));
    if (s) keep(s);
  }

  void refine() {
    linea_surface s = surface();
    static const int32_t levels[] = {-1, 0, 1, 2, 2, 3, 11, std::numeric_limits<int32_t>::max()};
    const int32_t level = levels[in_.ConsumeIntegralInRange(0, 7)];
    linea_surface_info info;
    info.struct_size = sizeof(info);
    // Level 3 of a big control mesh is slow, not wrong: keep the runs fast.
    if (s && level == 3 && linea_surface_get_info(s, &info) == LINEA_OK && info.face_count > 64) return;
    changing(s, [&] { return linea_surface_refine(s, level); });
  }

  void creases() {
    linea_surface s = surface();
    const Neighbours n = s ? neighbours_of(s) : Neighbours{};
    const int32_t v0 = any_index(in_, n.of.size());
    int32_t v1 = any_index(in_, n.of.size());
    if (v0 >= 0 && static_cast<size_t>(v0) < n.of.size() && !n.of[v0].empty() && in_.ConsumeBool())
      v1 = n.of[v0][in_.ConsumeIntegralInRange<size_t>(0, n.of[v0].size() - 1)];
    const double sharpness = in_.ConsumeBool() ? in_.ConsumeFloatingPointInRange<double>(0, 12)
                                               : any_double(in_, 3);
    double read = 0;
    if (in_.ConsumeBool()) {
      changing(s, [&] { return linea_surface_set_edge_sharpness(s, v0, v1, sharpness); });
      require_message(linea_surface_get_edge_sharpness(s, v0, v1, &read));
    } else {
      changing(s, [&] { return linea_surface_set_vertex_sharpness(s, v0, sharpness); });
      require_message(linea_surface_get_vertex_sharpness(s, v0, &read));
    }
  }

  void keep_results(linea_edit* edits, size_t count, linea_diagnostics d) {
    for (size_t i = 0; i < count; ++i) {
      if (!edits[i]) continue;
      if (edits_.size() < 4) edits_.push_back(edits[i]); else linea_edit_release(edits[i]);
    }
    if (d) {
      if (diagnostics_.size() < 4) diagnostics_.push_back(d); else linea_diagnostics_release(d);
    }
  }

  void insert() {
    linea_surface s = surface();
    SweepInput input;
    fill_sweep(in_, s ? neighbours_of(s) : Neighbours{}, input);
    linea_edit edit = nullptr;
    linea_diagnostics d = nullptr;
    const bool want_edit = in_.ConsumeBool(), want_diagnostics = in_.ConsumeBool();
    changing(s, [&] {
      return linea_surface_insert_sweep(s, in_.ConsumeIntegralInRange(0, 15) ? &input.params : nullptr,
                                        want_edit ? &edit : nullptr,
                                        want_diagnostics ? &d : nullptr);
    });
    keep_results(&edit, 1, d);
  }

  void insert_pattern() {
    linea_surface s = surface();
    const Neighbours n = s ? neighbours_of(s) : Neighbours{};
    SweepInput input;
    fill_sweep(in_, n, input);
    const size_t members = in_.ConsumeIntegralInRange<size_t>(1, 4);
    std::vector<int32_t> paths;
    std::vector<size_t> counts;
    std::vector<int32_t> closed;
    for (size_t m = 0; m < members; ++m) {
      const std::vector<int32_t> path = directrix(in_, n);
      paths.insert(paths.end(), path.begin(), path.end());
      counts.push_back(path.size());
      closed.push_back(in_.ConsumeIntegralInRange(0, 5) == 0);
    }
    if (in_.ConsumeIntegralInRange(0, 7) == 0 && !counts.empty()) counts[0] = any_count(in_, counts[0]);
    std::vector<linea_edit> edits(members, nullptr);
    linea_diagnostics d = nullptr;
    const size_t count = in_.ConsumeIntegralInRange(0, 9) ? members : any_count(in_, members);
    changing(s, [&] {
      return linea_surface_insert_sweep_pattern(s, &input.params, paths.data(), counts.data(),
                                                in_.ConsumeBool() ? closed.data() : nullptr, count,
                                                in_.ConsumeBool() ? edits.data() : nullptr, &d);
    });
    keep_results(edits.data(), edits.size(), d);
  }

  void insert_generated() {
    linea_surface s = surface();
    const Neighbours n = s ? neighbours_of(s) : Neighbours{};
    SweepInput input;
    fill_sweep(in_, n, input);
    linea_pattern_transform t;
    linea_pattern_transform_init(&t);
    t.kind = static_cast<linea_pattern_kind>(in_.ConsumeIntegralInRange(-1, 2));
    for (int i = 0; i < 3; ++i) {
      t.step[i] = in_.ConsumeBool() ? 0.0 : any_double(in_, 2 * n.mean_edge);
      t.axis_point[i] = in_.ConsumeBool() ? 0.0 : any_double(in_, 1);
      t.axis_direction[i] = in_.ConsumeBool() ? (i == 2) : any_double(in_, 1);
    }
    t.angle = any_double(in_, 1);
    const int32_t count = in_.ConsumeIntegralInRange<int32_t>(-1, 4);
    std::vector<linea_edit> edits(5, nullptr);
    linea_diagnostics d = nullptr;
    changing(s, [&] {
      return linea_surface_insert_sweep_generated_pattern(s, &input.params, count, &t,
                                                          in_.ConsumeBool() ? edits.data() : nullptr,
                                                          &d);
    });
    keep_results(edits.data(), edits.size(), d);
  }

  void clone() {
    linea_surface s = surface(), copy = nullptr;
    const uint64_t before = s ? linea::test::surface_hash(s) : 0;
    const linea_status status = linea_surface_clone(s, &copy);
    require_message(status);
    if (status == LINEA_OK) {
      require(linea::test::surface_hash(copy) == before);
      keep(copy);
    }
  }

  void release() {
    const int kind = in_.ConsumeIntegralInRange(0, 3);
    auto drop = [&](auto& list, auto release_call) {
      if (list.empty()) return;
      const size_t i = in_.ConsumeIntegralInRange<size_t>(0, list.size() - 1);
      dead_.push_back(list[i]);
      release_call(list[i]);
      list.erase(list.begin() + i);
    };
    if (kind == 0) drop(surfaces_, linea_surface_release);
    if (kind == 1) drop(bsplines_, linea_bspline_release);
    if (kind == 2) drop(edits_, linea_edit_release);
    if (kind == 3) drop(diagnostics_, linea_diagnostics_release);
  }

  // A pointer that is not a live surface: released, of another kind, or junk.
  void* bad_handle() {
    std::vector<void*> candidates(dead_.begin(), dead_.end());
    for (linea_bspline b : bsplines_) candidates.push_back(b);
    for (linea_edit e : edits_) candidates.push_back(e);
    for (linea_diagnostics d : diagnostics_) candidates.push_back(d);
    candidates.push_back(&junk_);
    return candidates[in_.ConsumeIntegralInRange<size_t>(0, candidates.size() - 1)];
  }

  void misuse() {
    void* h = bad_handle();
    // h may have been reused by a newer live handle; only kinds it is not are tried.
    linea_surface as_surface = static_cast<linea_surface>(h);
    bool live_surface = false;
    for (linea_surface s : surfaces_) live_surface |= s == as_surface;
    size_t count = 0;
    double p[3];
    linea_status status = LINEA_OK;
    switch (in_.ConsumeIntegralInRange(0, 5)) {
      case 0:
        if (live_surface) return;
        status = linea_surface_refine(as_surface, 1);
        break;
      case 1:
        if (live_surface) return;
        status = linea_surface_level_crease_count(as_surface, 0, &count);
        break;
      case 2:
        if (live_surface) return;
        status = linea_surface_limit_evaluate(as_surface, 0, 0.5, 0.5, p, nullptr, nullptr, nullptr);
        break;
      case 3: {
        bool live = false;
        for (linea_bspline b : bsplines_) live |= b == static_cast<linea_bspline>(h);
        if (live) return;
        status = linea_bspline_evaluate(static_cast<linea_bspline>(h), 0.5, 0.5, p, nullptr, nullptr,
                                        nullptr, nullptr, nullptr);
        break;
      }
      case 4: {
        bool live = false;
        for (linea_edit e : edits_) live |= e == static_cast<linea_edit>(h);
        if (live) return;
        linea_edit_summary summary;
        summary.struct_size = sizeof(summary);
        status = linea_edit_get_summary(static_cast<linea_edit>(h), &summary);
        break;
      }
      default: {
        bool live = false;
        for (linea_diagnostics d : diagnostics_) live |= d == static_cast<linea_diagnostics>(h);
        if (live) return;
        status = linea_diagnostics_count(static_cast<linea_diagnostics>(h), &count);
        break;
      }
    }
    require(status == LINEA_ERROR_INVALID_HANDLE);
    require(linea_last_error_message()[0] != '\0');
  }

  void bspline_create() {
    const int32_t du = in_.ConsumeIntegralInRange(0, 4), dv = in_.ConsumeIntegralInRange(0, 4);
    const int32_t nu = in_.ConsumeIntegralInRange(0, 9), nv = in_.ConsumeIntegralInRange(0, 9);
    const double size = 10.0;
    std::vector<double> points;
    for (int32_t i = 0; i < nu; ++i)
      for (int32_t j = 0; j < nv; ++j)
        points.insert(points.end(), {size * i / std::max(nu - 1, 1), size * j / std::max(nv - 1, 1),
                                     in_.ConsumeBool() ? 0.0 : any_double(in_, 0.5)});
    std::vector<double> weights(points.size() / 3, 1.0);
    if (!weights.empty() && in_.ConsumeBool()) weights[in_.ConsumeIntegralInRange<size_t>(0, weights.size() - 1)] = any_double(in_, 1);
    std::vector<double> knots;
    const bool own_knots = in_.ConsumeIntegralInRange(0, 3) == 0;
    if (own_knots) {
      for (int i = 0; i < nu + du + 1; ++i) knots.push_back(in_.ConsumeFloatingPointInRange<double>(0, 1));
      std::sort(knots.begin(), knots.end());
    }
    linea_bspline b = nullptr;
    const linea_status status = linea_bspline_create(
        du, dv, nu, nv, own_knots ? knots.data() : nullptr, any_count(in_, knots.size()), nullptr, 0,
        points.data(), in_.ConsumeBool() ? weights.data() : nullptr, &b);
    require_message(status);
    if (!b) return;
    if (bsplines_.size() >= 2) linea_bspline_release(b); else bsplines_.push_back(b);
  }

  // A character line on a B-spline patch or, on a surface, around one of its
  // control vertices (where it may or may not fit), with random settings,
  // extra target lines and a per-line report buffer of random capacity.
  void charline() {
    const bool on_surface = !surfaces_.empty() && (bsplines_.empty() || in_.ConsumeBool());
    if (!on_surface && bsplines_.empty()) return;
    linea_surface s = on_surface ? surface() : nullptr;
    linea_bspline b =
        on_surface ? nullptr : bsplines_[in_.ConsumeIntegralInRange<size_t>(0, bsplines_.size() - 1)];
    double centre[3] = {5.0, 5.0, 0.0};
    double lift = 0.3;
    if (on_surface) {
      size_t nv = 0, nf = 0, nfv = 0;
      linea_surface_level_counts(s, 0, &nv, &nf, &nfv);
      std::vector<double> positions(3 * nv);
      if (nv == 0 || linea_surface_level_positions(s, 0, positions.data(), nv) != LINEA_OK) return;
      const size_t v = in_.ConsumeIntegralInRange<size_t>(0, nv - 1);
      for (int c = 0; c < 3; ++c) centre[c] = positions[3 * v + static_cast<size_t>(c)];
      lift = 0.05;
    }
    linea_charline_params params;
    linea_charline_params_init(&params);
    std::vector<double> target, limiting;
    const int nt = in_.ConsumeIntegralInRange(0, 4);
    for (int i = 0; i < nt; ++i)
      target.insert(target.end(), {centre[0] - 0.3 + i * 0.2, centre[1], centre[2] + any_double(in_, lift)});
    const int nl = in_.ConsumeIntegralInRange(0, 24);
    const double r = on_surface ? in_.ConsumeFloatingPointInRange<double>(0.1, 1.0)
                                : in_.ConsumeFloatingPointInRange<double>(0.5, 6.0);
    for (int i = 0; i < nl; ++i)
      limiting.insert(limiting.end(), {centre[0] + r * std::cos(6.283185307 * i / nl),
                                       centre[1] + r * std::sin(6.283185307 * i / nl), centre[2]});
    if (nl > 0 && in_.ConsumeIntegralInRange(0, 7)) limiting.insert(limiting.end(), {limiting[0], limiting[1], limiting[2]});
    params.target = target.data();
    params.target_count = in_.ConsumeIntegralInRange(0, 9) ? target.size() / 3 : any_count(in_, target.size() / 3);
    params.limiting = limiting.data();
    params.limiting_count = limiting.size() / 3;
    params.law = static_cast<linea_charline_law>(in_.ConsumeIntegralInRange(-1, 3));
    params.target_points = in_.ConsumeIntegralInRange(-1, 12);
    params.limiting_points = in_.ConsumeIntegralInRange(-1, 40);
    params.tangency = static_cast<linea_charline_tangency>(in_.ConsumeIntegralInRange(-1, 4));
    if (in_.ConsumeBool()) params.relaxation = any_double(in_, 0.3);
    if (in_.ConsumeBool()) params.adaptive_epsilon = any_double(in_, 1e-3);
    params.max_steps = in_.ConsumeIntegralInRange(-1, 3);
    params.knots_auto = in_.ConsumeBool();
    params.sliding = in_.ConsumeIntegralInRange(0, 3) == 0;
    if (in_.ConsumeIntegralInRange(0, 3) == 0) params.target_accuracy = any_double(in_, 1e-3);
    if (in_.ConsumeIntegralInRange(0, 3) == 0) {
      params.twist_start = any_double(in_, 30.0);
      params.twist_end = any_double(in_, 30.0);
    }
    // Extra target lines: shifted copies of the first, or NULL with a count.
    std::vector<std::vector<double>> extra_points(static_cast<size_t>(in_.ConsumeIntegralInRange(0, 2)));
    std::vector<linea_charline_target> extra(extra_points.size());
    for (size_t k = 0; k < extra.size(); ++k) {
      extra_points[k] = target;
      for (size_t i = 1; i < extra_points[k].size(); i += 3) extra_points[k][i] += 0.15 * static_cast<double>(k + 1);
      extra[k].points = in_.ConsumeIntegralInRange(0, 9) ? extra_points[k].data() : nullptr;
      extra[k].count = in_.ConsumeIntegralInRange(0, 9) ? extra_points[k].size() / 3 : any_count(in_, extra_points[k].size() / 3);
    }
    params.extra_targets = extra.empty() && in_.ConsumeBool() ? nullptr : extra.data();
    params.extra_target_count = in_.ConsumeIntegralInRange(0, 9) ? extra.size() : any_count(in_, extra.size());
    if (params.extra_targets != nullptr && params.extra_target_count > extra.size()) params.extra_target_count = extra.size();
    linea_charline_report report;
    std::memset(&report, 0, sizeof(report));
    report.struct_size = in_.ConsumeIntegralInRange(0, 9) ? sizeof(report) : in_.ConsumeIntegral<uint8_t>();
    std::vector<linea_charline_line_report> lines(static_cast<size_t>(in_.ConsumeIntegralInRange(0, 4)));
    if (in_.ConsumeBool()) {
      report.lines = lines.empty() ? nullptr : lines.data();
      report.line_capacity = in_.ConsumeIntegralInRange(0, 9) ? lines.size() : any_count(in_, lines.size());
      if (report.lines != nullptr && report.line_capacity > lines.size()) report.line_capacity = lines.size();
    }
    linea_charline_report* out = in_.ConsumeBool() ? &report : nullptr;
    if (on_surface) {
      const uint64_t before = linea::test::surface_hash(s);
      const linea_status status = linea_surface_apply_character_line(s, &params, out);
      require_message(status);
      if (status != LINEA_OK) require(linea::test::surface_hash(s) == before);
      return;
    }
    const uint64_t before = linea::test::bspline_hash(b);
    const linea_status status = linea_bspline_apply_character_line(b, &params, out);
    require_message(status);
    if (status != LINEA_OK) require(linea::test::bspline_hash(b) == before);
  }

  void limit() {
    linea_surface s = surface();
    size_t nv = 0, nf = 0, nfv = 0;
    if (s) linea_surface_level_counts(s, 0, &nv, &nf, &nfv);
    double p[3], du[3], dv[3], n[3];
    const uint64_t before = s ? linea::test::surface_hash(s) : 0;
    require_message(linea_surface_limit_evaluate(s, any_index(in_, nf), any_double(in_, 0.5),
                                                 any_double(in_, 0.5), in_.ConsumeIntegralInRange(0, 9) ? p : nullptr,
                                                 in_.ConsumeBool() ? du : nullptr,
                                                 in_.ConsumeBool() ? dv : nullptr, in_.ConsumeBool() ? n : nullptr));
    const int32_t level = in_.ConsumeIntegralInRange(-1, 3);
    size_t lv = 0;
    if (s) linea_surface_level_counts(s, level, &lv, &nf, &nfv);
    const size_t capacity = any_count(in_, lv);
    std::vector<double> a(3 * std::min<size_t>(capacity, lv) + 3), b(a.size());
    const size_t safe = std::min<size_t>(capacity, lv);
    if (in_.ConsumeBool())
      require_message(linea_surface_limit_points(s, level, a.data(), in_.ConsumeBool() ? b.data() : nullptr, safe));
    else
      require_message(linea_surface_limit_curvature(s, level, a.data(), in_.ConsumeBool() ? b.data() : nullptr, safe));
    if (s) require(linea::test::surface_hash(s) == before);
  }

  void check() {
    linea_surface s = surface();
    SweepInput input;
    fill_sweep(in_, s ? neighbours_of(s) : Neighbours{}, input);
    linea_diagnostics d = nullptr;
    const uint64_t before = s ? linea::test::surface_hash(s) : 0;
    require_message(linea_surface_check_sweep(s, &input.params, in_.ConsumeIntegralInRange(0, 9) ? &d : nullptr));
    if (s) require(linea::test::surface_hash(s) == before);
    keep_results(nullptr, 0, d);
  }

  void edit_queries() {
    if (edits_.empty()) return;
    linea_edit e = edits_[in_.ConsumeIntegralInRange<size_t>(0, edits_.size() - 1)];
    linea_edit_summary summary;
    summary.struct_size = sizeof(summary);
    require(linea_edit_get_summary(e, &summary) == LINEA_OK);
    // Buffers exactly as large as the capacities passed: a too-small capacity must be refused.
    const size_t vc = std::min(any_count(in_, summary.added_vertex_count), summary.added_vertex_count + 1);
    std::vector<int32_t> indices(vc + 1);
    std::vector<double> positions(3 * (vc + 1));
    require_message(linea_edit_added_vertices(e, indices.data(), positions.data(), vc));
    const size_t fc = std::min(any_count(in_, summary.added_face_count), summary.added_face_count);
    const size_t fvc = std::min(any_count(in_, summary.added_face_vertex_count), summary.added_face_vertex_count);
    std::vector<int32_t> fi(fc + 1), fs(fc + 1), fv(fvc + 1);
    require_message(linea_edit_added_faces(e, fi.data(), fs.data(), fc, fv.data(), fvc));
    const size_t rv = std::min(any_count(in_, summary.removed_vertex_count), summary.removed_vertex_count);
    const size_t rf = std::min(any_count(in_, summary.removed_face_count), summary.removed_face_count);
    std::vector<int32_t> a(rv + 1), b(rf + 1);
    require_message(linea_edit_removed(e, in_.ConsumeBool() ? a.data() : nullptr, rv, b.data(), rf));
    const size_t mv = std::min(any_count(in_, summary.moved_vertex_count), summary.moved_vertex_count);
    const size_t mf = std::min(any_count(in_, summary.moved_face_count), summary.moved_face_count);
    std::vector<int32_t> v1(mv + 1), v2(mv + 1), f1(mf + 1), f2(mf + 1);
    require_message(linea_edit_moved(e, v1.data(), v2.data(), mv, f1.data(), f2.data(), mf));
  }

  void diagnostics_queries() {
    if (diagnostics_.empty()) return;
    linea_diagnostics d = diagnostics_[in_.ConsumeIntegralInRange<size_t>(0, diagnostics_.size() - 1)];
    size_t count = 0;
    require(linea_diagnostics_count(d, &count) == LINEA_OK);
    int32_t code = 0;
    const char* parameter = nullptr;
    const char* message = nullptr;
    const size_t index = any_count(in_, count);
    const linea_status status = linea_diagnostics_get(d, index, &code, &parameter, &message);
    require_message(status);
    if (status == LINEA_OK) {
      require(index < count && parameter && message);
      require(linea_diagnostic_code_name(code) != nullptr);
    }
    require(linea_diagnostic_code_name(in_.ConsumeIntegral<int32_t>()) != nullptr);
  }

  void level_queries() {
    linea_surface s = surface();
    const int32_t level = in_.ConsumeIntegralInRange(-1, 4);
    size_t nv = 0, nf = 0, nfv = 0, nc = 0;
    require_message(linea_surface_level_counts(s, level, in_.ConsumeIntegralInRange(0, 9) ? &nv : nullptr, &nf, &nfv));
    const size_t pc = std::min(any_count(in_, nv), nv), fc = std::min(any_count(in_, nf), nf);
    const size_t fvc = std::min(any_count(in_, nfv), nfv);
    std::vector<double> p(3 * pc + 3);
    std::vector<int32_t> sizes(fc + 1), verts(fvc + 1);
    require_message(linea_surface_level_positions(s, level, p.data(), pc));
    require_message(linea_surface_level_faces(s, level, sizes.data(), fc, verts.data(), fvc));
    require_message(linea_surface_level_crease_count(s, level, &nc));
    const size_t cc = std::min(any_count(in_, nc), nc);
    std::vector<int32_t> cv(2 * cc + 2);
    std::vector<double> sh(cc + 1);
    require_message(linea_surface_level_creases(s, level, cv.data(), sh.data(), cc));
  }

  FuzzedDataProvider& in_;
  std::vector<linea_surface> surfaces_;
  std::vector<linea_bspline> bsplines_;
  std::vector<linea_edit> edits_;
  std::vector<linea_diagnostics> diagnostics_;
  std::vector<void*> dead_;
  double junk_[16] = {};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  Driver driver(in);
  for (int steps = 0; steps < 24 && in.remaining_bytes() > 0; ++steps) driver.step();
  return 0;
}
