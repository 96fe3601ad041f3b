// Robustness sweep over a folder of meshes: load, refine, insert random features, check every result.
//
//   robustness_sweep [--trials N] [--seed S] FILE...
//
// For each mesh that loads, N random features (random class rib/groove/bump/
// cavity, constant or monotone, a directrix of 2..7 vertices walked at random
// along edges, a tent section scaled to the mesh's mean edge length) are
// inserted into a copy through the C API. Every attempt must either succeed
// with the sweep issue's properties (the result reads back as a valid
// 2-manifold, the Euler characteristic and the boundary loops are unchanged,
// it refines) or be refused with diagnostics; anything else is counted as
// broken and printed. The counts, and the diagnostic codes seen, are printed
// at the end (docs/reliability.md records them).
#include <linea/linea.h>

#include <algorithm>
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

struct Mesh {
  std::vector<double> positions;
  std::vector<std::set<int32_t>> neighbours;
  double mean_edge = 0.0;
};

Mesh read_mesh(linea_surface s) {
  size_t nv = 0, nf = 0, nfv = 0;
  linea_surface_level_counts(s, 0, &nv, &nf, &nfv);
  Mesh m;
  m.positions.resize(3 * nv);
  std::vector<int32_t> sizes(nf), vertices(nfv);
  linea_surface_level_positions(s, 0, m.positions.data(), nv);
  linea_surface_level_faces(s, 0, sizes.data(), nf, vertices.data(), nfv);
  m.neighbours.resize(nv);
  size_t offset = 0, edges = 0;
  for (size_t f = 0; f < nf; ++f) {
    for (int32_t k = 0; k < sizes[f]; ++k) {
      const int32_t a = vertices[offset + k], b = vertices[offset + (k + 1) % sizes[f]];
      m.neighbours[a].insert(b);
      m.neighbours[b].insert(a);
      m.mean_edge += std::hypot(std::hypot(m.positions[3 * a] - m.positions[3 * b],
                                           m.positions[3 * a + 1] - m.positions[3 * b + 1]),
                                m.positions[3 * a + 2] - m.positions[3 * b + 2]);
      ++edges;
    }
    offset += sizes[f];
  }
  m.mean_edge /= std::max<size_t>(edges, 1);
  return m;
}

linea_surface_info info_of(linea_surface s) {
  linea_surface_info info;
  info.struct_size = sizeof(info);
  linea_surface_get_info(s, &info);
  return info;
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 20;
  unsigned seed = 42;
  std::vector<const char*> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) {
      trials = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = static_cast<unsigned>(std::atoi(argv[++i]));
    } else {
      files.push_back(argv[i]);
    }
  }
  std::mt19937 rng(seed);
  int loaded = 0, not_loaded = 0, inserted = 0, refused = 0, broken = 0;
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
      std::vector<int32_t> path{static_cast<int32_t>(rng() % mesh.neighbours.size())};
      const int length = 2 + static_cast<int>(rng() % 6);
      while (static_cast<int>(path.size()) < length) {
        std::vector<int32_t> next;
        for (int32_t w : mesh.neighbours[path.back()])
          if (std::find(path.begin(), path.end(), w) == path.end()) next.push_back(w);
        if (next.empty()) break;
        path.push_back(next[rng() % next.size()]);
      }
      const double w = 0.3 * mesh.mean_edge;
      const double section[] = {-w, 0, 0, -w / 2, 0, w, w / 2, 0, w, w, 0, 0};
      linea_sweep_params p;
      linea_sweep_params_init(&p);
      p.feature_class = static_cast<linea_feature_class>(rng() % 4);
      if (rng() % 2) {
        p.behaviour = LINEA_BEHAVIOUR_MONOTONE;
        p.k0 = 0.5;
        p.k1 = 1.2;
      }
      p.section_points = section;
      p.section_point_count = 4;
      p.directrix = path.data();
      p.directrix_count = path.size();
      linea_surface s = nullptr;
      linea_surface_clone(base, &s);
      linea_diagnostics diagnostics = nullptr;
      const linea_status status = linea_surface_insert_sweep(s, &p, nullptr, &diagnostics);
      if (status == LINEA_OK) {
        const linea_surface_info after = info_of(s);
        linea_surface back = nullptr;
        const bool reads_back = linea_surface_write_file(s, scratch.c_str(), 0) == LINEA_OK &&
                                linea_surface_create_from_file(scratch.c_str(), nullptr, &back) == LINEA_OK;
        const bool good = reads_back && after.euler_characteristic == before.euler_characteristic &&
                          after.boundary_loop_count == before.boundary_loop_count &&
                          linea_surface_refine(s, 1) == LINEA_OK;
        linea_surface_release(back);
        if (good) {
          ++inserted;
        } else {
          ++broken;
          std::printf("BROKEN %s trial %d: euler %d -> %d, boundary loops %zu -> %zu %s\n", file, trial,
                      before.euler_characteristic, after.euler_characteristic, before.boundary_loop_count,
                      after.boundary_loop_count, reads_back ? "" : linea_last_error_message());
        }
      } else if (status == LINEA_ERROR_INVALID_ARGUMENT && diagnostics) {
        ++refused;
        size_t n = 0;
        linea_diagnostics_count(diagnostics, &n);
        for (size_t i = 0; i < n; ++i) {
          int32_t code = 0;
          linea_diagnostics_get(diagnostics, i, &code, nullptr, nullptr);
          ++codes[linea_diagnostic_code_name(code)];
        }
      } else {
        ++broken;
        std::printf("BROKEN %s trial %d: %s %s\n", file, trial, linea_status_name(status),
                    linea_last_error_message());
      }
      linea_diagnostics_release(diagnostics);
      linea_surface_release(s);
    }
    linea_surface_release(base);
  }
  std::remove(scratch.c_str());
  std::printf("meshes: %d loaded, %d refused at load\n", loaded, not_loaded);
  std::printf("features: %d inserted, %d refused with diagnostics, %d broken\n", inserted, refused, broken);
  for (const auto& [code, n] : codes) std::printf("  %-28s %d\n", code.c_str(), n);
  return broken == 0 ? 0 : 1;
}
