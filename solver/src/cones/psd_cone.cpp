// The cone of positive semidefinite n x n matrices, in svec coordinates (see problem.hpp).
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "cones/cone.hpp"
#include "cones/symmetric_congruence.hpp"
#include "dense/cholesky_inverse.hpp"
#include "dense/lanczos.hpp"
#include "dense/positive_definite.hpp"
#include "dense/symmetric_eigen.hpp"

namespace qshape::solver::detail {
namespace {

using Matrix = Eigen::MatrixXd;

bool is_diagonal_svec(ConstVectorRef v, Index n) {
  Index k = 0;
  for (Index j = 0; j < n; ++j) {
    ++k;  // diagonal entry
    for (Index i = j + 1; i < n; ++i)
      if (v(k++) != 0.0) return false;
  }
  return true;
}

Vector diagonal_of_svec(ConstVectorRef v, Index n) {
  Vector d(n);
  Index k = 0;
  for (Index j = 0; j < n; ++j) {
    d(j) = v(k);
    k += n - j;
  }
  return d;
}

// The singular values l of P (ascending) and its right singular vectors, as the square roots of
// the eigenvalues of P'P and its eigenvectors; false when l_min^2 / l_max^2 is below the level at
// which those eigenvalues keep ~1e-8 relative accuracy.
bool singular_pairs_by_eigenproblem(const Matrix& p, Vector& l, Matrix& v) {
  const Index n = p.cols();
  Matrix gram(n, n);
  gram.noalias() = p.transpose() * p;  // a full GEMM: the BLAS beats Eigen's own rank update
  Vector e;
  if (!symmetric_eigen_decomposition(gram, e, v)) return false;  // reads the lower triangle
  const double accuracy_floor =
      1e8 * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * e(n - 1);
  if (!(e(0) > accuracy_floor)) return false;
  l = e.cwiseSqrt();
  return true;
}

// Largest alpha with I + alpha M >= 0 for symmetric M (lower triangle read): -1 / lambda_min(M),
// or infinity; 0 when the eigenvalue cannot be computed (a non-finite direction). Absolute
// accuracy suffices: an error eps ||M|| matters only when alpha is huge, and steps are capped.
double step_to_boundary(const Matrix& m) {
  const double smallest = smallest_eigenvalue(m, EigenvalueAccuracy::absolute);
  if (std::isnan(smallest)) return 0.0;
  return smallest < 0.0 ? -1.0 / smallest : std::numeric_limits<double>::infinity();
}

// max_step_lower_bound: the Lanczos tolerance (the step falls short by about this, relative),
// its cap on the steps (past ~n/8 products a tridiagonalisation costs less) and the order from
// which it pays. Measured here on the engine's own step matrices, 4-10 steps are typical; with
// the Cholesky test they cost 0.6 of dsyevr at order 34, a quarter at 130 and a fifth at 514
// (where the test is most of it), and a non-diagonal point saves its two triangular solves.
// Since the test is dpotrf (4.5x cheaper than Eigen's LLT at order 34), they pay from order 24
// on: an n_k = 32 solve (order 34) 4.78-4.84 -> 4.65-4.69 ms side by side.
constexpr double kStepLanczosTolerance = 1e-3;
constexpr Index kStepLanczosMinOrder = 24;
int step_lanczos_cap(Index n) {
  return static_cast<int>(std::max<Index>(12, n / 8));
}

// A verified step from the Lanczos estimate (theta, r) of lambda_min(M), with I + alpha M
// congruent to the cone point at alpha: beta = 1 / (r - theta) would be the boundary step if
// lambda_min were theta - r, at or below which the estimate puts it; `interior_at(beta)` (a
// Cholesky factorisation) confirms it, since {alpha : I + alpha M >= 0} is an interval from 0.
// Nothing when Lanczos did not converge, saw no negative eigenvalue (the step may be +inf) or
// the test fails (it missed the extreme direction): the caller computes the exact step.
template <class InteriorTest>
std::optional<double> verified_step(const LanczosEstimate& estimate, InteriorTest interior_at) {
  if (!estimate.converged) return std::nullopt;
  const double lower = estimate.value - estimate.residual;
  if (!(lower < 0.0)) return std::nullopt;
  const double beta = -1.0 / lower;
  if (!std::isfinite(beta) || !interior_at(beta)) return std::nullopt;
  return beta;
}

// B B' for square B, both triangles filled (the lower one mirrored: exactly symmetric). A full
// GEMM, which the BLAS runs faster than Eigen's own rank update with half the flops.
Matrix gram_of_columns(const Matrix& b) {
  Matrix out(b.rows(), b.rows());
  out.noalias() = b * b.transpose();
  return out.selfadjointView<Eigen::Lower>();
}

class PsdCone final : public Cone {
 public:
  PsdCone(Index order, PsdDirection direction) : n_(order), direction_(direction) {}
  ConeKind kind() const override { return ConeKind::psd; }
  Index size() const override { return svec_size(n_); }
  Index degree() const override { return n_; }

