// Robustness sweep over a folder of meshes: load, refine, insert random features, check every result.
//
//   robustness_sweep [--trials N] [--seed S] FILE...
//
// For each mesh that loads, N random features are inserted into a copy
// through the C API: a random class (rib, groove, bump, cavity along a
// directrix of 2..7 vertices walked at random along edges; boss, pocket on
// the outline of a random vertex's faces, rising along its normal), a random
// behaviour (constant, monotone, or mixed with two portions), a section
// scaled to the mesh's mean edge length. Every attempt must either succeed
// with the sweep issue's properties or be refused with diagnostics and no
// change; anything else is counted as broken and printed. The properties: the
// edit maps every kept vertex to the same position, bit for bit, and every
// kept face to the same loop; no position is NaN; the result reads back as a
// valid 2-manifold, keeps its Euler characteristic and boundary loops, and
// refines. The counts per class, and the diagnostic codes seen, are printed
// at the end (docs/reliability.md records them).
#include <linea/linea.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

const char* const usage =
    "usage: robustness_sweep [--trials N] [--seed S] FILE...\n"
    "  Loads each mesh file (OBJ, PLY, OFF), then inserts N random sweep features\n"
    "  (default 20) into a copy of it, seeded with S (default 42), and checks that\n"
    "  every attempt either keeps the sweep properties or is refused with\n"
    "  diagnostics and no change. Prints the counts per class and the diagnostic\n"
    "  codes; exits 1 if any attempt broke a property or crashed.\n";

struct Mesh {
  std::vector<double> positions;
  std::vector<int32_t> sizes, vertices, offsets;  // faces; offsets[f] into vertices
  std::vector<std::set<int32_t>> neighbours;
  std::vector<std::vector<int32_t>> vertex_faces;
  std::vector<char> on_boundary;
  double mean_edge = 0.0;
};

Mesh read_mesh(linea_surface s) {
  size_t nv = 0, nf = 0, nfv = 0;
  linea_surface_level_counts(s, 0, &nv, &nf, &nfv);
  Mesh m;
  m.positions.resize(3 * nv);
  m.sizes.resize(nf);
  m.vertices.resize(nfv);
  linea_surface_level_positions(s, 0, m.positions.data(), nv);
  linea_surface_level_faces(s, 0, m.sizes.data(), nf, m.vertices.data(), nfv);
  m.neighbours.resize(nv);
  m.vertex_faces.resize(nv);
  m.on_boundary.assign(nv, 0);
  std::map<std::pair<int32_t, int32_t>, int> edge_uses;
  size_t offset = 0, edges = 0;
  for (size_t f = 0; f < nf; ++f) {
    m.offsets.push_back(static_cast<int32_t>(offset));
    for (int32_t k = 0; k < m.sizes[f]; ++k) {
      const int32_t a = m.vertices[offset + k], b = m.vertices[offset + (k + 1) % m.sizes[f]];
      m.neighbours[a].insert(b);
      m.neighbours[b].insert(a);
      m.vertex_faces[a].push_back(static_cast<int32_t>(f));
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
      m.mean_edge += std::hypot(std::hypot(m.positions[3 * a] - m.positions[3 * b],
                                           m.positions[3 * a + 1] - m.positions[3 * b + 1]),
                                m.positions[3 * a + 2] - m.positions[3 * b + 2]);
      ++edges;
    }
    offset += m.sizes[f];
  }
  for (const auto& [edge, uses] : edge_uses)
    if (uses == 1) m.on_boundary[edge.first] = m.on_boundary[edge.second] = 1;
  m.mean_edge /= std::max<size_t>(edges, 1);
  return m;
}

linea_surface_info info_of(linea_surface s) {
  linea_surface_info info;
  info.struct_size = sizeof(info);
  linea_surface_get_info(s, &info);
  return info;
}

