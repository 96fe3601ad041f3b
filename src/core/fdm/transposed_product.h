// transposed_product(): Yᵀ F for a tall Y and three columns F, read without packing Y.
#pragma once

#include <Eigen/Core>

namespace linea::fdm {

// y.transpose() * f for y nl x m and f nl x 3: entry (j, c) is the bits of
// Eigen's y.col(j).dot(f.col(c)) (fdm/column_dots.h). Eigen's own product
// would pack all of y, about m x nl doubles, into a panel first on every
// call, which costs more than the sums themselves for three columns.
// Errors: Error(invalid_argument) "f: ..." when f is not nl x 3.
Eigen::MatrixX3d transposed_product(const Eigen::Map<const Eigen::MatrixXd>& y,
                                    const Eigen::MatrixXd& f);

}  // namespace linea::fdm
