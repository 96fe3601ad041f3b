// dots_with(): the dot products of many columns with one vector, each summed as Eigen sums a dot product.
#pragma once

#include <Eigen/Core>

namespace linea::fdm {

// out[q] = a_q · b for the `count` columns a_q = a + q * stride (length n),
// each summed exactly as Eigen's vectorised dot product of two columns
// sums (Redux.h, linear traversal: two packet accumulators, joined, one
// more packet, the lanes, then the odd last entries), with Eigen's own
// packet operations (and, where the processor has AVX, four-lane packets
// that keep each lane's sums); reading b once for four columns keeps the
// same sums at a fraction of the loads.
void dots_with(const double* a, Eigen::Index stride, Eigen::Index count, const double* b,
               Eigen::Index n, double* out);

}  // namespace linea::fdm
