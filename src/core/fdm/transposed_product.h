// transposed_product(): Yᵀ F by Eigen's own matrix-product kernel, with its packing buffers kept in a Workspace.
#pragma once

#include <Eigen/Core>

#include "core/fdm/workspace.h"

namespace linea::fdm {

// y.transpose() * f for y nl x m and f nl x 3, the same value bit for bit:
// the very product Eigen evaluates (its blocking sizes, packing and kernel),
// except that the two panels it packs the operands into, about m x nl
// doubles, are `workspace`'s pack_lhs / pack_rhs buffers instead of memory
// allocated and freed on every product. Products Eigen does not evaluate by
// its blocked kernel (m = 1, or so small that it sums coefficient by
// coefficient) are left to Eigen as they are.
Eigen::MatrixX3d transposed_product(const Eigen::Map<const Eigen::MatrixXd>& y,
                                    const Eigen::MatrixXd& f, Workspace& workspace);

}  // namespace linea::fdm
