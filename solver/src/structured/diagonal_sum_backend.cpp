#include "structured/diagonal_sum_backend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/QR>

#include "backends/kkt_assembly.hpp"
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
  const bool same_leading = rows_ && gram_ && rows_->leading == analysis.rows->leading;
  rows_ = std::move(analysis.rows);
  if (!same_leading) gram_.emplace(rows_->leading);
  cone_block_offsets_.clear();
  Index offset = 0;
  for (const ConeSpec& cone : rows_->other_cones) {
    cone_block_offsets_.push_back(offset);
    offset += cone.size();
  }
}

FactorStatus DiagonalSumBackend::factor(const ConeScaling& scaling, const Regularization& reg) {
  if (!rows_) throw std::logic_error("diagonal_sum backend: factor() before analyze()");
  products_.set(scaling.psd(0));
  // The reduced matrices are positive definite without regularisation (A has full row rank and
  // H > 0).
  return factor_exact_then_regularized(reg, used_, [&](double dd, double pivot_threshold) {
    return factor_with(scaling, dd, pivot_threshold);
  });
}

DiagonalSumBackend::ConeBlockMethod DiagonalSumBackend::choose_cone_block_method(
    Index cone_rows, Index equality_rows, Index leading) {
  if (cone_rows == 0) return ConeBlockMethod::none;
  const double e = static_cast<double>(cone_rows);
  const double b = static_cast<double>(leading + 1);
  const double p = static_cast<double>(equality_rows);
  // Flops of forming and factoring Z, U = A_E Kd' and U'Z^{-1}U, against those of the QR of
  // Ld^{-1} A_E, forming and factoring C C', G = C^{-1} R Kd' and G'G (factor_low_rank).
  const double direct = 2.0 * e * b * b + 2.0 * e * e * b + e * e * e / 3.0 + 2.0 * e * b * p +
                        2.0 * e * e * p + 2.0 * e * p * p;
  const double low_rank = 2.0 * e * b * b + 6.0 * b * b * b + 2.0 * b * b * p + 2.0 * b * p * p;
  return direct <= low_rank ? ConeBlockMethod::direct : ConeBlockMethod::low_rank;
}

bool DiagonalSumBackend::factor_with(const ConeScaling& scaling, double dd,
                                     double pivot_threshold) {
  const DiagonalSumRows& rows = *rows_;
  const Index L = rows.leading;
  const Index border = L + 1;  // [E_cc, F_0 .. F_{L-1}]
  const Eigen::MatrixXd& gamma = products_.hkm() ? gram_->compute(products_.s(), products_.v())
                                                 : gram_->compute(products_.v());

  // M_DD = C_D Gamma C_D' and Kd = C_D Gamma[:, border] (both through Gamma C_D').
  const Eigen::MatrixXd gamma_cd = gamma * rows.equality.transpose();
  Eigen::MatrixXd s = rows.equality * gamma_cd;
  s.diagonal().array() += dd;
  kd_t_ = gamma_cd.bottomRows(border);  // Kd'
  gamma_bb_ = gamma.bottomRightCorner(border, border);

  method_ = choose_cone_block_method(rows.cone_rows.rows(), rows.equality.rows(), L);
  if (method_ != ConeBlockMethod::none) {
    // A Gamma_bb or H_k + dd I that Cholesky rejects leaves the low-rank form; Z itself may
    // still factor.
    if (method_ == ConeBlockMethod::low_rank && !factor_low_rank(scaling, dd))
      method_ = ConeBlockMethod::direct;
    if (method_ == ConeBlockMethod::direct && !factor_direct(scaling, dd)) return false;
    // S -= U' Z^{-1} U with U = A_E Kd', i.e. Kd (A_E' Z^{-1} A_E) Kd'.
    if (method_ == ConeBlockMethod::direct) {
      const Eigen::MatrixXd u = rows.cone_rows * kd_t_;
      s.noalias() -= u.transpose() * z_factor_.solve(u);
    } else {
      // Ld^{-1} U = Q [R Kd'; 0], so U'Z^{-1}U = G'G with G = C^{-1} R Kd': solved with U's
      // own columns, not by sandwiching A_E'Z^{-1}A_E (about Gamma_bb^{-1}) between Kd ~ Gamma.
      Eigen::MatrixXd g = low_rank_r_ * kd_t_;
      inner_factor_.matrixL().solveInPlace(g);
      s.noalias() -= g.transpose() * g;
    }
  }
  schur_factor_.compute(s);
  return schur_factor_.info() == Eigen::Success && smallest_pivot(schur_factor_) >= pivot_threshold;
}

