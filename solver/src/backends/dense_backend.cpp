// Dense backend: the KKT system in the NT-scaled variable dz~ = W dz, as CVXOPT's dense LDL
// solver: multiplying the z rows of K0 by W^{-T} gives the symmetric quasi-definite matrix
//     [ dp I   A'     Gs'        ]
//     [ A      -dd I  0          ]     Gs = W^{-T} G,
//     [ Gs     0      -(1 + dd) I ]
// whose (z, z) block is the identity instead of H, so that the huge and tiny eigenvalues of H
// near the solution do not meet in one pivot block. It is factorised by Eigen's LDL' with
// symmetric pivoting; quasi-definite matrices have an LDL' factorisation for every symmetric
// permutation with n positive and p + m negative pivots (Vanderbei 1995), which factor() checks;
// when the check fails (a tiny or wrong-signed pivot, common near the solution) the same matrix is
// factorised by LU with partial pivoting, and only if that is singular too are (dp, dd) enlarged.
// solve() maps back dz = W^{-1} dz~.
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "backends/kkt_assembly.hpp"

namespace qshape::solver {
namespace {

class DenseBackend final : public KktBackend {
 public:
  std::string_view name() const override { return "dense"; }

  void analyze(const ConicProblem& problem) override {
    n_ = problem.num_variables();
    p_ = problem.num_equalities();
    m_ = problem.num_cone_rows();
    G_ = Eigen::MatrixXd(problem.G);
    const Index N = n_ + p_ + m_;
    base_ = Eigen::MatrixXd::Zero(N, N);
    if (p_ > 0) {
      base_.block(n_, 0, p_, n_) = Eigen::MatrixXd(problem.A);
      base_.block(0, n_, n_, p_) = base_.block(n_, 0, p_, n_).transpose();
    }
    base_.diagonal().tail(m_).setConstant(-1.0);
  }

  FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) override {
    used_ = reg;
    scaling_ = &scaling;
    Eigen::MatrixXd Gs(m_, n_);
    for (std::size_t k = 0; k < scaling.num_cones(); ++k) {
      const Index o = scaling.offset(k), size = scaling.cones()[k].size();
      if (scaling.cones()[k].kind == ConeKind::nonnegative) {
        Gs.middleRows(o, size) =
            scaling.nonnegative(k).w.cwiseInverse().asDiagonal() * G_.middleRows(o, size);
      } else {
        Gs.middleRows(o, size) =
            scaling.dense_block(k, ScalingOperator::W_inverse_transpose) * G_.middleRows(o, size);
      }
    }
    Eigen::MatrixXd K0 = base_;
    K0.block(n_ + p_, 0, m_, n_) = Gs;
    K0.block(0, n_ + p_, n_, m_) = Gs.transpose();
    use_lu_ = false;
    Eigen::MatrixXd K = regularized(K0, used_);
    ldlt_.compute(K);
    if (ldlt_.info() == Eigen::Success && inertia_ok(reg.threshold)) return FactorStatus::ok;
    // Symmetric diagonal pivoting breaks down on the tiny pivots that the scaling produces near
    // the solution; LU with partial pivoting factors the same (regularised, nonsingular) matrix
    // stably, where enlarging the regularisation would spoil the directions.
    lu_.compute(K);
    const double rcond = lu_.rcond();
    if (std::isfinite(rcond) && rcond > 1e-15) {
      use_lu_ = true;
      return FactorStatus::regularized;
    }
    for (int attempt = 1; attempt <= (reg.dynamic ? reg.max_retries : 0); ++attempt) {
      used_.grow();
      ldlt_.compute(regularized(K0, used_));
      if (ldlt_.info() == Eigen::Success && inertia_ok(reg.threshold))
        return FactorStatus::regularized;
    }
    return FactorStatus::failed;
  }

  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override {
    Vector rhs(n_ + p_ + m_);
    rhs.head(n_) = rx;
    rhs.segment(n_, p_) = ry;
    scaling_->apply(ScalingOperator::W_inverse_transpose, rz, rhs.tail(m_));
    const Vector d = use_lu_ ? Vector(lu_.solve(rhs)) : Vector(ldlt_.solve(rhs));
    dx = d.head(n_);
    dy = d.segment(n_, p_);
    dz.resize(m_);
    scaling_->apply(ScalingOperator::W_inverse, d.tail(m_), dz);
  }

  Regularization used_regularization() const override { return used_; }

 private:
  Eigen::MatrixXd regularized(const Eigen::MatrixXd& k0, const Regularization& reg) const {
    Eigen::MatrixXd k = k0;
    k.diagonal().head(n_).array() += reg.primal;
    k.diagonal().tail(p_ + m_).array() -= reg.dual;
    return k;
  }

  // n positive pivots and p + m negative ones, none tiny.
  bool inertia_ok(double threshold) const {
    const Vector& D = ldlt_.vectorD();
    if (!D.allFinite()) return false;
    Index positive = 0;
    for (Index i = 0; i < D.size(); ++i) {
      if (std::abs(D(i)) <= threshold) return false;
      if (D(i) > 0.0) ++positive;
    }
    return positive == n_;
  }

  Index n_ = 0, p_ = 0, m_ = 0;
  Eigen::MatrixXd G_, base_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  bool use_lu_ = false;  // the last factor() fell back to LU
  const ConeScaling* scaling_ = nullptr;
  Regularization used_;
};

}  // namespace

std::unique_ptr<KktBackend> make_dense_backend(const Options& /*options*/) {
  return std::make_unique<DenseBackend>();
}

}  // namespace qshape::solver
