#include "schur_backend.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "backends/kkt_assembly.hpp"

namespace qshape::solver {

// Declared in kkt_backend.hpp: make_kkt_backend() builds this backend for
// BackendKind::schur.
std::unique_ptr<KktBackend> make_schur_backend(const Options& options) {
  options.validate();
  return std::make_unique<schur::SchurBackend>();
}

namespace schur {

using detail::smallest_pivot;

SchurBackend::SchurBackend(const FormulaCostModel& model) : model_(model) {
  model_.validate();
}

const SchurAssembler& SchurBackend::assembler() const {
  if (!assembler_) throw std::logic_error("SchurBackend::assembler: analyze() was not called");
  return *assembler_;
}

void SchurBackend::analyze(const ConicProblem& scaled_problem) {
  validate(scaled_problem);
  problem_ = &scaled_problem;
  assembler_.emplace(scaled_problem.G, scaled_problem.cones, model_);
  dense_a_ = Eigen::MatrixXd(scaled_problem.A);
  if (dense_a_.cols() != scaled_problem.num_variables())
    dense_a_.setZero(scaled_problem.num_equalities(), scaled_problem.num_variables());
  m_.resize(scaled_problem.num_variables(), scaled_problem.num_variables());
  work_rows_.resize(scaled_problem.num_cone_rows());
  Index largest_psd = 0;
  for (const ConeSpec& cone : scaled_problem.cones)
    if (cone.kind == ConeKind::psd) largest_psd = std::max(largest_psd, cone.dim);
  exact_rows_ = largest_psd >= kExactRowsMinOrder ? scaled_problem.num_cone_rows() : 0;
  factored_ = false;
}

void SchurBackend::update_values(const ConicProblem& scaled_problem) {
  if (problem_ != &scaled_problem || !assembler_) {
    analyze(scaled_problem);
    return;
  }
  assembler_->update_values(scaled_problem.G);
  dense_a_ = Eigen::MatrixXd(scaled_problem.A);
  if (dense_a_.cols() != scaled_problem.num_variables())
    dense_a_.setZero(scaled_problem.num_equalities(), scaled_problem.num_variables());
  factored_ = false;
}

bool SchurBackend::factor_with(const Regularization& reg) {
  // M + dp I: the assembler leaves M's lower triangle in m_, which LLT<Lower> reads.
  Eigen::MatrixXd shifted = m_;
  shifted.diagonal().array() += reg.primal;
  m_factor_.compute(shifted);
  if (m_factor_.info() != Eigen::Success || !(smallest_pivot(m_factor_) >= reg.threshold))
    return false;
  if (dense_a_.rows() == 0) return true;
  // S = A (M + dp I)^{-1} A' + dd I = Y'Y + dd I with Y = L^{-1} A'.
  l_inv_at_ = dense_a_.transpose();
  m_factor_.matrixL().solveInPlace(l_inv_at_);
  Eigen::MatrixXd s = Eigen::MatrixXd::Identity(dense_a_.rows(), dense_a_.rows()) * reg.dual;
  s.selfadjointView<Eigen::Lower>().rankUpdate(l_inv_at_.transpose());
  s_factor_.compute(s);
  return s_factor_.info() == Eigen::Success && smallest_pivot(s_factor_) >= reg.threshold;
}

FactorStatus SchurBackend::factor(const ConeScaling& scaling, const Regularization& reg) {
  if (problem_ == nullptr) throw std::logic_error("SchurBackend::factor: analyze() was not called");
  inverse_scalings_from(scaling, inverse_);
  assembler_->assemble(inverse_, m_);
  used_ = reg;
  factored_ = false;
  for (int attempt = 0;; ++attempt) {
    if (factor_with(used_)) {
      factored_ = true;
      return attempt == 0 ? FactorStatus::ok : FactorStatus::regularized;
    }
    if (!reg.dynamic || attempt >= reg.max_retries) return FactorStatus::failed;
    // A zero regularisation cannot grow by a factor: restart it from the pivot threshold.
    used_.grow();
  }
}

void SchurBackend::solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx,
                         Vector& dy, Vector& dz) {
  if (!factored_) throw std::logic_error("SchurBackend::solve: no successful factor()");
  const ConicProblem& p = *problem_;
  // Right-hand side of the reduced system: rx + G' H^{-1} rz.
  apply_inverse_scaling(p.cones, inverse_, rz, work_rows_);
  Vector r1 = rx;
  r1.noalias() += p.G.transpose() * work_rows_;
  solve_reduced_x_y(r1, ry, dx, dy);
  // dz = H^{-1} (G dx - rz): one product with H^{-1} of the difference, whose rounding the
  // endgames of the NT direction were tuned on.
  const Vector g_dx = p.G * dx - rz;
  dz.resize(p.num_cone_rows());
  apply_inverse_scaling(p.cones, inverse_, g_dx, dz);
}

bool SchurBackend::solve_inverse_z_rows(const Vector& rx, const Vector& ry, const Vector& qz,
                                        Vector& dx, Vector& dy, Vector& dz) {
  if (!factored_)
    throw std::logic_error("SchurBackend::solve_inverse_z_rows: no successful factor()");
  const ConicProblem& p = *problem_;
  Vector r1 = rx;
  r1.noalias() += p.G.transpose() * qz;
  solve_reduced_x_y(r1, ry, dx, dy);
  refine_reduced_x_y(r1, ry, dx, dy);
  const Vector g_dx = p.G * dx;
  dz.resize(p.num_cone_rows());
  apply_inverse_scaling(p.cones, inverse_, g_dx, dz);
  dz -= qz;
  return true;
}

// Against the unregularised [M A'; A 0] with the assembled M: O(n^2 + p n) a step, where a
// refinement of the whole KKT system would apply H^{-1} again (a GEMM of the block order).
void SchurBackend::refine_reduced_x_y(const Vector& r1, const Vector& ry, Vector& dx,
                                      Vector& dy) const {
  auto residual = [&](const Vector& x, const Vector& y, Vector& e1, Vector& e2) {
    e1 = r1;
    e1.noalias() -= m_.selfadjointView<Eigen::Lower>() * x;
    if (dense_a_.rows() > 0) {
      e1.noalias() -= dense_a_.transpose() * y;
      e2 = ry - dense_a_ * x;
    } else {
      e2.resize(0);
    }
    return std::max(e1.lpNorm<Eigen::Infinity>(),
                    e2.size() > 0 ? e2.lpNorm<Eigen::Infinity>() : 0.0);
  };
  const double scale = 1.0 + std::max(r1.lpNorm<Eigen::Infinity>(),
                                      ry.size() > 0 ? ry.lpNorm<Eigen::Infinity>() : 0.0);
  Vector e1, e2, cx, cy;
  double norm = residual(dx, dy, e1, e2);
  for (int step = 0; step < kReducedRefinementSteps && norm > kReducedRefinementTolerance * scale;
       ++step) {
    solve_reduced_x_y(e1, e2, cx, cy);
    Vector x = dx + cx, y = dy + cy;
    Vector f1, f2;
    const double new_norm = residual(x, y, f1, f2);
    if (!(new_norm < norm)) break;
    dx = std::move(x);
    dy = std::move(y);
    e1 = std::move(f1);
    e2 = std::move(f2);
    norm = new_norm;
  }
}

void SchurBackend::solve_reduced_x_y(const Vector& r1, const Vector& ry, Vector& dx,
                                     Vector& dy) const {
  dx = m_factor_.solve(r1);
  if (dense_a_.rows() > 0) {
    // S dy = A (M + dp I)^{-1} r1 - ry, then dx = (M + dp I)^{-1} (r1 - A' dy).
    dy = s_factor_.solve(dense_a_ * dx - ry);
    dx -= m_factor_.solve(dense_a_.transpose() * dy);
  } else {
    dy.resize(0);
  }
}

}  // namespace schur
}  // namespace qshape::solver
