#include "structured/diagonal_sum_backend.hpp"

#include <stdexcept>

#include "qshape/solver/cone_scaling.hpp"

namespace qshape::solver {

std::unique_ptr<KktBackend> make_diagonal_sum_backend(const Options& options) {
  options.validate();
  return std::make_unique<detail::DiagonalSumBackend>();
}

}  // namespace qshape::solver

namespace qshape::solver::detail {
namespace {

// blockdiag(blocks) x, the blocks placed at `offsets` along the rows of x.
Eigen::MatrixXd block_diagonal_times(const std::vector<Eigen::MatrixXd>& blocks,
                                     const std::vector<Index>& offsets,
                                     const Eigen::Ref<const Eigen::MatrixXd>& x) {
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Index size = blocks[k].rows();
    out.middleRows(offsets[k], size).noalias() = blocks[k] * x.middleRows(offsets[k], size);
  }
  return out;
}

}  // namespace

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
    const auto gamma_bb = gamma.bottomRightCorner(border, border);
    coupling_.noalias() = ae * kd_t;  // U
    // (H_k + dd I) per cone, or its inverse for Woodbury.
    cone_block_inverses_.clear();
    std::vector<Eigen::MatrixXd> blocks;
    for (std::size_t k = 0; k < rows.other_cones.size(); ++k) {
      Eigen::MatrixXd h = scaling.dense_block(k + 1, ScalingOperator::H);
      h.diagonal().array() += dd;
      blocks.push_back(std::move(h));
    }
    if (cone_rows <= border) {
      method_ = ConeBlockMethod::direct;
      Eigen::MatrixXd z = ae * gamma_bb * ae.transpose();
      for (std::size_t k = 0; k < blocks.size(); ++k)
        z.block(cone_block_offsets_[k], cone_block_offsets_[k], blocks[k].rows(),
                blocks[k].rows()) += blocks[k];
      z_factor_.compute(z);
      if (z_factor_.info() != Eigen::Success) return false;
      s.noalias() -= coupling_.transpose() * z_factor_.solve(coupling_);
    } else {
      // Z^{-1} = De^{-1} - De^{-1} A_E L_g (I + L_g' Phi L_g)^{-1} L_g' A_E' De^{-1},
      // Phi = A_E' De^{-1} A_E, Gamma_bb = L_g L_g' (no inverse of Gamma_bb is formed).
      method_ = ConeBlockMethod::woodbury;
      for (const Eigen::MatrixXd& h : blocks) {
        Eigen::LLT<Eigen::MatrixXd> llt(h);
        if (llt.info() != Eigen::Success) return false;
        cone_block_inverses_.push_back(llt.solve(Eigen::MatrixXd::Identity(h.rows(), h.cols())));
      }
      Eigen::LLT<Eigen::MatrixXd> gamma_llt(gamma_bb);
      if (gamma_llt.info() != Eigen::Success) return false;
      gram_border_factor_ = gamma_llt.matrixL();
      const Eigen::MatrixXd ae_lg = ae * gram_border_factor_;
      Eigen::MatrixXd capacitance =
          ae_lg.transpose() *
          block_diagonal_times(cone_block_inverses_, cone_block_offsets_, ae_lg);
      capacitance.diagonal().array() += 1.0;
      capacitance_factor_.compute(capacitance);
      if (capacitance_factor_.info() != Eigen::Success) return false;
      const Eigen::MatrixXd de_inv_u =
          block_diagonal_times(cone_block_inverses_, cone_block_offsets_, coupling_);
      const Eigen::MatrixXd wt = ae_lg.transpose() * de_inv_u;
      s.noalias() -= coupling_.transpose() * de_inv_u;
      s.noalias() += wt.transpose() * capacitance_factor_.solve(wt);
    }
  }
  schur_factor_.compute(s);
  return schur_factor_.info() == Eigen::Success;
}

Vector DiagonalSumBackend::apply_cone_block_inverse(const Vector& r) const {
  if (method_ == ConeBlockMethod::direct) return z_factor_.solve(r);
  const Eigen::MatrixXd& ae = rows_->cone_rows;
  const Vector de_inv_r = block_diagonal_times(cone_block_inverses_, cone_block_offsets_, r);
  const Vector t = gram_border_factor_.transpose() * (ae.transpose() * de_inv_r);
  const Vector back = ae * (gram_border_factor_ * capacitance_factor_.solve(t));
  return de_inv_r - block_diagonal_times(cone_block_inverses_, cone_block_offsets_, back);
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
  const Eigen::MatrixXd t = v_ * rx_matrix * v_ - rz_x;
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
  const Eigen::MatrixXd u = -(rz_x + v_ * dz_x * v_);
  dx = svec(u).cwiseQuotient(rows.column_scale);
  dz.resize(svec_n + cone_rows);
  dz.head(svec_n) = svec(dz_x);
  if (cone_rows > 0) dz.tail(cone_rows) = w_e;
}

}  // namespace qshape::solver::detail