  void unit_element(VectorRef e) const override { e = svec(Matrix::Identity(n_, n_)); }

  // Relative accuracy: the initial point's shift and the cone checks decide on the sign of a
  // lambda_min that can be 0 to within eps ||V||.
  double margin(ConstVectorRef v) const override {
    return smallest_eigenvalue(smat(v, n_), EigenvalueAccuracy::relative);
  }

  bool in_interior(ConstVectorRef v) const override {
    const Matrix m = smat(v, n_);
    return m.allFinite() && is_positive_definite(m);
  }

  // NT scaling: S = Ls Ls', Z = Lz Lz', and the singular values l (right vectors V) of
  // P = Lz'Ls; then
  //   R = Ls V diag(l)^{-1/2},  R^{-1} = diag(l)^{-1/2} U' Lz'  (U the left vectors),
  // so that R'ZR = R^{-1} S R^{-T} = diag(l) and lambda = svec(diag(l)) (CVXOPT, sec. 4.3).
  // l^2 and V come from the symmetric eigenproblem of P'P = Ls' Z Ls (as in SDPT3), about four
  // times cheaper than an SVD of P. Its eigenvalues carry absolute errors ~ n eps l_max^2, so
  // when l is too spread for them to be accurate to ~1e-8 relative, the SVD of P is used.
  // R^{-1} is formed only when asked for (InverseFactor::formed).
  bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                      VectorRef lambda_s, VectorRef lambda_z,
                      InverseFactor inverse) const override {
    if (direction_ == PsdDirection::hkm) return update_hkm_scaling(s, z, block, lambda_s, lambda_z);
    if (direction_ == PsdDirection::hkm_dual)
      return update_hkm_dual_scaling(s, z, block, lambda_s, lambda_z);
    // Eigen's LLT, not dpotrf (dense/positive_definite.hpp), for the factors that enter the
    // iterates (these, kept for the step lengths, too): the endgames of SDPLIB gpp100, hinf5 and
    // hinf10 and of the weighted-Nyquist Q filter turned out sensitive to their rounding.
    Eigen::LLT<Matrix> chol_s(smat(s, n_));
    Eigen::LLT<Matrix> chol_z(smat(z, n_));
    if (chol_s.info() != Eigen::Success || chol_z.info() != Eigen::Success) return false;
    Matrix ls = chol_s.matrixL();
    Matrix lz = chol_z.matrixL();
    Matrix product(n_, n_);
    product.noalias() = lz.transpose().triangularView<Eigen::Upper>() * ls;
    Vector l;
    Matrix u, v;  // U from the SVD, or formed below for R^{-1}
    if (!singular_pairs_by_eigenproblem(product, l, v)) {
      Eigen::BDCSVD<Matrix> svd(product, Eigen::ComputeFullU | Eigen::ComputeFullV);
      l = svd.singularValues();
      u = svd.matrixU();
      v = svd.matrixV();
    }
    if (!(l.minCoeff() > 0.0) || !l.allFinite()) return false;
    const Vector l_inv_sqrt = l.cwiseSqrt().cwiseInverse();
    PsdScaling w;
    w.R.noalias() = ls.triangularView<Eigen::Lower>() * v;
    w.R *= l_inv_sqrt.asDiagonal();
    if (inverse == InverseFactor::formed) {
      if (u.size() == 0) {
        u.noalias() = product * v;  // P V = U diag(l); accurate while l is not too spread
        u *= l.cwiseInverse().asDiagonal();
      }
      // R^{-1} from U and Lz' (products only): inverting Ls instead would cost the accuracy of
      // its condition number once S is nearly singular. (diag(l)^{-1} R'Z is the same matrix
      // in exact arithmetic and a GEMM-half cheaper, but rounds differently enough to tip
      // SDPLIB hinf5's end-of-solve polish.)
      w.R_inv.noalias() = u.transpose() * lz.transpose().triangularView<Eigen::Upper>();
      w.R_inv = l_inv_sqrt.asDiagonal() * w.R_inv;
    }
    w.V = gram_of_columns(w.R);  // R R'; V_inv stays empty (inverse_gram_of_scaling)
    w.Ls = std::move(ls);
    w.Lz = std::move(lz);
    lambda_s = svec(Matrix(l.asDiagonal()));
    if (lambda_z.size() > 0) lambda_z = lambda_s;
    block = std::move(w);
    return true;
  }

