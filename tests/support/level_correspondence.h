// Compares a refined level with a fresh refinement up to a renumbering of its vertices (matched by position).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace linea::test {

// One level as flat arrays, whichever API gave them.
struct LevelArrays {
  std::vector<double> positions, limit;  // 3 per vertex
  std::vector<int32_t> face_sizes, face_vertices;
  std::vector<std::tuple<int32_t, int32_t, double>> creases;
  std::vector<std::pair<int32_t, double>> corners;
};

// The loop rotated to start at its lowest vertex (orientation kept).
inline std::vector<int32_t> canonical_loop(std::vector<int32_t> loop) {
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  return loop;
}

// For each vertex of `kept`, the vertex of `fresh` at its position (within
// 1e-9; the levels compared have no two vertices that close), or -1.
inline std::vector<int32_t> match_by_position(const std::vector<double>& kept, const std::vector<double>& fresh) {
  constexpr double cell = 1e-6;
  std::map<std::array<long long, 3>, std::vector<int32_t>> grid;
  const auto key = [&](const double* p, int dx, int dy, int dz) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p[0] / cell)) + dx,
                                    static_cast<long long>(std::floor(p[1] / cell)) + dy,
                                    static_cast<long long>(std::floor(p[2] / cell)) + dz};
  };
  for (std::size_t v = 0; v < fresh.size() / 3; ++v) grid[key(&fresh[3 * v], 0, 0, 0)].push_back(static_cast<int32_t>(v));
  std::vector<int32_t> map(kept.size() / 3, -1);
  for (std::size_t v = 0; v < map.size(); ++v) {
    const double* p = &kept[3 * v];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(key(p, dx, dy, dz));
          if (it == grid.end()) continue;
          for (int32_t w : it->second) {
            const double* q = &fresh[3 * static_cast<std::size_t>(w)];
            if (std::abs(p[0] - q[0]) < 1e-9 && std::abs(p[1] - q[1]) < 1e-9 && std::abs(p[2] - q[2]) < 1e-9) map[v] = w;
          }
        }
  }
  return map;
}

// `kept` equals `fresh` after renumbering its vertices: the same counts, a
// one-to-one vertex map, positions and limit points within 1e-12, the same
// faces as vertex cycles, the same creases and corners. Returns the map.
inline std::vector<int32_t> expect_same_level(const LevelArrays& kept, const LevelArrays& fresh, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(kept.positions.size(), fresh.positions.size());
  EXPECT_EQ(kept.face_sizes.size(), fresh.face_sizes.size());
  const std::vector<int32_t> map = match_by_position(kept.positions, fresh.positions);
  std::set<int32_t> images;
  for (std::size_t v = 0; v < map.size(); ++v) {
    EXPECT_GE(map[v], 0) << "kept vertex " << v << " has no fresh vertex at its position";
    if (map[v] < 0) return map;
    images.insert(map[v]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(kept.positions[3 * v + k], fresh.positions[3 * static_cast<std::size_t>(map[v]) + k], 1e-12) << "vertex " << v;
      if (!kept.limit.empty())
        EXPECT_NEAR(kept.limit[3 * v + k], fresh.limit[3 * static_cast<std::size_t>(map[v]) + k], 1e-12) << "limit of vertex " << v;
    }
  }
  EXPECT_EQ(images.size(), map.size()) << "two kept vertices at one fresh vertex";
  const auto loops = [](const LevelArrays& level, const std::vector<int32_t>* renumber) {
    std::multiset<std::vector<int32_t>> out;
    std::size_t offset = 0;
    for (int32_t size : level.face_sizes) {
      std::vector<int32_t> loop(level.face_vertices.begin() + static_cast<std::ptrdiff_t>(offset),
                                level.face_vertices.begin() + static_cast<std::ptrdiff_t>(offset + static_cast<std::size_t>(size)));
      if (renumber)
        for (int32_t& v : loop) v = (*renumber)[static_cast<std::size_t>(v)];
      out.insert(canonical_loop(loop));
      offset += static_cast<std::size_t>(size);
    }
    return out;
  };
  EXPECT_TRUE(loops(kept, &map) == loops(fresh, nullptr)) << "the faces differ";
  const auto creases = [](const LevelArrays& level, const std::vector<int32_t>* renumber) {
    std::set<std::tuple<int32_t, int32_t, double>> out;
    for (auto [a, b, s] : level.creases) {
      if (renumber) {
        a = (*renumber)[static_cast<std::size_t>(a)];
        b = (*renumber)[static_cast<std::size_t>(b)];
      }
      out.insert({std::min(a, b), std::max(a, b), s});
    }
    return out;
  };
  EXPECT_TRUE(creases(kept, &map) == creases(fresh, nullptr)) << "the creases differ";
  std::set<std::pair<int32_t, double>> kept_corners, fresh_corners(fresh.corners.begin(), fresh.corners.end());
  for (const auto& [v, s] : kept.corners) kept_corners.insert({map[static_cast<std::size_t>(v)], s});
  EXPECT_TRUE(kept_corners == fresh_corners) << "the corners differ";
  return map;
}

}  // namespace linea::test