// Z = blockdiag(H_k + dd I) + A_E Gamma_bb A_E', factored as it stands.
bool DiagonalSumBackend::factor_direct(const ConeScaling& scaling, double dd) {
  const DiagonalSumRows& rows = *rows_;
  const Eigen::MatrixXd& ae = rows.cone_rows;
  Eigen::MatrixXd z = ae * gamma_bb_ * ae.transpose();
  for (std::size_t k = 0; k < rows.other_cones.size(); ++k) {
    Eigen::MatrixXd h = scaling.dense_block(k + 1, ScalingOperator::H);
    h.diagonal().array() += dd;
    z.block(cone_block_offsets_[k], cone_block_offsets_[k], h.rows(), h.rows()) += h;
  }
  z_factor_.compute(z);
  return z_factor_.info() == Eigen::Success;
}

// Ld_k Ld_k' = H_k + dd I per cone and the Householder QR Ld^{-1} A_E = Q [R; 0], so that
//   Z = Ld (I + Ld^{-1} A_E Gamma_bb A_E' Ld^{-T}) Ld' = Ld Q blockdiag(C C', I) Q' Ld'
// with C C' = I + R Gamma_bb R' (r x r, r = min(|E|, L + 1)). Q is orthogonal and C C' >= I,
// so nothing is subtracted and Gamma_bb, however ill-conditioned, is never inverted or factored.
// Ld_k is the Cholesky factor, or without regularisation W_k' of the cone's own scaling
// (H_k = W_k' W_k) when Cholesky rejects the rounded H_k: the NT scaling of a magnitude bound far
// from active has a condition number beyond 1 / eps, and the direct method that took over then
// costs |E|^3 / 3 flops.
bool DiagonalSumBackend::factor_low_rank(const ConeScaling& scaling, double dd) {
  const DiagonalSumRows& rows = *rows_;
  Eigen::MatrixXd y = rows.cone_rows;  // becomes Ld^{-1} A_E
  d_inverse_factors_.resize(rows.other_cones.size());
  for (std::size_t k = 0; k < rows.other_cones.size(); ++k) {
    Eigen::MatrixXd h = scaling.dense_block(k + 1, ScalingOperator::H);
    h.diagonal().array() += dd;
    const Index o = cone_block_offsets_[k], size = h.rows();
    const Eigen::LLT<Eigen::MatrixXd> llt(h);
    Eigen::MatrixXd& inverse = d_inverse_factors_[k];
    inverse = Eigen::MatrixXd::Identity(size, size);
    if (llt.info() == Eigen::Success) {
      llt.matrixL().solveInPlace(inverse);
    } else if (dd == 0.0) {
      // H_k = W'W, whose condition number can pass 1 / eps near the solution: Ld = W', and
      // W^{-T} in the scaling's closed form (a QR of W, below, lost all accuracy of the KKT
      // solves in the last iterations of a 2048-bound design).
      inverse = scaling.dense_block(k + 1, ScalingOperator::W_inverse_transpose);
    } else {
      // H_k + dd I = [W; sqrt(dd) I]' [W; sqrt(dd) I] = R'R by a QR of the stack: a factor
      // that never forms the rounded H_k, whose cancellation Cholesky rejected.
      Eigen::MatrixXd stacked(2 * size, size);
      stacked.topRows(size) = scaling.dense_block(k + 1, ScalingOperator::W);
      stacked.bottomRows(size) = std::sqrt(dd) * Eigen::MatrixXd::Identity(size, size);
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(stacked);
      const Eigen::MatrixXd r = qr.matrixQR().topRows(size).triangularView<Eigen::Upper>();
      r.transpose().triangularView<Eigen::Lower>().solveInPlace(inverse);  // R^{-T}
      if (!inverse.allFinite()) return false;
    }
    y.middleRows(o, size) = (inverse * y.middleRows(o, size)).eval();
  }
  if (!low_rank_qr_.compute(y)) return false;
  const Index rank = std::min(y.rows(), y.cols());
  low_rank_r_ = low_rank_qr_.r();
  Eigen::MatrixXd inner = Eigen::MatrixXd::Identity(rank, rank);
  inner.noalias() += low_rank_r_ * gamma_bb_ * low_rank_r_.transpose();
  inner_factor_.compute(inner);
  if (inner_factor_.info() != Eigen::Success) {
    // I + R Gamma_bb R' >= I in exact arithmetic, but with a stiff cone scaling R grows to 1e8
    // and the rounding of R Gamma_bb R' (about eps times its norm) can make the sum indefinite.
    // A shift of that size restores it; the engine's refinement absorbs the difference.
    const double shift = static_cast<double>(rank) * std::numeric_limits<double>::epsilon() *
                         inner.diagonal().cwiseAbs().maxCoeff();
    inner.diagonal().array() += shift;
    inner_factor_.compute(inner);
  }
  return inner_factor_.info() == Eigen::Success;
}

