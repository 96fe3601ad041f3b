// Summary statistics over flat xyz arrays: bounding boxes and point-to-point distances.
#include "point_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace linea_cli {

void BoundingBox::add(const double* point) {
  for (int k = 0; k < 3; ++k) {
    min[k] = std::min(min[k], point[k]);
    max[k] = std::max(max[k], point[k]);
  }
}

void BoundingBox::add_all(const std::vector<double>& points) {
  for (std::size_t i = 0; i + 2 < points.size(); i += 3) add(&points[i]);
}

double BoundingBox::diagonal() const {
  if (empty()) return 0.0;
  return std::hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

nlohmann::ordered_json BoundingBox::to_json() const {
  if (empty()) return nullptr;
  return {{"min", min}, {"max", max}, {"diagonal", diagonal()}};
}

double max_pairwise_distance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw std::logic_error("max_pairwise_distance: the point arrays differ in size");
  double largest = 0.0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3)
    largest = std::max(largest, std::hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return largest;
}

double max_unit_length_error(const std::vector<double>& normals) {
  double largest = 0.0;
  for (std::size_t i = 0; i + 2 < normals.size(); i += 3)
    largest =
        std::max(largest, std::abs(std::hypot(normals[i], normals[i + 1], normals[i + 2]) - 1.0));
  return largest;
}

}  // namespace linea_cli
