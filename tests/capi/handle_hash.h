// A hash of everything a host can read back from a handle, to check that a failed call changed nothing.
#pragma once

#include <linea/linea.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace linea::test {

// FNV-1a over raw bytes: bit-identity of every double, not closeness.
struct Hasher {
  uint64_t value = 1469598103934665603ull;
  void bytes(const void* data, size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) value = (value ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void add(const T& v) { bytes(&v, sizeof(v)); }
  template <typename T>
  void add(const std::vector<T>& v) { add(v.size()); bytes(v.data(), v.size() * sizeof(T)); }
};

// Every level the surface holds (positions, faces, creases), its options,
// its info and the sharpness of every control vertex.
inline uint64_t surface_hash(linea_surface s) {
  Hasher h;
  linea_surface_info info;
  std::memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  h.add(linea_surface_get_info(s, &info));
  h.add(info);
  linea_surface_options options;
  std::memset(&options, 0, sizeof(options));
  h.add(linea_surface_get_options(s, &options));
  h.add(options);
  for (int32_t level = 0; level <= info.refined_level; ++level) {
    size_t nv = 0, nf = 0, nfv = 0, nc = 0;
    h.add(linea_surface_level_counts(s, level, &nv, &nf, &nfv));
    std::vector<double> positions(3 * nv);
    std::vector<int32_t> sizes(nf), vertices(nfv);
    h.add(linea_surface_level_positions(s, level, positions.data(), nv));
    h.add(linea_surface_level_faces(s, level, sizes.data(), nf, vertices.data(), nfv));
    h.add(linea_surface_level_crease_count(s, level, &nc));
    std::vector<int32_t> crease_vertices(2 * nc);
    std::vector<double> sharpness(nc);
    h.add(linea_surface_level_creases(s, level, crease_vertices.data(), sharpness.data(), nc));
    h.add(positions);
    h.add(sizes);
    h.add(vertices);
    h.add(crease_vertices);
    h.add(sharpness);
  }
  for (size_t v = 0; v < info.vertex_count; ++v) {
    double sharpness = -1.0;
    h.add(linea_surface_get_vertex_sharpness(s, static_cast<int32_t>(v), &sharpness));
    h.add(sharpness);
  }
  return h.value;
}

// Counts, control points, and points of the surface over its domain (which
// depend on the knots and weights).
inline uint64_t bspline_hash(linea_bspline s) {
  Hasher h;
  int32_t du = 0, dv = 0, nu = 0, nv = 0;
  h.add(linea_bspline_get_counts(s, &du, &dv, &nu, &nv));
  h.add(du), h.add(dv), h.add(nu), h.add(nv);
  std::vector<double> points(3 * static_cast<size_t>(nu > 0 ? nu : 0) * (nv > 0 ? nv : 0));
  h.add(linea_bspline_control_points(s, points.data(), points.size() / 3));
  h.add(points);
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) {
      double p[3] = {0, 0, 0};
      h.add(linea_bspline_evaluate(s, i / 4.0, j / 4.0, p, nullptr, nullptr, nullptr, nullptr,
                                   nullptr));
      h.add(p);
    }
  }
  return h.value;
}

}  // namespace linea::test