// (Q' Ld^{-1} x) of the low-rank form: the cone-row vector in Q's coordinates.
Eigen::VectorXd DiagonalSumBackend::low_rank_coordinates(const Eigen::VectorXd& x) const {
  Eigen::VectorXd t = x;
  for (std::size_t k = 0; k < d_inverse_factors_.size(); ++k) {
    const Index o = cone_block_offsets_[k], size = d_inverse_factors_[k].rows();
    t.segment(o, size) = (d_inverse_factors_[k] * t.segment(o, size)).eval();
  }
  t.applyOnTheLeft(low_rank_qr_.householder_q().adjoint());
  return t;
}

Eigen::VectorXd DiagonalSumBackend::cone_block_solve(const Eigen::VectorXd& x) const {
  if (method_ == ConeBlockMethod::direct) return z_factor_.solve(x);
  // Z^{-1} = Ld^{-T} Q blockdiag((C C')^{-1}, I) Q' Ld^{-1}.
  Eigen::VectorXd t = low_rank_coordinates(x);
  const Index rank = inner_factor_.rows();
  t.head(rank) = inner_factor_.solve(t.head(rank));
  t.applyOnTheLeft(low_rank_qr_.householder_q());
  for (std::size_t k = 0; k < d_inverse_factors_.size(); ++k) {
    const Index o = cone_block_offsets_[k], size = d_inverse_factors_[k].rows();
    t.segment(o, size) = (d_inverse_factors_[k].transpose() * t.segment(o, size)).eval();
  }
  return t;
}

Eigen::VectorXd DiagonalSumBackend::cone_rows_adjoint_solve(const Eigen::VectorXd& x) const {
  if (method_ == ConeBlockMethod::direct) return rows_->cone_rows.transpose() * z_factor_.solve(x);
  // A_E' Z^{-1} = R' [ (C C')^{-1}  0 ] Q' Ld^{-1}  (A_E' Ld^{-T} Q = [R' 0]).
  const Eigen::VectorXd t = low_rank_coordinates(x);
  const Index rank = inner_factor_.rows();
  return low_rank_r_.transpose() * inner_factor_.solve(t.head(rank));
}

