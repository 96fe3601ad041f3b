// Sentence pieces of the fdm module's errors: control-point names, lists and numbers.
#pragma once

#include <string>
#include <vector>

namespace linea::fdm::detail {

// "node 12 (i = 1, j = 2)" for the flat index of a count_u x count_v net.
std::string node_name(int node, int count_v);

// "node 3 (i = 0, j = 3), node 4 (i = 1, j = 0) and 5 more": long lists stay readable.
std::string node_list(const std::vector<int>& nodes, int count_v, std::size_t limit = 6);

// The shortest text that reads back as exactly `value`.
std::string number(double value);

// Six significant digits ("0.1" for 0.09999999999999998): for measured
// quantities such as a mismatch, where round-off digits only distract.
std::string short_number(double value);

// "(0.5, 0.25, 1)".
std::string triple(double a, double b, double c);

}  // namespace linea::fdm::detail