  // HKM: with Z = Lz Lz', R = Lz^{-T} makes W z = svec(R'ZR) = e and W^{-T} s = svec(Lz' S Lz);
  // H(U) = (S U V + V U S) / 2 with V = R R' = Z^{-1} (cone_scaling.hpp). Two Cholesky
  // factorisations and a triangular inverse: no eigenproblem. S's factor is the interior test
  // and is kept for the step lengths.
  bool update_hkm_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                          VectorRef lambda_s, VectorRef lambda_z) const {
    Matrix S = smat(s, n_);
    Eigen::LLT<Matrix> chol_s(S);
    Eigen::LLT<Matrix> chol_z(smat(z, n_));
    if (chol_s.info() != Eigen::Success || chol_z.info() != Eigen::Success) return false;
    PsdScaling w;
    w.direction = PsdDirection::hkm;
    w.Lz = chol_z.matrixL();
    Matrix lz_inv = Matrix::Identity(n_, n_);
    w.Lz.triangularView<Eigen::Lower>().solveInPlace(lz_inv);
    if (!lz_inv.allFinite()) return false;
    w.R = lz_inv.transpose();
    w.R_inv = w.Lz.transpose();
    w.V.noalias() = lz_inv.transpose() * lz_inv;  // Z^{-1}
    w.V = w.V.selfadjointView<Eigen::Lower>();
    if (lambda_s.size() > 0) {
      // Lz' S Lz by two triangular products, made exactly symmetric.
      const Matrix s_lz = S * w.Lz.triangularView<Eigen::Lower>();
      const Matrix scaled = w.Lz.transpose().triangularView<Eigen::Upper>() * s_lz;
      lambda_s = svec(Matrix(0.5 * (scaled + scaled.transpose())));
    }
    if (lambda_z.size() > 0) lambda_z = svec(Matrix::Identity(n_, n_));
    w.Ls = chol_s.matrixL();
    w.S = std::move(S);
    block = std::move(w);
    return true;
  }

