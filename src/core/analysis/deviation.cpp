// Distance of one mesh's vertices to another mesh's surface (closest point on its triangles).
#include "core/analysis/deviation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/analysis/mesh_checks.h"
#include "core/curves/vec3_ops.h"

namespace linea::analysis {

using curves::add_scaled;
using curves::distance;
using curves::dot;
using curves::sub;
using Vec3 = std::array<double, 3>;

namespace {

using Triangle = std::array<Vec3, 3>;

// A uniform grid of cells over the triangles' bounding box; each cell lists
// the triangles whose bounding boxes overlap it. Queries search shells of
// cells around the query's cell until no unsearched cell can be closer.
class TriangleGrid {
 public:
  explicit TriangleGrid(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {
    lo_ = hi_ = triangles_.front()[0];
    for (const Triangle& t : triangles_)
      for (const Vec3& p : t)
        for (int k = 0; k < 3; ++k) {
          lo_[k] = std::min(lo_[k], p[k]);
          hi_[k] = std::max(hi_[k], p[k]);
        }
    // About one triangle per cell, at most 64 cells per axis.
    const double extent = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2], 1e-300});
    const double cell = extent / std::clamp(std::cbrt(static_cast<double>(triangles_.size())), 1.0, 64.0);
    for (int k = 0; k < 3; ++k) {
      dims_[k] = std::clamp(static_cast<int>(std::ceil((hi_[k] - lo_[k]) / cell)), 1, 64);
      size_[k] = std::max((hi_[k] - lo_[k]) / dims_[k], 1e-300);
    }
    cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        const auto& t = triangles_[i];
        a[k] = cell_of(std::min({t[0][k], t[1][k], t[2][k]}), k);
        b[k] = cell_of(std::max({t[0][k], t[1][k], t[2][k]}), k);
      }
      for (int z = a[2]; z <= b[2]; ++z)
        for (int y = a[1]; y <= b[1]; ++y)
          for (int x = a[0]; x <= b[0]; ++x) cells_[index(x, y, z)].push_back(i);
    }
  }

  double distance_to(const Vec3& p) const {
    const std::array<int, 3> c{cell_of(p[0], 0), cell_of(p[1], 1), cell_of(p[2], 2)};
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0;; ++r) {
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        a[k] = std::max(0, c[k] - r);
        b[k] = std::min(dims_[k] - 1, c[k] + r);
      }
      for (int z = a[2]; z <= b[2]; ++z)
        for (int y = a[1]; y <= b[1]; ++y)
          for (int x = a[0]; x <= b[0]; ++x) {
            const bool shell = std::abs(x - c[0]) == r || std::abs(y - c[1]) == r || std::abs(z - c[2]) == r;
            if (!shell) continue;  // searched at a smaller r
            for (std::size_t i : cells_[index(x, y, z)]) {
              const Triangle& t = triangles_[i];
              best = std::min(best, distance(p, closest_point_on_triangle(p, t[0], t[1], t[2])));
            }
          }
      // Anything unsearched lies beyond one of the searched box's inner faces.
      double bound = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        if (a[k] > 0) bound = std::min(bound, p[k] - (lo_[k] + a[k] * size_[k]));
        if (b[k] < dims_[k] - 1) bound = std::min(bound, lo_[k] + (b[k] + 1) * size_[k] - p[k]);
      }
      if (best <= bound || std::isinf(bound)) return best;
    }
  }

 private:
  int cell_of(double x, int k) const {
    // Clamped as a double first: a flat axis has a tiny cell size and huge quotients.
    const double cell = std::floor((x - lo_[k]) / size_[k]);
    return static_cast<int>(std::clamp(cell, 0.0, static_cast<double>(dims_[k] - 1)));
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
  }

  std::vector<Triangle> triangles_;
  Vec3 lo_{}, hi_{}, size_{};
  std::array<int, 3> dims_{};
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<double> vertex_deviation(const mesh::MeshData& from, const mesh::MeshData& to) {
  check_polygon_mesh(from, "from");
  check_polygon_mesh(to, "to");
  const auto point = [](const mesh::MeshData& m, int32_t v) {
    const auto i = 3 * static_cast<std::size_t>(v);
    return Vec3{m.positions[i], m.positions[i + 1], m.positions[i + 2]};
  };
  std::vector<Triangle> triangles;
  std::size_t offset = 0;
  for (int32_t size : to.face_sizes) {
    for (int32_t k = 1; k + 1 < size; ++k) {
      triangles.push_back({point(to, to.face_vertices[offset]),
                           point(to, to.face_vertices[offset + k]),
                           point(to, to.face_vertices[offset + k + 1])});
    }
    offset += static_cast<std::size_t>(size);
  }
  const TriangleGrid grid(std::move(triangles));
  std::vector<double> result(from.vertex_count());
  for (std::size_t v = 0; v < result.size(); ++v) {
    result[v] = grid.distance_to(point(from, static_cast<int32_t>(v)));
  }
  return result;
}

}  // namespace linea::analysis
