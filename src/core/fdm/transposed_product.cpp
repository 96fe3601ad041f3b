// transposed_product(): Eigen's blocked product of Yᵀ and F, run on packing buffers the caller keeps.
#include "core/fdm/transposed_product.h"

#include <string>

#include "core/error.h"

namespace linea::fdm {

namespace {

namespace ei = Eigen::internal;

// The blocking Eigen's product of an m x 3 column-major result makes (its
// sizes from computeProductBlockingSizes), pointed at kept panels; the
// pointers are dropped before the base class would free them.
using EigenBlocking =
    ei::gemm_blocking_space<Eigen::ColMajor, double, double, Eigen::Dynamic, 3, Eigen::Dynamic>;
struct KeptBlocking : EigenBlocking {
  KeptBlocking(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth)
      : EigenBlocking(rows, cols, depth, 1, true) {}
  ~KeptBlocking() {
    this->m_blockA = nullptr;
    this->m_blockB = nullptr;
  }
  KeptBlocking(const KeptBlocking&) = delete;
  KeptBlocking& operator=(const KeptBlocking&) = delete;
  void use(double* a, double* b) {
    this->m_blockA = a;
    this->m_blockB = b;
  }
};

}  // namespace

Eigen::MatrixX3d transposed_product(const Eigen::Map<const Eigen::MatrixXd>& y,
                                    const Eigen::MatrixXd& f, Workspace& workspace) {
  if (f.rows() != y.rows() || f.cols() != 3) {
    throw Error(Status::invalid_argument, "f: " + std::to_string(f.rows()) + " x " +
                                              std::to_string(f.cols()) + " given, " +
                                              std::to_string(y.rows()) + " x 3 is needed");
  }
  const Eigen::Index rows = y.cols(), depth = y.rows();
  Eigen::MatrixX3d out(rows, 3);
  // Eigen's own choice of route (generic_product_impl<..., GemmProduct>):
  // coefficient-based below the threshold, a matrix-vector product for one
  // row, an empty sum for no depth.
  if (depth + rows + 3 < EIGEN_GEMM_TO_COEFFBASED_THRESHOLD || rows <= 1 || depth == 0) {
    out = y.transpose() * f;
    return out;
  }
  out.setZero();
  KeptBlocking blocking(rows, 3, depth);
  const auto size_a = static_cast<std::size_t>(blocking.mc() * blocking.kc());
  const auto size_b = static_cast<std::size_t>(blocking.kc() * blocking.nc());
  blocking.use(workspace.pack_lhs.at_least(size_a), workspace.pack_rhs.at_least(size_b));
  // Yᵀ is Y's storage read row-major; the result is column-major.
  ei::general_matrix_matrix_product<Eigen::Index, double, Eigen::RowMajor, false, double,
                                    Eigen::ColMajor, false, Eigen::ColMajor, 1>::
      run(rows, 3, depth, y.data(), y.outerStride(), f.data(), f.outerStride(), out.data(), 1,
          out.outerStride(), 1.0, blocking, nullptr);
  return out;
}

}  // namespace linea::fdm