  // hkm_dual: with S = Ls Ls', R = Ls makes W^{-T} s = svec(R^{-1} S R^{-T}) = e and
  // W z = svec(Ls' Z Ls); H^{-1}(U) = (Z U V_inv + V_inv U Z) / 2 with V_inv = R^{-T} R^{-1} =
  // S^{-1} (cone_scaling.hpp). Two Cholesky factorisations (both interior tests, kept for the
  // step lengths), Ls^{-1} and S^{-1}, and W z by two triangular products when asked for: no
  // eigenproblem.
  bool update_hkm_dual_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                               VectorRef lambda_s, VectorRef lambda_z) const {
    Matrix Z = smat(z, n_);
    Eigen::LLT<Matrix> chol_s(smat(s, n_));
    Eigen::LLT<Matrix> chol_z(Z);
    if (chol_s.info() != Eigen::Success || chol_z.info() != Eigen::Success) return false;
    PsdScaling w;
    w.direction = PsdDirection::hkm_dual;
    w.Ls = chol_s.matrixL();
    if (!cholesky_inverse(w.Ls, w.R_inv, w.V_inv)) return false;  // Ls^{-1}, S^{-1}
    w.R = w.Ls;
    if (lambda_z.size() > 0) {
      const Matrix z_ls = Z * w.Ls.triangularView<Eigen::Lower>();
      const Matrix scaled = w.Ls.transpose().triangularView<Eigen::Upper>() * z_ls;
      lambda_z = svec(Matrix(0.5 * (scaled + scaled.transpose())));
    }
    if (lambda_s.size() > 0) lambda_s = svec(Matrix::Identity(n_, n_));
    w.Lz = chol_z.matrixL();
    w.Z = std::move(Z);
    block = std::move(w);
    return true;
  }

  void jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const override {
    // lambda o lambda, once per iteration: the NT lambda is diagonal, so no matrix product.
    if (is_diagonal_svec(u, n_) && is_diagonal_svec(v, n_)) {
      const Vector d = diagonal_of_svec(u, n_).cwiseProduct(diagonal_of_svec(v, n_));
      out.setZero();
      Index k = 0;
      for (Index j = 0; j < n_; ++j) {
        out(k) = d(j);
        k += n_ - j;
      }
      return;
    }
    // One factor diagonal (lambda_z = e for HKM, lambda_s = e for hkm_dual): (U D + D U)_ij / 2 =
    // U_ij (d_i + d_j) / 2.
    const bool u_diagonal = is_diagonal_svec(u, n_);
    if (u_diagonal || is_diagonal_svec(v, n_)) {
      const Vector d = diagonal_of_svec(u_diagonal ? u : v, n_);
      Matrix other = smat(u_diagonal ? v : u, n_);
      for (Index j = 0; j < n_; ++j)
        for (Index i = 0; i < n_; ++i) other(i, j) *= 0.5 * (d(i) + d(j));
      out = svec(other);
      return;
    }
    const Matrix U = smat(u, n_);
    const Matrix V = smat(v, n_);
    const Matrix UV = U * V;
    out = svec(0.5 * (UV + UV.transpose()));
  }

  // Solves (L X + X L) / 2 = V. In the eigenbasis L = Q diag(d) Q' this is
  // X = Q [2 (Q'VQ)_ij / (d_i + d_j)] Q'; the NT lambda is diagonal, so Q = I there.
  void jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const override {
    Matrix V = smat(v, n_);
    if (is_diagonal_svec(lambda, n_)) {
      const Vector d = diagonal_of_svec(lambda, n_);
      for (Index j = 0; j < n_; ++j)
        for (Index i = 0; i < n_; ++i) V(i, j) *= 2.0 / (d(i) + d(j));
      out = svec(V);
      return;
    }
    Eigen::SelfAdjointEigenSolver<Matrix> eig(smat(lambda, n_));
    const Matrix& Q = eig.eigenvectors();
    const Vector& d = eig.eigenvalues();
    Matrix T = Q.transpose() * V * Q;
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i) T(i, j) *= 2.0 / (d(i) + d(j));
    out = svec(Q * T * Q.transpose());
  }

  // With V = L L' (Cholesky), V + alpha dV >= 0 <=> I + alpha L^{-1} dV L^{-T} >= 0, so
  // alpha* = -1 / lambda_min(L^{-1} dV L^{-T}) when that eigenvalue is negative.
  // A diagonal V needs no factorisation: L = diag(v)^{1/2}.
  double max_step(ConstVectorRef v, ConstVectorRef dv) const override {
    return exact_step(v, dv, nullptr);
  }

  double max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv) const override {
    return step_lower_bound(v, dv, nullptr);
  }

  // With the factor of v that update_scaling kept (PsdScaling::Ls or Lz): the same Eigen LLT of
  // the same matrix, so the same step, without factoring again.
  double max_step_lower_bound_at(ConstVectorRef v, ConstVectorRef dv,
                                 const ConeScaling::Block& block, ScalingSide side) const override {
    return step_lower_bound(v, dv, kept_factor(block, side, v));
  }

  // hkm_dual (lambda_s = e, W = Ls' with S = Ls Ls'): W^{-1}(U) = Ls^{-T} U Ls^{-1} takes
  // lambda_z = Ls' Z Ls to Z, e to S^{-1}, and (W^{-T} ds) o (W dz) = sym(Ls^{-1} dS dZ Ls) to
  // sym(S^{-1} dS dZ), so
  //   out = svec(-Z - (S^{-1} dS dZ + dZ dS S^{-1}) / 2 + sigma_mu S^{-1}),
  // CSDP's corrector: two products (one when dS is sparse) instead of the default's eight
  // triangular ones and a GEMM.
  void inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                             ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                             const ConeScaling::Block& block, VectorRef out) const override {
    const auto* w = std::get_if<PsdScaling>(&block);
    if (direction_ != PsdDirection::hkm_dual || w == nullptr ||
        w->direction != PsdDirection::hkm_dual) {
      Cone::inverse_combined_term(ds_a, dz_a, sigma_mu, lambda_s, lambda_z, block, out);
      return;
    }
    Matrix term = symmetric_two_sided_product(w->V_inv, smat(ds_a, n_), smat(dz_a, n_));
    term = sigma_mu * w->V_inv - w->Z - term;
    out = svec(term);
  }

  // HKM (lambda_z = e, W(U) = Lz^{-1} U Lz^{-T} with Z = Lz Lz'): W'(U) = Lz^{-T} U Lz^{-1} takes
  // lambda_s = Lz' S Lz to S, e to Z^{-1} = V, and (W^{-T} ds) o (W dz) = sym(Lz' dS dZ Lz^{-T})
  // to sym(dS dZ V), so
  //   out = svec(-S - (V dZ dS + dS dZ V) / 2 + sigma_mu V):
  // two GEMMs instead of the default's scaled vectors (four triangular products, a GEMM and the
  // congruence W').
  void combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                     ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                     const ConeScaling::Block& block, VectorRef out) const override {
    const auto* w = std::get_if<PsdScaling>(&block);
    if (direction_ != PsdDirection::hkm || w == nullptr || w->direction != PsdDirection::hkm) {
      Cone::combined_term(ds_a, dz_a, sigma_mu, lambda_s, lambda_z, block, out);
      return;
    }
    Matrix term = symmetric_two_sided_product(w->V, smat(dz_a, n_), smat(ds_a, n_));
    term = sigma_mu * w->V - w->S - term;
    out = svec(term);
  }

 private:
  // The Cholesky factor of smat(v) kept in a PSD scaling block, or nullptr when there is none of
  // this order or its first column does not reproduce v's (a stale factor, checked in O(n)).
  const Matrix* kept_factor(const ConeScaling::Block& block, ScalingSide side,
                            ConstVectorRef v) const {
    const auto* w = std::get_if<PsdScaling>(&block);
    if (w == nullptr) return nullptr;
    const Matrix& l = side == ScalingSide::s ? w->Ls : w->Lz;
    if (l.rows() != n_ || l.cols() != n_ || n_ == 0) return nullptr;
    // svec's first n entries are column 0 of V: V_00, then sqrt2 V_i0.
    const double pivot = l(0, 0);
    for (Index i = 0; i < n_; ++i) {
      const double entry = i == 0 ? v(0) : v(i) / M_SQRT2;
      const double tolerance =
          8.0 * std::numeric_limits<double>::epsilon() * (std::abs(entry) + std::abs(v(0)));
      if (!(std::abs(l(i, 0) * pivot - entry) <= tolerance)) return nullptr;
    }
    return &l;
  }

  // max_step with V = L L' for the given factor (nullptr: factor smat(v) here).
  double exact_step(ConstVectorRef v, ConstVectorRef dv, const Matrix* factor) const {
    if (is_diagonal_svec(v, n_)) {
      const Vector d = diagonal_of_svec(v, n_);
      if (!(d.minCoeff() > 0.0)) return 0.0;
      return step_to_boundary(diagonal_congruence(d, smat(dv, n_)));
    }
    if (factor != nullptr) return step_with_factor(*factor, smat(dv, n_));
    const Eigen::LLT<Matrix> chol(smat(v, n_));
    if (chol.info() != Eigen::Success) return 0.0;
    return step_with_factor(chol.matrixL(), smat(dv, n_));
  }

  // max_step's congruence by products only: M q = D^{-1/2} dV D^{-1/2} q for a diagonal V,
  // L^{-1} dV L^{-T} q otherwise; the test factors V + beta dV itself.
  double step_lower_bound(ConstVectorRef v, ConstVectorRef dv, const Matrix* factor) const {
    if (n_ < kStepLanczosMinOrder) return exact_step(v, dv, factor);
    const int cap = step_lanczos_cap(n_);
    const Matrix dV = smat(dv, n_);
    if (!dV.allFinite()) return 0.0;
    if (is_diagonal_svec(v, n_)) {
      const Vector d = diagonal_of_svec(v, n_);
      if (!(d.minCoeff() > 0.0)) return 0.0;
      const Matrix M = diagonal_congruence(d, dV);
      const LanczosEstimate estimate = lanczos_smallest_eigenvalue(
          [&](const Vector& x, Vector& y) { y.noalias() = M.selfadjointView<Eigen::Lower>() * x; },
          n_, kStepLanczosTolerance, cap);
      const auto beta = verified_step(estimate, [&](double alpha) {
        Matrix at = alpha * M;
        at.diagonal().array() += 1.0;
        return is_positive_definite(at);
      });
      return beta ? *beta : step_to_boundary(M);
    }
    const Matrix V = smat(v, n_);
    Matrix own_factor;
    if (factor == nullptr) {
      const Eigen::LLT<Matrix> chol(V);
      if (chol.info() != Eigen::Success) return 0.0;
      own_factor = chol.matrixL();
      factor = &own_factor;
    }
    const Matrix& L = *factor;
    const LanczosEstimate estimate = lanczos_smallest_eigenvalue(
        [&](const Vector& x, Vector& y) {
          const Vector t = L.transpose().triangularView<Eigen::Upper>().solve(x);
          const Vector u = dV.selfadjointView<Eigen::Lower>() * t;
          y = L.triangularView<Eigen::Lower>().solve(u);
        },
        n_, kStepLanczosTolerance, cap);
    const auto beta =
        verified_step(estimate, [&](double alpha) { return is_positive_definite(V + alpha * dV); });
    return beta ? *beta : step_with_factor(L, dV);
  }

  // D^{-1/2} dV D^{-1/2} for V = diag(d): the matrix of the step test at a diagonal point.
  static Matrix diagonal_congruence(const Vector& d, const Matrix& dV) {
    const Vector d_inv_sqrt = d.cwiseSqrt().cwiseInverse();
    return d_inv_sqrt.asDiagonal() * dV * d_inv_sqrt.asDiagonal();
  }

  // The exact step for V = L L': -1 / lambda_min(L^{-1} dV L^{-T}) (see max_step).
  static double step_with_factor(const Matrix& L, const Matrix& dV) {
    const auto lower = L.triangularView<Eigen::Lower>();
    const Matrix X = lower.solve(dV);                     // L^{-1} dV
    const Matrix M = lower.solve(Matrix(X.transpose()));  // L^{-1} dV L^{-T}
    return step_to_boundary(0.5 * (M + M.transpose()));
  }

  Index n_;
  PsdDirection direction_;
};

