#pragma once
// BackendKind::diagonal_sum: the KKT solve for problems with the structure of
// qshape/solver/diagonal_sum_structure.hpp, in O(L^3) per factorisation (L = order of the
// leading block) instead of the O(L^6) of a generic dense Schur complement.
//
// Eliminating dx and the PSD block's dz from K0 (G_X = -diag(d), H_X(U) = V U V for NT, or
// (S U V + V U S) / 2 with V = Z^{-1} for HKM, cone_scaling.hpp) leaves the
// system in w = (dy, dz_E) (E: the rows of the other cones)
//     (B~ H_X B~' + blockdiag(dd I, H_E + dd I)) w = B~ (H_X rx~ - rz_X) - (ry, rz_E),
// with B~ = [A; G_E] diag(d)^{-1}; B~ H_X B~' = C Gamma C' for the rows' basis coordinates C and
// the Gram matrix Gamma (diagonal_sum_gram.hpp). The E rows touch the border space only, so
// their block Z = H_E + dd I + A_E Gamma_bb A_E' is block diagonal plus a term of rank <= L + 1.
// It is eliminated (ConeBlockMethod) by
//   direct     a dense Cholesky of Z: about |E|^2 (2 L + |E| / 3) flops, cheapest for few rows;
//   low_rank   with D = blockdiag(H_k + dd I) = Ld Ld' (3 x 3 blocks: Cholesky; when it
//              rejects the rounded H_k, the NT factor W_k', or with dd > 0 R' from a QR of
//              [W_k; sqrt(dd) I]) and a Householder QR
//              Ld^{-1} A_E = Q [R; 0]:
//                  Z = Ld Q blockdiag(C C', I) Q' Ld',  C C' = I + R Gamma_bb R',
//              so Z^{-1} costs O(|E| L) per vector, its factorisation O(|E| L^2) (the QR) and
//              U'Z^{-1}U = G'G, G = C^{-1} R Kd', O(L^2 p): linear in the number of magnitude
//              bounds. Q is orthogonal and C C' >= I, so nothing is subtracted and
//              Gamma_bb is never factored (the Woodbury form D^{-1} - D^{-1} Y (I +
//              Y'D^{-1}Y)^{-1} Y'D^{-1} lost all accuracy once the H_k grew ill-conditioned
//              near the solution).
// Then S = M_DD + dd I - U' Z^{-1} U (U = A_E Kd') is factored by a dense Cholesky.
// Then dz_X = B~'w - rx~,  dx = -(rz_X + H_X dz_X) ./ d.
// The PSD rows are solved exactly (no regularisation); the engine refines against K0.
// Each solve costs two products H_X(U) (four GEMMs of order L + 1). The first, H_X rx~, is
// cheap for the engine's usual right sides (rx_congruence): the constant column's rx = -c has a
// few entries (a sum of rank-one terms), and the corrector's rx is the predictor's times
// 1 - sigma (the same product, rescaled). solve_without_x, the predictor's, skips the second.
#include <optional>
#include <vector>

#include <Eigen/Cholesky>

#include "dense/householder_qr.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "structured/diagonal_sum_gram.hpp"
#include "structured/diagonal_sum_rows.hpp"
#include "structured/psd_block_products.hpp"

