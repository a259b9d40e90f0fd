#include "dense/positive_definite.hpp"

#include <lapack.h>

namespace qshape::solver::detail {

bool is_positive_definite(const Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n) return false;
  for (Eigen::Index j = 0; j < n; ++j)
    if (!a.col(j).tail(n - j).allFinite()) return false;
  if (n == 0) return true;
  Eigen::MatrixXd work = a;  // dpotrf overwrites the lower triangle with L
  const char uplo = 'L';
  const lapack_int order = static_cast<lapack_int>(n);
  lapack_int info = 0;
  LAPACK_dpotrf(&uplo, &order, work.data(), &order, &info);
  return info == 0;  // info > 0: the leading minor of that order is not positive definite
}

}  // namespace qshape::solver::detail
