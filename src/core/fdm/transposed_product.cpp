// transposed_product(): Yᵀ F as the dot products of Y's columns with F's.
#include "core/fdm/transposed_product.h"

#include <string>

#include "core/error.h"
#include "core/fdm/column_dots.h"

namespace linea::fdm {

Eigen::MatrixX3d transposed_product(const Eigen::Map<const Eigen::MatrixXd>& y,
                                    const Eigen::MatrixXd& f) {
  if (f.rows() != y.rows() || f.cols() != 3) {
    throw Error(Status::invalid_argument, "f: " + std::to_string(f.rows()) + " x " +
                                              std::to_string(f.cols()) + " given, " +
                                              std::to_string(y.rows()) + " x 3 is needed");
  }
  Eigen::MatrixX3d out(y.cols(), 3);
  for (int c = 0; c < 3; ++c)
    dots_with(y.data(), y.outerStride(), y.cols(), f.col(c).data(), y.rows(), out.col(c).data());
  return out;
}

}  // namespace linea::fdm
