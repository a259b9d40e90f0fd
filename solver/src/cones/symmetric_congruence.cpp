#include "cones/symmetric_congruence.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace qshape::solver::detail {
namespace {

// A sparse X pays below this fraction of nonzeros: the dense-sparse product is O(n nnz) against
// the GEMM's 2 n^3, at a far lower rate per flop.
constexpr double kSparseFraction = 1.0 / 16.0;

}  // namespace

Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd bx(b.rows(), x.cols());
  bx.noalias() = b * x;
  Eigen::MatrixXd full(b.rows(), b.rows());
  full.noalias() = bx * b.transpose();
  return full.selfadjointView<Eigen::Lower>();
}

Eigen::MatrixXd triangular_congruence(const Eigen::MatrixXd& b, Triangle shape,
                                      const Eigen::MatrixXd& x) {
  const Eigen::Index n = b.rows();
  Eigen::MatrixXd bx(n, n), full(n, n);
  if (shape == Triangle::lower) {
    bx.noalias() = b.triangularView<Eigen::Lower>() * x;
    full.noalias() = b.triangularView<Eigen::Lower>() * bx.transpose();
  } else {
    bx.noalias() = b.triangularView<Eigen::Upper>() * x;
    full.noalias() = b.triangularView<Eigen::Upper>() * bx.transpose();
  }
  return full.selfadjointView<Eigen::Lower>();
}

Eigen::MatrixXd symmetric_two_sided_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& x,
                                            const Eigen::MatrixXd& b) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd ax(n, n);
  const Eigen::Index nonzeros = (x.array() != 0.0).count();
  if (static_cast<double>(nonzeros) <= kSparseFraction * static_cast<double>(n * n)) {
    const Eigen::SparseMatrix<double> sparse_x = x.sparseView();
    ax.noalias() = a * sparse_x;
  } else {
    ax.noalias() = a * x;
  }
  Eigen::MatrixXd axb(n, n);
  axb.noalias() = ax * b;
  Eigen::MatrixXd out = 0.5 * (axb + axb.transpose());
  return out;
}

}  // namespace qshape::solver::detail
