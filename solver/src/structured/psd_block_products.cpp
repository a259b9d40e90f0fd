#include "structured/psd_block_products.hpp"

#include <algorithm>
#include <limits>

#include "cones/symmetric_congruence.hpp"

namespace qshape::solver::detail {

bool has_few_entries(const Vector& v, Index order) {
  return (v.array() != 0.0).count() <= std::max<Index>(2, order / 4);
}

void PsdBlockProducts::set(const PsdScaling& w) {
  if (w.V.size() > 0) {
    v_ = w.V;
  } else {
    v_.noalias() = w.R * w.R.transpose();
  }
  if (w.direction == PsdDirection::hkm) {
    s_ = w.S;  // H(U) = (S U V + V U S) / 2, V = Z^{-1}
  } else {
    s_.resize(0, 0);  // H(U) = V U V
  }
  remembered_rx_.resize(0);
}

Eigen::MatrixXd PsdBlockProducts::apply(const Eigen::MatrixXd& u) const {
  if (!hkm()) return symmetric_congruence(v_, u);
  Eigen::MatrixXd su(u.rows(), u.cols());
  su.noalias() = s_ * u;
  Eigen::MatrixXd suv(u.rows(), u.cols());
  suv.noalias() = su * v_;
  return 0.5 * (suv + suv.transpose());
}

double PsdBlockProducts::entry(const Eigen::MatrixXd& u, Index i, Index j) const {
  if (!hkm()) return v_.col(i).dot(u * v_.col(j));
  return 0.5 * (s_.col(i).dot(u * v_.col(j)) + v_.col(i).dot(u * s_.col(j)));
}

Eigen::MatrixXd PsdBlockProducts::rx_congruence(const Vector& rx_scaled,
                                                const Eigen::MatrixXd& rx_matrix) {
  const Index n = v_.rows();
  // Each entry pair (i, j) of R adds R_ij H(e_i e_j' + e_j e_i'): R_ij (v_i v_j' + v_j v_i')
  // (v_i = V e_i) for NT, R_ij (s_i v_j' + v_j s_i' + s_j v_i' + v_i s_j') / 2 for HKM.
  if (has_few_entries(rx_scaled, n) && hkm()) {
    // half = S R V / 2 = sum over all (i, j) of R_ij s_i v_j' / 2; H_X R = half + half'.
    Eigen::MatrixXd half = Eigen::MatrixXd::Zero(n, n);
    for (Index j = 0; j < n; ++j)
      for (Index i = j; i < n; ++i) {
        const double r = rx_matrix(i, j);
        if (r == 0.0) continue;
        half.noalias() += 0.5 * r * s_.col(i) * v_.col(j).transpose();
        if (i != j) half.noalias() += 0.5 * r * s_.col(j) * v_.col(i).transpose();
      }
    return half + half.transpose();
  }
  if (has_few_entries(rx_scaled, n)) {
    Eigen::MatrixXd result = Eigen::MatrixXd::Zero(n, n);
    for (Index j = 0; j < n; ++j)
      for (Index i = j; i < n; ++i) {
        const double r = rx_matrix(i, j);
        if (r == 0.0) continue;
        if (i == j) {
          result.noalias() += r * v_.col(i) * v_.col(i).transpose();
        } else {
          result.noalias() += r * v_.col(i) * v_.col(j).transpose();
          result.noalias() += r * v_.col(j) * v_.col(i).transpose();
        }
      }
    return result;
  }
  // rx~ = alpha * remembered rx~ to rounding: H_X R is alpha times the remembered product.
  if (remembered_rx_.size() == rx_scaled.size()) {
    Index k = 0;
    const double largest = remembered_rx_.cwiseAbs().maxCoeff(&k);
    if (largest > 0.0) {
      const double alpha = rx_scaled(k) / remembered_rx_(k);
      const double mismatch = (rx_scaled - alpha * remembered_rx_).lpNorm<Eigen::Infinity>();
      if (mismatch <=
          8.0 * std::numeric_limits<double>::epsilon() * rx_scaled.lpNorm<Eigen::Infinity>())
        return alpha * remembered_congruence_;
    }
  }
  // The product of the largest rx~ at this scaling is kept: the predictor's, whose multiple the
  // corrector brings; the refinement solves in between have residuals for right sides, orders of
  // magnitude smaller, and must not displace it.
  if (remembered_rx_.size() != 0 &&
      rx_scaled.lpNorm<Eigen::Infinity>() <= remembered_rx_.lpNorm<Eigen::Infinity>())
    return apply(rx_matrix);
  remembered_congruence_ = apply(rx_matrix);
  remembered_rx_ = rx_scaled;
  return remembered_congruence_;
}

}  // namespace qshape::solver::detail
