#include "structured/diagonal_sum_gram.hpp"

namespace qshape::solver::detail {

DiagonalSumGram::DiagonalSumGram(Index leading)
    : leading_(leading),
      autocorrelation_(leading),
      gamma_(2 * leading + 1, 2 * leading + 1),
      shifted_v_(leading, leading) {}

const Eigen::MatrixXd& DiagonalSumGram::compute(const Eigen::MatrixXd& v) {
  const Index L = leading_;
  const auto v_lead = v.topLeftCorner(L, L);
  const Eigen::VectorXd border = v.col(L).head(L);
  const double nu = v(L, L);

  autocorrelation_.compute(v_lead);
  for (Index l = 0; l < L; ++l)
    for (Index k = l; k < L; ++k) {
      const double value = 0.5 * (autocorrelation_.lag(k, l) + autocorrelation_.lag(k, -l));
      gamma_(k, l) = value;
      gamma_(l, k) = value;
    }

  // T_k v = (S_k v + S_k' v) / 2, shifted copies of the border of V.
  shifted_v_.col(0) = border;
  for (Index k = 1; k < L; ++k) {
    auto column = shifted_v_.col(k);
    column.setZero();
    column.tail(L - k) += 0.5 * border.head(L - k);
    column.head(L - k) += 0.5 * border.tail(L - k);
  }
  for (Index k = 0; k < L; ++k) {
    const double rho = border.head(L - k).dot(border.tail(L - k));
    gamma_(k, L) = rho;
    gamma_(L, k) = rho;
  }
  auto t_border = gamma_.block(0, L + 1, L, L);
  t_border.noalias() = shifted_v_.transpose() * v_lead;
  gamma_.block(L + 1, 0, L, L) = t_border.transpose();

  gamma_(L, L) = nu * nu;
  gamma_.row(L).tail(L) = nu * border.transpose();
  gamma_.col(L).tail(L) = nu * border;
  auto border_border = gamma_.bottomRightCorner(L, L);
  border_border = 0.5 * nu * v_lead;
  border_border.noalias() += 0.5 * border * border.transpose();
  return gamma_;
}

}  // namespace qshape::solver::detail
