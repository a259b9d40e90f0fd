#pragma once
// KktBackend by the reduced Schur complement (SDPA/CSDP style). Eliminating dz = H^{-1}(G dx - rz)
// from the KKT system (kkt_backend.hpp) leaves
//     [ M + dp I   A'    ] [dx]   [ rx + G' H^{-1} rz ]
//     [ A          -dd I ] [dy] = [ ry                ],     M = G' H^{-1} G,
// which is factored as a quasi-definite matrix in its natural order: a dense Cholesky of
// M + dp I, then (with equality rows) a second Cholesky of S = A (M + dp I)^{-1} A' + dd I.
// The (z, z) block is kept exact (-H, not -(H + dd I)); the engine's iterative refinement runs
// against the unregularised system.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Cholesky>

#include "qshape/solver/kkt_backend.hpp"
#include "schur_assembler.hpp"

namespace qshape::solver::schur {

class SchurBackend final : public KktBackend {
 public:
  explicit SchurBackend(const FormulaCostModel& model = {});

  std::string_view name() const override { return "schur"; }
  void analyze(const ConicProblem& scaled_problem) override;
  // The block structure holds G's values, so it is derived again (SchurAssembler::update_values);
  // the workspaces and M's storage stay.
  void update_values(const ConicProblem& scaled_problem) override;
  FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) override;
  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override;
  // The same system with its z-rows given as qz = H^{-1} rz (the hkm_dual direction): no product
  // with H^{-1} for the right-hand side, dz = H^{-1} G dx - qz. (dx, dy) are refined against the
  // reduced system itself, so that the engine's refinement of the whole system (one more
  // product with H^{-1} a step) is seldom needed.
  bool solve_inverse_z_rows(const Vector& rx, const Vector& ry, const Vector& qz, Vector& dx,
                            Vector& dy, Vector& dz) override;
  Regularization used_regularization() const override { return used_; }
  // solve() takes dz = H^{-1} (G dx - rz) on every cone row, so G dx - H dz = rz holds by
  // construction there, up to the rounding of H H^{-1}. With a PSD block of order >=
  // kExactRowsMinOrder the refinement checks the x and y rows only: its residual's products with
  // H (two GEMMs per block, more than the solve itself) then buy nothing it can reduce. Below
  // that order they are cheap, and checking them helps the endgames of small problems (SDPLIB
  // control1 reaches optimal only so).
  Index rows_satisfied_by_construction() const override { return exact_rows_; }

  // The assembled M (lower triangle) of the last factor(), for tests and diagnostics.
  const Eigen::MatrixXd& schur_matrix() const { return m_; }
  const SchurAssembler& assembler() const;

  static constexpr Index kExactRowsMinOrder = 32;

 private:
  // One attempt at the numeric factorisation with `reg`; false on a bad or tiny pivot.
  bool factor_with(const Regularization& reg);
  // dx, dy of the reduced system for its right-hand side (r1, ry).
  void solve_reduced_x_y(const Vector& r1, const Vector& ry, Vector& dx, Vector& dy) const;
  // Iterative refinement of (dx, dy) against the unregularised reduced system, at most
  // kReducedRefinementSteps steps, until its residual is below kReducedRefinementTolerance
  // relative (a step that does not reduce it is undone).
  void refine_reduced_x_y(const Vector& r1, const Vector& ry, Vector& dx, Vector& dy) const;
  static constexpr int kReducedRefinementSteps = 3;
  static constexpr double kReducedRefinementTolerance = 1e-14;

  FormulaCostModel model_;
  const ConicProblem* problem_ = nullptr;
  std::optional<SchurAssembler> assembler_;
  Eigen::MatrixXd dense_a_;  // A (p x n), dense: p is small for this backend
  std::vector<ConeInverseScaling> inverse_;
  Eigen::MatrixXd m_;
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> m_factor_;
  Eigen::MatrixXd l_inv_at_;  // L^{-1} A' (n x p), L L' = M + dp I
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> s_factor_;
  Regularization used_;
  bool factored_ = false;
  Vector work_rows_;      // m: H^{-1} rz
  Index exact_rows_ = 0;  // rows_satisfied_by_construction()
};

}  // namespace qshape::solver::schur