DiagonalSumBackend::DualPart DiagonalSumBackend::solve_dual_part(const Vector& rx, const Vector& ry,
                                                                 const Vector& rz, Vector& dy,
                                                                 Vector& dz) {
  const DiagonalSumRows& rows = *rows_;
  const Index n = rows.order;
  const Index L = rows.leading;
  const Index svec_n = rows.column_scale.size();
  const Index cone_rows = rows.cone_rows.rows();
  const Vector rx_scaled = rx.cwiseQuotient(rows.column_scale);
  DualPart part;
  part.rz_x = smat(rz.head(svec_n), n);

  // Right side B~ (H_X rx~ - rz_X) - (ry, rz_E), through the basis coordinates.
  const Eigen::MatrixXd rx_matrix = smat(rx_scaled, n);
  part.rhs_coordinates =
      basis_coordinates(products_.rx_congruence(rx_scaled, rx_matrix) - part.rz_x);
  const Vector& coordinates = part.rhs_coordinates;
  const Vector rhs_d = rows.equality * coordinates - ry;

  // The cone rows through U = A_E Kd': U'Z^{-1} r = Kd (A_E' Z^{-1} r), U dy = A_E (Kd' dy).
  Vector w_e;
  Vector rhs_s = rhs_d;
  Vector rhs_e;
  if (cone_rows > 0) {
    rhs_e = rows.cone_rows * coordinates.tail(L + 1) - rz.tail(cone_rows);
    rhs_s.noalias() -= kd_t_.transpose() * cone_rows_adjoint_solve(rhs_e);
  }
  dy = schur_factor_.solve(rhs_s);
  part.dual_coordinates = rows.equality.transpose() * dy;
  if (cone_rows > 0) {
    const Vector kd_dy = kd_t_ * dy;
    w_e = cone_block_solve(rhs_e - rows.cone_rows * kd_dy);
    part.dual_coordinates.tail(L + 1).noalias() += rows.cone_rows.transpose() * w_e;
  }

  // dz_X = B~'w - rx~.
  part.dz_x = basis_combination(part.dual_coordinates, L) - rx_matrix;
  dz.resize(svec_n + cone_rows);
  dz.head(svec_n) = svec(part.dz_x);
  if (cone_rows > 0) dz.tail(cone_rows) = w_e;
  return part;
}

void DiagonalSumBackend::solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx,
                               Vector& dy, Vector& dz) {
  const DualPart part = solve_dual_part(rx, ry, rz, dy, dz);
  dx = x_of_psd_rows(part.rz_x, part.dz_x);
}

// dx = -(rz_X + H_X dz_X) ./ d, from the PSD rows G dx - H dz = rz with G = -diag(d) there.
Vector DiagonalSumBackend::x_of_psd_rows(const Eigen::MatrixXd& rz_x,
                                         const Eigen::MatrixXd& dz_x) const {
  const Eigen::MatrixXd u = -(rz_x + products_.apply(dz_x));
  return svec(u).cwiseQuotient(rows_->column_scale);
}

bool DiagonalSumBackend::x_from_exact_rows(const Vector& rz, const Vector& dz, Vector& dx) const {
  const Index svec_n = rows_->column_scale.size();
  if (rz.size() < svec_n || dz.size() < svec_n) return false;
  const Index n = rows_->order;
  dx = x_of_psd_rows(smat(rz.head(svec_n), n), smat(dz.head(svec_n), n));
  return true;
}

bool DiagonalSumBackend::solve_without_x(const Vector& rx, const Vector& ry, const Vector& rz,
                                         const Vector& c, PrimalProducts& products, Vector& dy,
                                         Vector& dz) {
  const DiagonalSumRows& rows = *rows_;
  const Vector& column_scale = rows.column_scale;
  const Index n = rows.order;
  const Index L = rows.leading;
  if (c.size() != column_scale.size() || !has_few_entries(c, n)) return false;
  const DualPart part = solve_dual_part(rx, ry, rz, dy, dz);
  // U = -(rz_X + H_X dz_X) = (H_X rx~ - rz_X) - H_X B~'w, and the coordinates of H_X B for
  // B = basis_combination(w~) are Gamma w~ (diagonal_sum_gram.hpp).
  const Vector u_coordinates = part.rhs_coordinates - gram_->matrix() * part.dual_coordinates;
  products.a_dx = rows.equality * u_coordinates;
  // No GEMV without cone rows: the BLAS rejects its leading dimension 0 (and prints so).
  products.g_dx_rest =
      rows.cone_rows.rows() > 0 ? Vector(rows.cone_rows * u_coordinates.tail(L + 1)) : Vector();
  // c'dx entry by entry: the svec entry k of (i, j) is U_ii, or sqrt2 U_ij below the diagonal,
  // with U_ij = -(rz_X)_ij - v_i' dz_X v_j (v_i = V e_i).
  products.c_dx = 0.0;
  Index k = 0;
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i, ++k) {
      if (c(k) == 0.0) continue;
      const double u = -(part.rz_x(i, j) + products_.entry(part.dz_x, i, j));
      products.c_dx += c(k) * (i == j ? u : M_SQRT2 * u) / column_scale(k);
    }
  return true;
}

}  // namespace qshape::solver::detail
