#include "structured/diagonal_sum_gram.hpp"

namespace qshape::solver::detail {

DiagonalSumGram::DiagonalSumGram(Index leading)
    : leading_(leading),
      autocorrelation_(leading),
      gamma_(2 * leading + 1, 2 * leading + 1),
      shifted_v_(leading, leading) {}

namespace {

// Column k of `out` = T_k x = (S_k x + S_k' x) / 2 (x itself for k = 0): shifted copies.
void fill_shifted(const Eigen::VectorXd& x, Eigen::MatrixXd& out) {
  const Index L = x.size();
  out.resize(L, L);
  out.col(0) = x;
  for (Index k = 1; k < L; ++k) {
    auto column = out.col(k);
    column.setZero();
    column.tail(L - k) += 0.5 * x.head(L - k);
    column.head(L - k) += 0.5 * x.tail(L - k);
  }
}

}  // namespace

const Eigen::MatrixXd& DiagonalSumGram::compute(const Eigen::MatrixXd& s,
                                                const Eigen::MatrixXd& v) {
  const Index L = leading_;
  const auto s_lead = s.topLeftCorner(L, L);
  const auto v_lead = v.topLeftCorner(L, L);
  const Eigen::VectorXd s_border = s.col(L).head(L);
  const Eigen::VectorXd v_border = v.col(L).head(L);
  const double sigma = s(L, L);
  const double nu = v(L, L);

  autocorrelation_.compute(s_lead, v_lead);
  for (Index l = 0; l < L; ++l)
    for (Index k = l; k < L; ++k) {
      const double value = 0.25 * autocorrelation_.sign_sum(k, l);
      gamma_(k, l) = value;
      gamma_(l, k) = value;
    }

  fill_shifted(v_border, shifted_v_);
  fill_shifted(s_border, shifted_s_);
  for (Index k = 0; k < L; ++k) {
    const double rho = v_border.dot(shifted_s_.col(k));  // v' T_k s
    gamma_(k, L) = rho;
    gamma_(L, k) = rho;
  }
  auto t_border = gamma_.block(0, L + 1, L, L);
  t_border.noalias() = 0.5 * shifted_v_.transpose() * s_lead;
  t_border.noalias() += 0.5 * shifted_s_.transpose() * v_lead;
  gamma_.block(L + 1, 0, L, L) = t_border.transpose();

  gamma_(L, L) = sigma * nu;
  gamma_.row(L).tail(L) = 0.5 * (nu * s_border + sigma * v_border).transpose();
  gamma_.col(L).tail(L) = 0.5 * (nu * s_border + sigma * v_border);
  auto border_border = gamma_.bottomRightCorner(L, L);
  border_border = 0.25 * (sigma * v_lead + nu * s_lead);
  border_border.noalias() += 0.25 * v_border * s_border.transpose();
  border_border.noalias() += 0.25 * s_border * v_border.transpose();
  return gamma_;
}

const Eigen::MatrixXd& DiagonalSumGram::compute(const Eigen::MatrixXd& v) {
  const Index L = leading_;
  const auto v_lead = v.topLeftCorner(L, L);
  const Eigen::VectorXd border = v.col(L).head(L);
  const double nu = v(L, L);

  autocorrelation_.compute(v_lead);
  for (Index l = 0; l < L; ++l)
    for (Index k = l; k < L; ++k) {
      // R(-a, -b) = R(a, b): the sign sum is 2 (R(k, l) + R(k, -l)).
      const double value = 0.25 * autocorrelation_.sign_sum(k, l);
      gamma_(k, l) = value;
      gamma_(l, k) = value;
    }

  fill_shifted(border, shifted_v_);  // T_k v, shifted copies of the border of V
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
