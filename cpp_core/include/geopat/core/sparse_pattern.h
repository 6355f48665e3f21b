// Whether a sparse matrix still has a pattern kept from an earlier one (the Jacobians' patterns,
// kept by the level-set energy and by the least-squares solver's J^T J).
#pragma once
#include <Eigen/SparseCore>
#include <algorithm>

namespace geopat {

/// Whether M is compressed and has the pattern of a rows x cols matrix whose compressed column
/// starts are outer[0..cols] and row indices inner[0..outer[cols]).
inline bool hasPattern(const Eigen::SparseMatrix<double>& M, Eigen::Index rows, Eigen::Index cols, const int* outer,
                       const int* inner) {
  return M.isCompressed() && M.rows() == rows && M.cols() == cols && M.nonZeros() == outer[cols] &&
         std::equal(outer, outer + cols + 1, M.outerIndexPtr()) && std::equal(inner, inner + outer[cols], M.innerIndexPtr());
}

}  // namespace geopat
