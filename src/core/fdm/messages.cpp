// Sentence pieces of the fdm module's errors.
#include "core/fdm/messages.h"

#include <algorithm>
#include <cstdio>

#include "core/bspline/messages.h"

namespace linea::fdm::detail {

std::string node_name(int node, int count_v) {
  return "node " + std::to_string(node) + " (i = " + std::to_string(node / count_v) +
         ", j = " + std::to_string(node % count_v) + ")";
}

std::string node_list(const std::vector<int>& nodes, int count_v, std::size_t limit) {
  std::string text;
  const std::size_t shown = std::min(nodes.size(), limit);
  for (std::size_t k = 0; k < shown; ++k) {
    if (k > 0) text += (k + 1 == shown && shown == nodes.size()) ? " and " : ", ";
    text += node_name(nodes[k], count_v);
  }
  if (nodes.size() > shown) text += " and " + std::to_string(nodes.size() - shown) + " more";
  return text;
}

std::string number(double value) {
  return bspline::detail::format_number(value);
}

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string triple(double a, double b, double c) {
  return "(" + number(a) + ", " + number(b) + ", " + number(c) + ")";
}

}  // namespace linea::fdm::detail