// R^{-1}, which an update for InverseFactor::omitted leaves empty: applying an inverse operator
// then is a backend that misstated KktBackend::inverse_factor().
const Matrix& inverse_factor(const PsdScaling& w) {
  if (w.R_inv.size() == 0 && w.R.size() > 0)
    throw std::logic_error("PSD scaling: R^{-1} was not formed (InverseFactor::omitted)");
  return w.R_inv;
}

// The matrix B of the congruence X -> B X B' that each operator is (see cone_scaling.hpp).
Matrix congruence_of(const PsdScaling& w, ScalingOperator op) {
  switch (op) {
    case ScalingOperator::W:
      return w.R.transpose();
    case ScalingOperator::W_inverse:
      return inverse_factor(w).transpose();
    case ScalingOperator::W_transpose:
      return w.R;
    case ScalingOperator::W_inverse_transpose:
      return inverse_factor(w);
    case ScalingOperator::H:
      return w.V.size() > 0 ? w.V : Matrix(w.R * w.R.transpose());
    case ScalingOperator::H_inverse:
      return inverse_gram_of_scaling(w);
  }
  return w.R;
}

}  // namespace

namespace {

// HKM's H^{-1} and hkm_dual's H would be Lyapunov solves, which no backend for those directions
// applies.
void require_formed(const PsdScaling& w, ScalingOperator op) {
  if (w.direction == PsdDirection::hkm && op == ScalingOperator::H_inverse)
    throw std::logic_error("PSD scaling: H^{-1} is not formed for the HKM direction");
  if (w.direction == PsdDirection::hkm_dual && op == ScalingOperator::H)
    throw std::logic_error("PSD scaling: H is not formed for the hkm_dual direction");
}

}  // namespace

