#include "cones/symmetric_congruence.hpp"

#include <Eigen/Dense>

namespace qshape::solver::detail {

Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd bx(b.rows(), x.cols());
  bx.noalias() = b * x;
  Eigen::MatrixXd full(b.rows(), b.rows());
  full.noalias() = bx * b.transpose();
  return full.selfadjointView<Eigen::Lower>();
}

}  // namespace qshape::solver::detail
