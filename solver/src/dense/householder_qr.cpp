#include "dense/householder_qr.hpp"

#include <algorithm>

#include <lapack.h>

namespace qshape::solver::detail {

bool HouseholderQr::compute(const Eigen::MatrixXd& a) {
  factors_ = a;
  const Eigen::Index rows = a.rows(), cols = a.cols(), k = std::min(rows, cols);
  tau_.resize(k);
  if (k == 0) return true;
  const lapack_int m = static_cast<lapack_int>(rows), n = static_cast<lapack_int>(cols);
  lapack_int info = 0, query = -1;
  double optimal = 0.0;
  LAPACK_dgeqrf(&m, &n, factors_.data(), &m, tau_.data(), &optimal, &query, &info);
  if (info != 0) return false;
  const lapack_int size = std::max<lapack_int>(static_cast<lapack_int>(optimal), n);
  if (work_.size() < size) work_.resize(size);
  LAPACK_dgeqrf(&m, &n, factors_.data(), &m, tau_.data(), work_.data(), &size, &info);
  return info == 0;
}

Eigen::MatrixXd HouseholderQr::r() const {
  const Eigen::Index k = std::min(factors_.rows(), factors_.cols());
  return factors_.topRows(k).triangularView<Eigen::Upper>();
}

}  // namespace qshape::solver::detail
