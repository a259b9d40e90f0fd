#include "cones/symmetric_congruence.hpp"

#include <Eigen/Dense>

namespace qshape::solver::detail {

Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd bx(b.rows(), x.cols());
  bx.noalias() = b * x;
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(b.rows(), b.rows());
  lower.triangularView<Eigen::Lower>() = bx * b.transpose();
  return lower.selfadjointView<Eigen::Lower>();
}

}  // namespace qshape::solver::detail