// The loop of v's link (the far vertices of its faces, in fan order), or empty
// when v is on the boundary or its faces do not chain into one loop.
std::vector<int32_t> link_loop(const Mesh& m, int32_t v) {
  if (m.on_boundary[v] || m.vertex_faces[v].empty()) return {};
  std::map<int32_t, std::vector<int32_t>> chain_from;  // first far vertex -> the face's far vertices
  for (int32_t f : m.vertex_faces[v]) {
    const int32_t n = m.sizes[f], at = m.offsets[f];
    int32_t k = 0;
    while (m.vertices[at + k] != v) ++k;
    std::vector<int32_t> far;
    for (int32_t step = 1; step < n; ++step) far.push_back(m.vertices[at + (k + step) % n]);
    if (!chain_from.emplace(far.front(), far).second) return {};
  }
  std::vector<int32_t> loop;
  int32_t next = chain_from.begin()->first;
  for (size_t faces = 0; faces < chain_from.size(); ++faces) {
    const auto it = chain_from.find(next);
    if (it == chain_from.end()) return {};
    loop.insert(loop.end(), it->second.begin(), it->second.end() - 1);
    next = it->second.back();
  }
  if (next != chain_from.begin()->first) return {};
  return loop;
}

// The Newell normal of v's faces (unit, or zero when degenerate).
std::array<double, 3> vertex_normal(const Mesh& m, int32_t v) {
  std::array<double, 3> n{0, 0, 0};
  for (int32_t f : m.vertex_faces[v]) {
    for (int32_t k = 0; k < m.sizes[f]; ++k) {
      const double* a = &m.positions[3 * m.vertices[m.offsets[f] + k]];
      const double* b = &m.positions[3 * m.vertices[m.offsets[f] + (k + 1) % m.sizes[f]]];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
  }
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length > 0)
    for (double& c : n) c /= length;
  return n;
}

// Empty when the edit keeps every vertex and face outside the area as it was,
// else what differs: the result's arrays against the mesh before and the edit.
std::string edit_keeps_the_rest(const Mesh& before, linea_surface s, linea_edit edit) {
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  if (linea_edit_get_summary(edit, &summary) != LINEA_OK) return "no edit summary";
  std::vector<int32_t> removed_v(summary.removed_vertex_count), removed_f(summary.removed_face_count);
  std::vector<int32_t> from_v(summary.moved_vertex_count), to_v(summary.moved_vertex_count);
  std::vector<int32_t> from_f(summary.moved_face_count), to_f(summary.moved_face_count);
  linea_edit_removed(edit, removed_v.data(), removed_v.size(), removed_f.data(), removed_f.size());
  linea_edit_moved(edit, from_v.data(), to_v.data(), from_v.size(), from_f.data(), to_f.data(), from_f.size());
  const Mesh after = read_mesh(s);
  for (double x : after.positions)
    if (!std::isfinite(x)) return "a position is not finite";
  std::vector<int32_t> vertex_map(before.neighbours.size()), face_map(before.sizes.size());
  for (size_t v = 0; v < vertex_map.size(); ++v) vertex_map[v] = static_cast<int32_t>(v);
  for (size_t f = 0; f < face_map.size(); ++f) face_map[f] = static_cast<int32_t>(f);
  for (int32_t v : removed_v) vertex_map[v] = -1;
  for (int32_t f : removed_f) face_map[f] = -1;
  for (size_t i = 0; i < from_v.size(); ++i) vertex_map[from_v[i]] = to_v[i];
  for (size_t i = 0; i < from_f.size(); ++i) face_map[from_f[i]] = to_f[i];
  for (size_t v = 0; v < vertex_map.size(); ++v) {
    const int32_t to = vertex_map[v];
    if (to < 0) continue;
    if (static_cast<size_t>(to) >= after.neighbours.size() ||
        std::memcmp(&before.positions[3 * v], &after.positions[3 * to], 3 * sizeof(double)) != 0)
      return "kept vertex " + std::to_string(v) + " (now " + std::to_string(to) + ") moved";
  }
  for (size_t f = 0; f < face_map.size(); ++f) {
    const int32_t to = face_map[f];
    if (to < 0) continue;
    bool same = static_cast<size_t>(to) < after.sizes.size() && after.sizes[to] == before.sizes[f];
    for (int32_t k = 0; same && k < before.sizes[f]; ++k)
      same = vertex_map[before.vertices[before.offsets[f] + k]] == after.vertices[after.offsets[to] + k];
    if (!same) return "kept face " + std::to_string(f) + " (now " + std::to_string(to) + ") changed its loop";
  }
  return {};
}