Eigen::MatrixXd inverse_gram_of_scaling(const PsdScaling& w) {
  if (w.direction == PsdDirection::hkm)
    throw std::logic_error("PSD scaling: V^{-1} is not formed for the HKM direction");
  return w.V_inv.size() > 0 ? w.V_inv : gram_of_columns(Matrix(inverse_factor(w).transpose()));
}

std::unique_ptr<Cone> make_psd_cone(Index order, PsdDirection direction) {
  return std::make_unique<PsdCone>(order, direction);
}

void apply_scaling(const PsdScaling& w, ScalingOperator op, ConstVectorRef in, VectorRef out) {
  const Index n = w.R.rows();
  require_formed(w, op);
  // HKM's H(U) = sym(S U V).
  if (w.direction == PsdDirection::hkm && op == ScalingOperator::H) {
    Matrix left_u(n, n);
    left_u.noalias() = w.S * smat(in, n);
    Matrix h(n, n);
    h.noalias() = left_u * w.V;
    out = svec(Matrix(0.5 * (h + h.transpose())));
    return;
  }
  if (w.direction == PsdDirection::hkm_dual) {
    // H^{-1}(U) = sym(Z U V_inv); the W maps are congruences with the triangular R = Ls, R^{-1}.
    if (op == ScalingOperator::H_inverse) {
      out = svec(symmetric_two_sided_product(w.Z, smat(in, n), w.V_inv));
      return;
    }
    const bool inverse =
        op == ScalingOperator::W_inverse || op == ScalingOperator::W_inverse_transpose;
    const bool transposed = op == ScalingOperator::W || op == ScalingOperator::W_inverse;
    const Matrix& r = inverse ? inverse_factor(w) : w.R;  // lower triangular
    out = transposed
              ? svec(triangular_congruence(Matrix(r.transpose()), Triangle::upper, smat(in, n)))
              : svec(triangular_congruence(r, Triangle::lower, smat(in, n)));
    return;
  }
  const Matrix b = congruence_of(w, op);
  out = svec(Matrix(b * smat(in, n) * b.transpose()));
}

