#include "dense/cholesky_inverse.hpp"

#include <lapack.h>

namespace qshape::solver::detail {

bool cholesky_inverse(const Eigen::MatrixXd& l, Eigen::MatrixXd& l_inv, Eigen::MatrixXd& a_inv) {
  const Eigen::Index n = l.rows();
  l_inv = l.triangularView<Eigen::Lower>();
  if (n == 0) {
    a_inv.resize(0, 0);
    return true;
  }
  const char uplo = 'L', diag = 'N';
  const lapack_int order = static_cast<lapack_int>(n);
  lapack_int info = 0;
  LAPACK_dtrtri(&uplo, &diag, &order, l_inv.data(), &order, &info);
  if (info != 0 || !l_inv.allFinite()) return false;
  a_inv = l_inv;
  LAPACK_dlauum(&uplo, &order, a_inv.data(), &order, &info);  // lower triangle of L^{-T} L^{-1}
  if (info != 0) return false;
  a_inv = a_inv.selfadjointView<Eigen::Lower>();
  return a_inv.allFinite();
}

}  // namespace qshape::solver::detail
