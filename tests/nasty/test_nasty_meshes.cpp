// The nasty meshes of nasty_meshes.h through the C API: refused with the right status, or robust under refine and features.
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "capi/handle_hash.h"
#include "nasty/nasty_meshes.h"

namespace {

using linea::nasty::NastyMesh;

struct Level0 {
  std::vector<double> positions;
  std::vector<int32_t> sizes, vertices;
};

Level0 level0(linea_surface s) {
  size_t nv = 0, nf = 0, nfv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 0, &nv, &nf, &nfv), LINEA_OK);
  Level0 l;
  l.positions.resize(3 * nv);
  l.sizes.resize(nf);
  l.vertices.resize(nfv);
  EXPECT_EQ(linea_surface_level_positions(s, 0, l.positions.data(), nv), LINEA_OK);
  EXPECT_EQ(linea_surface_level_faces(s, 0, l.sizes.data(), nf, l.vertices.data(), nfv), LINEA_OK);
  return l;
}

linea_surface_info info_of(linea_surface s) {
  linea_surface_info info;
  info.struct_size = sizeof(info);
  EXPECT_EQ(linea_surface_get_info(s, &info), LINEA_OK);
  return info;
}

linea_status create(const NastyMesh& n, linea_surface* s) {
  const linea::test::TestMesh& m = n.mesh;
  return linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                              m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(), s);
}

// A path of up to `length` vertices walked at random along edges, never revisiting a vertex.
std::vector<int32_t> random_path(const Level0& l, std::mt19937& rng, int length) {
  std::vector<std::set<int32_t>> next(l.positions.size() / 3);
  size_t offset = 0;
  for (int32_t size : l.sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int32_t a = l.vertices[offset + k], b = l.vertices[offset + (k + 1) % size];
      next[a].insert(b);
      next[b].insert(a);
    }
    offset += size;
  }
  std::vector<int32_t> used;
  for (size_t v = 0; v < next.size(); ++v)
    if (!next[v].empty()) used.push_back(static_cast<int32_t>(v));
  std::vector<int32_t> path{used[rng() % used.size()]};
  while (static_cast<int>(path.size()) < length) {
    std::vector<int32_t> options;
    for (int32_t w : next[path.back()])
      if (std::find(path.begin(), path.end(), w) == path.end()) options.push_back(w);
    if (options.empty()) break;
    path.push_back(options[rng() % options.size()]);
  }
  return path;
}

double mean_edge(const Level0& l) {
  double total = 0;
  size_t count = 0, offset = 0;
  for (int32_t size : l.sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int32_t a = l.vertices[offset + k], b = l.vertices[offset + (k + 1) % size];
      total += std::hypot(l.positions[3 * a] - l.positions[3 * b], l.positions[3 * a + 1] - l.positions[3 * b + 1],
                          l.positions[3 * a + 2] - l.positions[3 * b + 2]);
      ++count;
    }
    offset += size;
  }
  return count ? total / count : 1.0;
}

class NastyMeshes : public ::testing::TestWithParam<NastyMesh> {};

