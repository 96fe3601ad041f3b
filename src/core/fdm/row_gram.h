// RowGram: the Gram matrix J Jᵀ of constraint rows that are a direction times a response, entry by entry.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace linea::fdm {

// Row r of the constraint Jacobian J is d_r ⊗ y_{c_r}: a direction (row r
// of `directions`) times the response of kept column c_r. So
// (J Jᵀ)(r, s) = (d_r · d_s) (Yᵀ Y)(c_r, c_s), and most entries are zero
// (rows whose directions are orthogonal, such as the x, y and z rows of a
// position constraint). The step needs only the blocks of rows that
// couple, so the entries are formed where they are read instead of as an
// nG x nG matrix, whose writes and reads would cost more than the blocks'
// factors (measured).
struct RowGram {
  const Eigen::MatrixX3d& directions;  // nG x 3
  const std::vector<int>& column;      // c_r for every row r
  const double* responses_gram;        // Yᵀ Y, column-major
  Eigen::Index stride;                 // its leading dimension

  Eigen::Index size() const { return directions.rows(); }

  // Entry (r, s), formed as from its lower triangle whichever is asked
  // (the larger row first), so that (r, s) and (s, r) are the same bits.
  double operator()(Eigen::Index r, Eigen::Index s) const {
    if (r < s) std::swap(r, s);
    const double d = directions.row(r).dot(directions.row(s));
    const auto cr = static_cast<Eigen::Index>(column[static_cast<std::size_t>(r)]);
    const auto cs = static_cast<Eigen::Index>(column[static_cast<std::size_t>(s)]);
    return d * responses_gram[cr + cs * stride];
  }
};

}  // namespace linea::fdm
