// The Householder QR of a tall matrix by LAPACK's blocked dgeqrf (BLAS-3), in LAPACK's (and
// Eigen's HouseholderSequence's) storage: R in the upper triangle, the reflectors' essential
// parts below it with their coefficients tau, so that Q = H_1 ... H_k, H_i = I - tau_i v_i v_i'.
// Eigen's own HouseholderQR factors a 774 x 130 matrix some 3x slower here (its panels are
// unblocked), which the diagonal-sum backend paid at every factorisation with many bounds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Householder>

namespace qshape::solver::detail {

class HouseholderQr {
 public:
  // Factors a (rows >= 0, cols >= 0); false when LAPACK reports an error.
  bool compute(const Eigen::MatrixXd& a);
  // The k = min(rows, cols) reflectors as an Eigen sequence: apply Q or Q' to vectors with it.
  Eigen::HouseholderSequence<Eigen::MatrixXd, Eigen::VectorXd> householder_q() const {
    return {factors_, tau_};
  }
  // R's first min(rows, cols) rows (upper triangular).
  Eigen::MatrixXd r() const;

 private:
  Eigen::MatrixXd factors_;
  Eigen::VectorXd tau_;
  Eigen::VectorXd work_;
};

}  // namespace qshape::solver::detail