// Entry ((i,j), (k,l)) of X -> (A X B' + B X A') / 2 in svec coordinates (i >= j, k >= l):
//   sc_ij sc_kl (A_ik B_jl + A_il B_jk + B_ik A_jl + B_il A_jk) / 4,  sc = sqrt(2) off the
// diagonal, 1 on it; a congruence X -> B X B' is A = B. HKM's H is A = S, B = V (symmetric),
// hkm_dual's H^{-1} A = Z, B = V_inv.
Eigen::MatrixXd dense_scaling(const PsdScaling& w, ScalingOperator op) {
  require_formed(w, op);
  const bool hkm_dual_h_inv =
      w.direction == PsdDirection::hkm_dual && op == ScalingOperator::H_inverse;
  const bool two_sided = (w.direction == PsdDirection::hkm && op == ScalingOperator::H) ||
                         hkm_dual_h_inv;  // both X -> (A X B + B X A) / 2
  const Matrix B = hkm_dual_h_inv ? w.V_inv : two_sided ? w.V : congruence_of(w, op);
  const Matrix& A = hkm_dual_h_inv ? w.Z : two_sided ? w.S : B;
  const Index n = B.rows();
  const Index size = svec_size(n);
  std::vector<Index> row_of(size), col_of(size);
  Index k = 0;
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i) {
      row_of[k] = i;
      col_of[k] = j;
      ++k;
    }
  Matrix out(size, size);
  for (Index q = 0; q < size; ++q) {
    const Index kk = row_of[q], ll = col_of[q];
    const double sq = kk == ll ? 1.0 : M_SQRT2;
    for (Index p = 0; p < size; ++p) {
      const Index i = row_of[p], j = col_of[p];
      const double sp = i == j ? 1.0 : M_SQRT2;
      out(p, q) = two_sided ? 0.25 * sp * sq *
                                  (A(i, kk) * B(j, ll) + A(i, ll) * B(j, kk) + B(i, kk) * A(j, ll) +
                                   B(i, ll) * A(j, kk))
                            : 0.5 * sp * sq * (B(i, kk) * B(j, ll) + B(i, ll) * B(j, kk));
    }
  }
  return out;
}

}  // namespace qshape::solver::detail