TEST_P(NastyMeshes, RefusedOrRobust) {
  const NastyMesh& n = GetParam();
  linea_surface s = nullptr;
  const linea_status status = create(n, &s);
  if (n.expected != LINEA_OK) {
    EXPECT_EQ(status, n.expected) << linea_status_name(status) << ": " << linea_last_error_message();
    EXPECT_NE(std::string(linea_last_error_message()).find(n.message), std::string::npos)
        << linea_last_error_message();
    EXPECT_EQ(s, nullptr);
    return;
  }
  ASSERT_EQ(status, LINEA_OK) << linea_last_error_message();
  for (const auto& [v0, v1] : n.creases) ASSERT_EQ(linea_surface_set_edge_sharpness(s, v0, v1, 10.0), LINEA_OK);
  for (int32_t v : n.corners) ASSERT_EQ(linea_surface_set_vertex_sharpness(s, v, 10.0), LINEA_OK);
  ASSERT_EQ(linea_surface_refine(s, 3), LINEA_OK) << linea_last_error_message();
  const linea_surface_info before = info_of(s);
  size_t nv = 0;
  ASSERT_EQ(linea_surface_level_counts(s, 3, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> limit(3 * nv);
  ASSERT_EQ(linea_surface_limit_points(s, 3, limit.data(), nullptr, nv), LINEA_OK);
  for (double x : limit) ASSERT_TRUE(std::isfinite(x));

  std::mt19937 rng(8);
  const Level0 original = level0(s);
  const double w = 0.2 * mean_edge(original);
  const double section[] = {-w, 0, 0, -w / 2, 0, w, w / 2, 0, w, w, 0, 0};
  int inserted = 0, refused = 0;
  for (int trial = 0; trial < 30; ++trial) {
    linea_surface copy = nullptr;
    ASSERT_EQ(linea_surface_clone(s, &copy), LINEA_OK);
    const std::vector<int32_t> path = random_path(level0(copy), rng, 2 + trial % 5);
    linea_sweep_params p;
    linea_sweep_params_init(&p);
    p.feature_class = static_cast<linea_feature_class>(trial % 4);
    p.behaviour = trial % 3 == 0 ? LINEA_BEHAVIOUR_MONOTONE : LINEA_BEHAVIOUR_CONSTANT;
    p.k0 = 0.5;
    p.k1 = 1.5;
    p.section_points = section;
    p.section_point_count = 4;
    p.directrix = path.data();
    p.directrix_count = path.size();
    p.crease_sharpness = trial % 2 ? 2.0 : 0.0;
    const uint64_t hash = linea::test::surface_hash(copy);
    linea_diagnostics d = nullptr;
    const linea_status inserted_status = linea_surface_insert_sweep(copy, &p, nullptr, &d);
    if (inserted_status == LINEA_OK) {
      ++inserted;
      // The sweep properties: still a valid 2-manifold (it is re-created from its own arrays),
      // the same Euler characteristic and boundary loops, and it refines.
      const linea_surface_info after = info_of(copy);
      EXPECT_EQ(after.euler_characteristic, before.euler_characteristic) << n.name;
      EXPECT_EQ(after.boundary_loop_count, before.boundary_loop_count) << n.name;
      EXPECT_EQ(after.component_count, before.component_count) << n.name;
      const Level0 l = level0(copy);
      linea_surface again = nullptr;
      EXPECT_EQ(linea_surface_create(nullptr, l.positions.data(), l.positions.size() / 3, l.sizes.data(),
                                     l.sizes.size(), l.vertices.data(), l.vertices.size(), &again),
                LINEA_OK)
          << n.name << ": " << linea_last_error_message();
      linea_surface_release(again);
      EXPECT_EQ(linea_surface_refine(copy, 2), LINEA_OK) << linea_last_error_message();
    } else {
      ++refused;
      EXPECT_EQ(inserted_status, LINEA_ERROR_INVALID_ARGUMENT) << linea_last_error_message();
      size_t count = 0;
      ASSERT_EQ(linea_diagnostics_count(d, &count), LINEA_OK);
      EXPECT_GT(count, 0u);
      EXPECT_EQ(linea::test::surface_hash(copy), hash) << n.name;
    }
    linea_diagnostics_release(d);
    linea_surface_release(copy);
  }
  EXPECT_EQ(inserted + refused, 30);
  RecordProperty("inserted", inserted);
  linea_surface_release(s);
}

INSTANTIATE_TEST_SUITE_P(Set, NastyMeshes, ::testing::ValuesIn(linea::nasty::nasty_meshes()),
                         [](const ::testing::TestParamInfo<NastyMesh>& info) {
                           std::string name;
                           for (char c : info.param.name) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

// The set must make Linea insert somewhere, or the robustness checks above would test nothing.
TEST(NastyMeshesSet, SomeFeaturesGoIn) {
  int inserted = 0;
  for (const NastyMesh& n : linea::nasty::nasty_meshes()) {
    if (n.expected != LINEA_OK) continue;
    linea_surface s = nullptr;
    ASSERT_EQ(create(n, &s), LINEA_OK);
    std::mt19937 rng(3);
    const Level0 l = level0(s);
    const double w = 0.2 * mean_edge(l);
    const double section[] = {-w, 0, 0, 0, 0, w, w, 0, 0};
    for (int trial = 0; trial < 10; ++trial) {
      const std::vector<int32_t> path = random_path(l, rng, 3);
      linea_sweep_params p;
      linea_sweep_params_init(&p);
      p.section_points = section;
      p.section_point_count = 3;
      p.directrix = path.data();
      p.directrix_count = path.size();
      linea_surface copy = nullptr;
      ASSERT_EQ(linea_surface_clone(s, &copy), LINEA_OK);
      if (linea_surface_insert_sweep(copy, &p, nullptr, nullptr) == LINEA_OK) ++inserted;
      linea_surface_release(copy);
    }
    linea_surface_release(s);
  }
  EXPECT_GT(inserted, 10);
}

}  // namespace
