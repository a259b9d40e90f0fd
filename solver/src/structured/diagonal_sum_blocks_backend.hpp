#pragma once
// BackendKind::diagonal_sum for problems with several diagonal-sum blocks
// (qshape/solver/diagonal_sum_structure.hpp, "diagonal_sum_blocks"): the Schur complement in
// O(sum_b L_b^3 + (p + |E|)^3) per factorisation instead of a generic backend's O(L^6).
//
// With G = -diag(d) on every block and H_X = blockdiag(H_b) (cone_scaling.hpp), eliminating dx
// and the blocks' dz from K0 leaves the system in w = (dy, dz_E) (E: the rows of the other cones)
//     (C Gamma C' + blockdiag(dd I, H_E + dd I)) w = C coords(H_X rx~ - rz_X) - (ry, rz_E),
// rx~ = rx ./ d, where C holds the rows in basis coordinates (diagonal_sum_blocks_rows.hpp) and
// Gamma = blockdiag(Gamma_b) the blocks' Gram matrices (diagonal_sum_gram.hpp). Then per block
//     dz_b = basis_combination((C'w)_b) - rx~_b,   dx_b = -(rz_b + H_b dz_b) ./ d_b,
// and dz_E = w_E. The system is factored by one dense Cholesky (it is positive definite when the
// rows are independent), so the cone rows cost |E|^3 / 3: this backend serves few point bounds
// beside the band bounds; the one-block backend (diagonal_sum_backend.hpp) has the low-rank
// elimination for many.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Cholesky>

#include "qshape/solver/kkt_backend.hpp"
#include "structured/diagonal_sum_blocks_rows.hpp"
#include "structured/diagonal_sum_gram.hpp"
#include "structured/psd_block_products.hpp"

namespace qshape::solver::detail {

class DiagonalSumBlocksBackend final : public KktBackend {
 public:
  std::string_view name() const override { return "diagonal_sum"; }
  // The Gram matrices' FFT buffers stay when a block keeps its order.
  void analyze(const ConicProblem& scaled_problem) override;
  FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) override;
  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override;
  Regularization used_regularization() const override { return used_; }
  // The blocks' rows: solve() sets dx there from rz + H dz.
  Index rows_satisfied_by_construction() const override { return rows_ ? rows_->psd_rows() : 0; }
  InverseFactor inverse_factor() const override { return InverseFactor::omitted; }
  PrimalRecovery primal_recovery() const override { return PrimalRecovery::from_exact_rows; }
  bool x_from_exact_rows(const Vector& rz, const Vector& dz, Vector& dx) const override;

 private:
  bool factor_with(const ConeScaling& scaling, double dd, double pivot_threshold);
  // dx_b = -(rz_b + H_b dz_b) ./ d_b for every block.
  Vector x_of_psd_rows(const Vector& rz, const Vector& dz) const;

  std::optional<DiagonalSumBlocksRows> rows_;
  std::vector<std::unique_ptr<DiagonalSumGram>> grams_;  // FFT plans: not movable
  std::vector<PsdBlockProducts> products_;
  std::vector<SparseMatrix> block_rows_;             // C_b: block b's columns of C
  std::vector<SparseMatrix> block_rows_transposed_;  // C_b'
  std::vector<Index> cone_offsets_;  // first row of each other cone among the E rows
  Eigen::MatrixXd schur_matrix_;     // factor_with's workspaces
  Eigen::MatrixXd gamma_c_;
  Eigen::LLT<Eigen::MatrixXd> schur_factor_;
  Regularization used_;
};

}  // namespace qshape::solver::detail
