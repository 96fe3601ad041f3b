// A uniform spatial hash of control-mesh vertices: nearest-vertex queries that read a few cells, not the mesh.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace linea::mesh {

using Point3 = std::array<double, 3>;

// Cells of one size over all of space; each holds the indices of the vertices
// inside it. Built once from the positions (O(vertices)) and then kept up to
// date by insert/erase as the mesh is edited, so a query costs the cells
// round its answer.
class VertexGrid {
 public:
  explicit VertexGrid(const std::vector<Point3>& positions);

  // False when a position lies too far out for the cells (the grid then
  // cannot answer; see nearest()).
  bool insert(int32_t v, const Point3& p);
  void erase(int32_t v, const Point3& p);  // never allocates
  // Room for inserting vertices at `positions` without allocating (an edit
  // prepares it before its commit, whose update must not fail); false when
  // one lies out of the cells' range. May throw std::bad_alloc.
  bool reserve_for(const std::vector<Point3>& positions);

  // The vertex nearest p by squared distance, the lowest index among equals,
  // skipping those `skip(v)` says; -1 when none. Returns -2 when the grid
  // cannot answer (p or a vertex out of the cells' range): the caller walks
  // the vertices instead.
  template <class Skip>
  int32_t nearest(const Point3& p, const std::vector<Point3>& positions, Skip skip) const;

 private:
  struct Cell {
    int64_t x, y, z;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const noexcept {
      uint64_t h = static_cast<uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
      h ^= static_cast<uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
      h ^= static_cast<uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  bool cell_of(const Point3& p, Cell& cell) const;

  Point3 origin_{};
  double size_ = 1.0;
  std::size_t out_of_range_ = 0;  // vertices no cell could take
  std::unordered_map<Cell, std::vector<int32_t>, CellHash> cells_;
};

// The grid a ControlMesh keeps for itself: made on the first query (under a
// lock, since concurrent readers of one mesh are allowed) and dropped by a
// copy (the copy makes its own when asked).
class VertexGridCache {
 public:
  VertexGridCache() = default;
  VertexGridCache(const VertexGridCache&) {}
  VertexGridCache& operator=(const VertexGridCache&) {
    grid_.reset();
    return *this;
  }
  VertexGridCache(VertexGridCache&& other) noexcept : grid_(std::move(other.grid_)) {}
  VertexGridCache& operator=(VertexGridCache&& other) noexcept {
    grid_ = std::move(other.grid_);
    return *this;
  }

  // The grid over `positions`, made now if there is none. May throw
  // std::bad_alloc (and then keeps none).
  const VertexGrid& get(const std::vector<Point3>& positions) const;
  // The grid if one exists, for updates by the mesh's own edits.
  VertexGrid* existing() { return grid_.get(); }
  void drop() noexcept { grid_.reset(); }

 private:
  mutable std::mutex mutex_;
  mutable std::unique_ptr<VertexGrid> grid_;
};

template <class Skip>
int32_t VertexGrid::nearest(const Point3& p, const std::vector<Point3>& positions, Skip skip) const {
  Cell centre{};
  if (out_of_range_ > 0 || !cell_of(p, centre)) return -2;
  int32_t best = -1;
  double best_squared = 0.0;
  std::size_t cells_seen = 0;
  for (int64_t r = 0;; ++r) {
    // The shell of cells at Chebyshev distance r from p's cell.
    for (int64_t dx = -r; dx <= r; ++dx) {
      for (int64_t dy = -r; dy <= r; ++dy) {
        const bool on_shell_xy = dx == -r || dx == r || dy == -r || dy == r;
        for (int64_t dz = -r; dz <= r; dz += (on_shell_xy || r == 0) ? 1 : 2 * r) {
          ++cells_seen;
          const auto it = cells_.find(Cell{centre.x + dx, centre.y + dy, centre.z + dz});
          if (it == cells_.end()) continue;
          for (int32_t v : it->second) {
            if (skip(v)) continue;
            const Point3& q = positions[static_cast<std::size_t>(v)];
            const double x = q[0] - p[0], y = q[1] - p[1], z = q[2] - p[2];
            const double squared = x * x + y * y + z * z;
            if (best < 0 || squared < best_squared || (squared == best_squared && v < best)) {
              best = v;
              best_squared = squared;
            }
          }
        }
      }
    }
    // Every vertex beyond this shell is at least r cell sizes from p; stop
    // once the best is clearly nearer (with room for the rounding of both).
    const double reach = static_cast<double>(r) * size_;
    if (best >= 0 && best_squared * (1.0 + 1e-9) < reach * reach) return best;
    // Far from every vertex (or none left to find): the shells would only
    // grow, so the caller's walk over the vertices is cheaper.
    if (cells_seen > 4 * cells_.size() + 64) return -2;
  }
}

}  // namespace linea::mesh