namespace qshape::solver::detail {

class DiagonalSumBackend final : public KktBackend {
 public:
  std::string_view name() const override { return "diagonal_sum"; }
  // Again on a backend that has analysed a problem (update_values() by default): the rows'
  // coordinates carry the values and are extracted again; the Gram matrix's FFT buffers and
  // workspaces, which depend on the order of the leading block only, stay when it is unchanged.
  void analyze(const ConicProblem& scaled_problem) override;
  FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) override;
  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override;
  Regularization used_regularization() const override { return used_; }
  // The PSD block's rows: solve() sets dx there to -(rz + H dz) ./ d (G = -diag(d) on them).
  Index rows_satisfied_by_construction() const override {
    return rows_ ? rows_->column_scale.size() : 0;
  }
  // V = R R' (and HKM's S: the Gram block and every product with H_X) and the H of the other
  // cones only.
  InverseFactor inverse_factor() const override { return InverseFactor::omitted; }
  // Without dx = -(rz_X + H_X dz_X) ./ d, one congruence fewer: [A; G_E] dx = C coords(U) with
  // coords(U) = coords(H_X rx~ - rz_X) - Gamma w~ (w~ the coordinates of B~'w), and c'dx entry by
  // entry (PsdBlockProducts::entry, O(n^2) each), so c must have few entries.
  bool solve_without_x(const Vector& rx, const Vector& ry, const Vector& rz, const Vector& c,
                       PrimalProducts& products, Vector& dy, Vector& dz) override;
  // dx = -(rz_X + H_X dz_X) ./ d: the PSD rows hold all of x.
  PrimalRecovery primal_recovery() const override { return PrimalRecovery::from_exact_rows; }
  bool x_from_exact_rows(const Vector& rz, const Vector& dz, Vector& dx) const override;

  // Which elimination of the cone block Z the last factor() used (see above).
  enum class ConeBlockMethod { none, direct, low_rank };
  // The cheaper method for |E| cone rows, p equality rows and a leading block of order L.
  static ConeBlockMethod choose_cone_block_method(Index cone_rows, Index equality_rows,
                                                  Index leading);
  ConeBlockMethod cone_block_method() const { return method_; }

 private:
  // dx = -(rz_X + H_X dz_X) ./ d (one product).
  Vector x_of_psd_rows(const Eigen::MatrixXd& rz_x, const Eigen::MatrixXd& dz_x) const;
  // False when a Cholesky factorisation fails or the Schur complement's smallest pivot L_ii^2
  // is below pivot_threshold (Regularization::threshold: solves with it lose all accuracy).
  bool factor_with(const ConeScaling& scaling, double dual_regularization, double pivot_threshold);
  bool factor_direct(const ConeScaling& scaling, double dd);
  bool factor_low_rank(const ConeScaling& scaling, double dd);
  // Z^{-1} x and A_E' Z^{-1} x for cone-row vectors x, by the last factorisation.
  Eigen::VectorXd cone_block_solve(const Eigen::VectorXd& x) const;
  Eigen::VectorXd cone_rows_adjoint_solve(const Eigen::VectorXd& x) const;
  Eigen::VectorXd low_rank_coordinates(const Eigen::VectorXd& x) const;  // Q' Ld^{-1} x
  // The part of both solves before dx: dy, dz, and what dx or its products are made of.
  struct DualPart {
    Eigen::MatrixXd rz_x, dz_x;  // rz_X, dz_X = B~'w - rx~ (as matrices)
    Vector rhs_coordinates;      // coords(H_X rx~ - rz_X)
    Vector dual_coordinates;     // coords w~ of B~'w: B~'w = basis_combination(w~)
  };
  DualPart solve_dual_part(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dy,
                           Vector& dz);

  std::optional<DiagonalSumRows> rows_;
  std::optional<DiagonalSumGram> gram_;
  PsdBlockProducts products_;  // H_X of the PSD block
  ConeBlockMethod method_ = ConeBlockMethod::none;
  Eigen::LLT<Eigen::MatrixXd> z_factor_;  // cone block Z
  std::vector<Index> cone_block_offsets_;
  Eigen::LLT<Eigen::MatrixXd> schur_factor_;
  Eigen::MatrixXd kd_t_, gamma_bb_;  // Kd' and Gamma_bb of the last factorisation
  // low_rank: the inverses Ld_k^{-1} of the factors of H_k + dd I, the QR of Ld^{-1} A_E (and
  // its R), the factor C of I + R Gamma_bb R'.
  std::vector<Eigen::MatrixXd> d_inverse_factors_;
  HouseholderQr low_rank_qr_;
  Eigen::MatrixXd low_rank_r_;
  Eigen::LLT<Eigen::MatrixXd> inner_factor_;
  Regularization used_;
};

}  // namespace qshape::solver::detail
