// A uniform spatial hash of control-mesh vertices: nearest-vertex queries that read a few cells, not the mesh.
#include "core/mesh/vertex_grid.h"

#include <algorithm>
#include <cmath>

namespace linea::mesh {

namespace {
// Cell coordinates beyond this are refused, so that shells never overflow.
constexpr double max_cell_coordinate = 1e15;
}  // namespace

// The cell size is about twice the mean spacing of vertices spread over a
// surface as large as the bounding box's diagonal squared, so a cell holds a
// few vertices on a surface mesh.
VertexGrid::VertexGrid(const std::vector<Point3>& positions) {
  Point3 low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  for (const Point3& p : positions)
    for (int c = 0; c < 3; ++c) {
      low[c] = std::min(low[c], p[c]);
      high[c] = std::max(high[c], p[c]);
    }
  if (positions.empty() || !std::isfinite(low[0] + low[1] + low[2] + high[0] + high[1] + high[2])) {
    origin_ = {0.0, 0.0, 0.0};
  } else {
    origin_ = low;
    const double diagonal = std::hypot(high[0] - low[0], high[1] - low[1], high[2] - low[2]);
    const double spacing = 2.0 * diagonal / std::sqrt(static_cast<double>(positions.size()));
    if (std::isfinite(spacing) && spacing > 0.0) size_ = spacing;
  }
  cells_.reserve(positions.size() / 4 + 1);
  // Neighbouring indices are mostly neighbours in space too, so the last
  // cell's list is kept at hand (a map's nodes never move).
  Cell last{};
  std::vector<int32_t>* last_list = nullptr;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    Cell cell{};
    if (!cell_of(positions[v], cell)) {
      ++out_of_range_;
      continue;
    }
    if (!last_list || !(cell == last)) {
      last = cell;
      last_list = &cells_[cell];
    }
    last_list->push_back(static_cast<int32_t>(v));
  }
}

bool VertexGrid::cell_of(const Point3& p, Cell& cell) const {
  double c[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = std::floor((p[i] - origin_[i]) / size_);
    if (!(std::fabs(c[i]) <= max_cell_coordinate)) return false;  // NaN too
  }
  cell = {static_cast<int64_t>(c[0]), static_cast<int64_t>(c[1]), static_cast<int64_t>(c[2])};
  return true;
}

bool VertexGrid::insert(int32_t v, const Point3& p) {
  Cell cell{};
  if (!cell_of(p, cell)) {
    ++out_of_range_;
    return false;
  }
  cells_[cell].push_back(v);
  return true;
}

void VertexGrid::erase(int32_t v, const Point3& p) {
  Cell cell{};
  if (!cell_of(p, cell)) {
    if (out_of_range_ > 0) --out_of_range_;
    return;
  }
  const auto it = cells_.find(cell);
  if (it == cells_.end()) return;
  auto& list = it->second;
  const auto at = std::find(list.begin(), list.end(), v);
  if (at != list.end()) {
    *at = list.back();
    list.pop_back();
  }
  // An emptied cell stays, with its room: an edit's added vertices may have
  // reserved it, and inserting must not allocate.
}

bool VertexGrid::reserve_for(const std::vector<Point3>& positions) {
  std::unordered_map<Cell, std::size_t, CellHash> added;
  for (const Point3& p : positions) {
    Cell cell{};
    if (!cell_of(p, cell)) return false;
    ++added[cell];
  }
  for (const auto& [cell, count] : added) {
    auto& list = cells_[cell];  // an empty cell left by a later failure is harmless
    list.reserve(list.size() + count);
  }
  return true;
}

const VertexGrid& VertexGridCache::get(const std::vector<Point3>& positions) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!grid_) grid_ = std::make_unique<VertexGrid>(positions);
  return *grid_;
}

}  // namespace linea::mesh
