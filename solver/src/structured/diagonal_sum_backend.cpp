#include "structured/diagonal_sum_backend.hpp"

#include <stdexcept>

#include "cones/symmetric_congruence.hpp"
#include "qshape/solver/cone_scaling.hpp"

namespace qshape::solver {

std::unique_ptr<KktBackend> make_diagonal_sum_backend(const Options& options) {
  options.validate();
  return std::make_unique<detail::DiagonalSumBackend>();
}

}  // namespace qshape::solver

namespace qshape::solver::detail {
void DiagonalSumBackend::analyze(const ConicProblem& scaled_problem) {
  DiagonalSumAnalysis analysis = analyze_diagonal_sum_rows(scaled_problem);
  if (!analysis.rows)
    throw std::invalid_argument("diagonal_sum backend: the problem lacks the structure: " +
                                analysis.mismatch);
  rows_ = std::move(analysis.rows);
  gram_.emplace(rows_->leading);
  cone_block_offsets_.clear();
  Index offset = 0;
  for (const ConeSpec& cone : rows_->other_cones) {
    cone_block_offsets_.push_back(offset);
    offset += cone.size();
  }
}

FactorStatus DiagonalSumBackend::factor(const ConeScaling& scaling, const Regularization& reg) {
  if (!rows_) throw std::logic_error("diagonal_sum backend: factor() before analyze()");
  const PsdScaling& w = scaling.psd(0);
  if (w.V.size() > 0) {
    v_ = w.V;
  } else {
    v_.noalias() = w.R * w.R.transpose();
  }
  // The reduced matrices are positive definite without regularisation (A has full row rank and
  // H > 0), so the first attempt solves K0 exactly and the engine's refinement has nothing left
  // to correct; the requested regularisation, then its dynamic growth, are the fallbacks.
  Regularization current = reg;
  if (factor_with(scaling, 0.0)) {
    used_ = current;
    used_.dual = 0.0;
    used_.primal = 0.0;
    return FactorStatus::ok;
  }
  for (int attempt = 0;; ++attempt) {
    if (factor_with(scaling, current.dual)) {
      used_ = current;
      return attempt == 0 ? FactorStatus::ok : FactorStatus::regularized;
    }
    if (!current.dynamic || attempt >= current.max_retries) return FactorStatus::failed;
    current.grow();
  }
}

bool DiagonalSumBackend::factor_with(const ConeScaling& scaling, double dd) {
  const DiagonalSumRows& rows = *rows_;
  const Index L = rows.leading;
  const Index border = L + 1;  // [E_cc, F_0 .. F_{L-1}]
  const Eigen::MatrixXd& gamma = gram_->compute(v_);

  // M_DD = C_D Gamma C_D' and Kd = C_D Gamma[:, border] (both through Gamma C_D').
  const Eigen::MatrixXd gamma_cd = gamma * rows.equality.transpose();
  Eigen::MatrixXd s = rows.equality * gamma_cd;
  s.diagonal().array() += dd;
  const Eigen::MatrixXd kd_t = gamma_cd.bottomRows(border);  // Kd'

  const Eigen::MatrixXd& ae = rows.cone_rows;
  const Index cone_rows = ae.rows();
  method_ = ConeBlockMethod::none;
  if (cone_rows > 0) {
    // Z = blockdiag(H_k + dd I) + A_E Gamma_bb A_E', factored as it stands. A Woodbury update on
    // the factor of Gamma_bb would cost O(|E|) instead of O(|E|^3), but it subtracts two nearly
    // equal terms once the cone scalings H_k are ill-conditioned: it lost all accuracy near the
    // end of solves (refined residuals 1e-1 at mu 1e-5, qfilter_reduced_random_test).
    method_ = ConeBlockMethod::direct;
    const auto gamma_bb = gamma.bottomRightCorner(border, border);
    coupling_.noalias() = ae * kd_t;  // U
    Eigen::MatrixXd z = ae * gamma_bb * ae.transpose();
    for (std::size_t k = 0; k < rows.other_cones.size(); ++k) {
      Eigen::MatrixXd h = scaling.dense_block(k + 1, ScalingOperator::H);
      h.diagonal().array() += dd;
      z.block(cone_block_offsets_[k], cone_block_offsets_[k], h.rows(), h.rows()) += h;
    }
    z_factor_.compute(z);
    if (z_factor_.info() != Eigen::Success) return false;
    s.noalias() -= coupling_.transpose() * z_factor_.solve(coupling_);
  }
  schur_factor_.compute(s);
  return schur_factor_.info() == Eigen::Success;
}

Vector DiagonalSumBackend::apply_cone_block_inverse(const Vector& r) const {
  return z_factor_.solve(r);
}

void DiagonalSumBackend::solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx,
                               Vector& dy, Vector& dz) {
  const DiagonalSumRows& rows = *rows_;
  const Index n = rows.order;
  const Index L = rows.leading;
  const Index svec_n = rows.column_scale.size();
  const Index cone_rows = rows.cone_rows.rows();
  const Vector rx_scaled = rx.cwiseQuotient(rows.column_scale);
  const Eigen::MatrixXd rz_x = smat(rz.head(svec_n), n);

  // Right side B~ (H_X rx~ - rz_X) - (ry, rz_E), through the basis coordinates.
  const Eigen::MatrixXd rx_matrix = smat(rx_scaled, n);
  const Eigen::MatrixXd t = symmetric_congruence(v_, rx_matrix) - rz_x;
  const Vector coordinates = basis_coordinates(t);
  const Vector rhs_d = rows.equality * coordinates - ry;

  Vector w_e;
  Vector rhs_s = rhs_d;
  Vector rhs_e;
  if (cone_rows > 0) {
    rhs_e = rows.cone_rows * coordinates.tail(L + 1) - rz.tail(cone_rows);
    rhs_s.noalias() -= coupling_.transpose() * apply_cone_block_inverse(rhs_e);
  }
  dy = schur_factor_.solve(rhs_s);
  Vector dual_coordinates = rows.equality.transpose() * dy;
  if (cone_rows > 0) {
    w_e = apply_cone_block_inverse(rhs_e - coupling_ * dy);
    dual_coordinates.tail(L + 1).noalias() += rows.cone_rows.transpose() * w_e;
  }

  // dz_X = B~'w - rx~;  dx = -(rz_X + H_X dz_X) ./ d.
  const Eigen::MatrixXd dz_x = basis_combination(dual_coordinates, L) - rx_matrix;
  const Eigen::MatrixXd u = -(rz_x + symmetric_congruence(v_, dz_x));
  dx = svec(u).cwiseQuotient(rows.column_scale);
  dz.resize(svec_n + cone_rows);
  dz.head(svec_n) = svec(dz_x);
  if (cone_rows > 0) dz.tail(cone_rows) = w_e;
}

}  // namespace qshape::solver::detail