const char* class_name(int feature_class) {
  static const char* const names[] = {"rib", "groove", "bump", "cavity", "boss", "pocket"};
  return feature_class >= 0 && feature_class < 6 ? names[feature_class] : "?";
}

// Counts of one class.
struct Tally {
  int inserted = 0, refused = 0, broken = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int trials = 20;
  unsigned seed = 42;
  std::vector<const char*> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(usage, stdout);
      return 0;
    } else if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) {
      trials = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (argv[i][0] == '-') {
      std::fprintf(stderr, "robustness_sweep: unknown option %s\n%s", argv[i], usage);
      return 2;
    } else {
      files.push_back(argv[i]);
    }
  }
  std::mt19937 rng(seed);
  int loaded = 0, not_loaded = 0;
  std::map<int, Tally> tallies;  // by linea_feature_class
  std::map<std::string, int> codes;
  const std::string scratch = "robustness_sweep_scratch.obj";
  for (const char* file : files) {
    linea_surface base = nullptr;
    if (linea_surface_create_from_file(file, nullptr, &base) != LINEA_OK) {
      ++not_loaded;
      std::printf("refused to load %s: %s\n", file, linea_last_error_message());
      continue;
    }
    ++loaded;
    const Mesh mesh = read_mesh(base);
    const linea_surface_info before = info_of(base);
    for (int trial = 0; trial < trials; ++trial) {
      const auto feature_class = static_cast<linea_feature_class>(rng() % 6);
      const bool region = feature_class == LINEA_FEATURE_BOSS || feature_class == LINEA_FEATURE_POCKET;
      int32_t start = static_cast<int32_t>(rng() % mesh.neighbours.size());
      // A boss or pocket stands on the faces around an interior vertex: a few tries to find one.
      for (int attempt = 0; region && attempt < 8 && link_loop(mesh, start).empty(); ++attempt)
        start = static_cast<int32_t>(rng() % mesh.neighbours.size());
      std::vector<int32_t> path{start};
      std::vector<double> section, curve;
      const double w = 0.3 * mesh.mean_edge;
      if (region) {
        // The outline of the start vertex's faces, rising along its normal.
        for (int32_t v : link_loop(mesh, start))
          section.insert(section.end(), &mesh.positions[3 * v], &mesh.positions[3 * v] + 3);
        const std::array<double, 3> n = vertex_normal(mesh, start);
        const double* p = &mesh.positions[3 * start];
        curve = {p[0], p[1], p[2], p[0] + 2 * w * n[0], p[1] + 2 * w * n[1], p[2] + 2 * w * n[2]};
      } else {
        const int length = 2 + static_cast<int>(rng() % 6);
        while (static_cast<int>(path.size()) < length) {
          std::vector<int32_t> next;
          for (int32_t w : mesh.neighbours[path.back()])
            if (std::find(path.begin(), path.end(), w) == path.end()) next.push_back(w);
          if (next.empty()) break;
          path.push_back(next[rng() % next.size()]);
        }
        section = {-w, 0, 0, -w / 2, 0, w, w / 2, 0, w, w, 0, 0};
      }
      linea_sweep_params p;
      linea_sweep_params_init(&p);
      p.feature_class = feature_class;
      const unsigned behaviour = rng() % 3;
      // Mixed: up to a maximum in the middle of the path, and down again.
      const linea_portion portions[] = {{0, LINEA_PORTION_MONOTONE, 0.5, 1.2},
                                        {static_cast<int32_t>(path.size() / 2), LINEA_PORTION_MONOTONE, 1.2, 0.5}};
      if (behaviour == 1) {
        p.behaviour = LINEA_BEHAVIOUR_MONOTONE;
        p.k0 = 0.5;
        p.k1 = 1.2;
      } else if (behaviour == 2 && !region && path.size() >= 3) {
        p.behaviour = LINEA_BEHAVIOUR_MIXED;
        p.portions = portions;
        p.portion_count = 2;
      }
      p.section_points = section.empty() ? nullptr : section.data();
      p.section_point_count = section.size() / 3;
      if (region) {
        p.section_closed = 1;
        p.directrix_curve = curve.data();
        p.directrix_curve_count = curve.size() / 3;
      } else {
        p.directrix = path.data();
        p.directrix_count = path.size();
      }
      Tally& tally = tallies[feature_class];
      linea_surface s = nullptr;
      linea_surface_clone(base, &s);
      linea_edit edit = nullptr;
      linea_diagnostics diagnostics = nullptr;
      const linea_status status = linea_surface_insert_sweep(s, &p, &edit, &diagnostics);
      if (status == LINEA_OK) {
        const std::string kept = edit_keeps_the_rest(mesh, s, edit);
        const linea_surface_info after = info_of(s);
        linea_surface back = nullptr;
        const bool reads_back = linea_surface_write_file(s, scratch.c_str(), 0) == LINEA_OK &&
                                linea_surface_create_from_file(scratch.c_str(), nullptr, &back) == LINEA_OK;
        const bool good = kept.empty() && reads_back && after.euler_characteristic == before.euler_characteristic &&
                          after.boundary_loop_count == before.boundary_loop_count &&
                          linea_surface_refine(s, 1) == LINEA_OK;
        linea_surface_release(back);
        if (good) {
          ++tally.inserted;
        } else {
          ++tally.broken;
          std::printf("BROKEN %s trial %d (%s, start vertex %d): euler %d -> %d, boundary loops %zu -> %zu %s %s\n",
                      file, trial, class_name(feature_class), start, before.euler_characteristic,
                      after.euler_characteristic, before.boundary_loop_count, after.boundary_loop_count,
                      kept.c_str(), reads_back ? "" : linea_last_error_message());
        }
      } else if (status == LINEA_ERROR_INVALID_ARGUMENT && diagnostics) {
        ++tally.refused;
        size_t n = 0;
        linea_diagnostics_count(diagnostics, &n);
        for (size_t i = 0; i < n; ++i) {
          int32_t code = 0;
          linea_diagnostics_get(diagnostics, i, &code, nullptr, nullptr);
          ++codes[linea_diagnostic_code_name(code)];
        }
        linea_surface_info unchanged = info_of(s);
        if (unchanged.vertex_count != before.vertex_count || unchanged.face_count != before.face_count) {
          --tally.refused;
          ++tally.broken;
          std::printf("BROKEN %s trial %d (%s): refused but the surface changed\n", file, trial,
                      class_name(feature_class));
        }
      } else {
        ++tally.broken;
        std::printf("BROKEN %s trial %d (%s, start vertex %d): %s %s\n", file, trial,
                    class_name(feature_class), start, linea_status_name(status),
                    linea_last_error_message());
      }
      linea_edit_release(edit);
      linea_diagnostics_release(diagnostics);
      linea_surface_release(s);
    }
    linea_surface_release(base);
  }
  std::remove(scratch.c_str());
  Tally total;
  std::printf("meshes: %d loaded, %d refused at load\n", loaded, not_loaded);
  for (const auto& [feature_class, tally] : tallies) {
    std::printf("  %-8s %6d inserted, %6d refused, %d broken\n",
                class_name(feature_class), tally.inserted,
                tally.refused, tally.broken);
    total.inserted += tally.inserted;
    total.refused += tally.refused;
    total.broken += tally.broken;
  }
  std::printf("features: %d inserted, %d refused with diagnostics, %d broken\n", total.inserted, total.refused,
              total.broken);
  for (const auto& [code, n] : codes) std::printf("  %-28s %d\n", code.c_str(), n);
  return total.broken == 0 ? 0 : 1;
}
