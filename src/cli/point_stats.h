// Summary statistics over flat xyz arrays: bounding boxes and point-to-point distances.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

namespace linea_cli {

struct BoundingBox {
  std::array<double, 3> min{std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity()};
  std::array<double, 3> max{-std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};

  void add(const double* point);
  void add_all(const std::vector<double>& points);  // 3 per point
  bool empty() const { return min[0] > max[0]; }
  double diagonal() const;
  nlohmann::ordered_json to_json() const;
};

// Largest distance between point i of @p a and point i of @p b (arrays of equal size).
double max_pairwise_distance(const std::vector<double>& a, const std::vector<double>& b);

// Largest | |n| - 1 | over 3-vectors: how far "unit" normals are from unit length.
double max_unit_length_error(const std::vector<double>& normals);

}  // namespace linea_cli
