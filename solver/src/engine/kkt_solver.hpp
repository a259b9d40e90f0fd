#pragma once
// The engine's view of the KKT system (internal): factorise through a KktBackend, then solve
//     K0 (dx, dy, dz) = (rx, ry, rz),   K0 = [0 A' G'; A 0 0; G 0 -H]
// with iterative refinement against the unregularised K0 around the backend's solve. For the
// hkm_dual direction (H^{-1} formed, H not) every solve goes through the form with the z-rows
// multiplied by H^{-1} (KktBackend::solve_inverse_z_rows).
#include "qshape/solver/kkt_backend.hpp"

namespace qshape::solver::detail {

struct KktVector {
  Vector x, y, z;
};

class KktSolver {
 public:
  // `direction`: the solve's resolved PSD direction (hkm_dual: every solve with the z-rows
  // multiplied by H^{-1}).
  KktSolver(const ConicProblem& scaled_problem, KktBackend& backend, const Options& options,
            PsdDirection direction);

  FactorStatus factor(const ConeScaling& scaling);
  // Solves K0 d = r; returns the number of refinement steps taken.
  int solve(const KktVector& r, KktVector& d);
  // Solves K0 d = (r.x, r.y, H r.z), i.e. the system with z-rows H^{-1} G dx - dz = r.z, for the
  // hkm_dual direction only (std::logic_error otherwise); refined on the x and y rows, the
  // z-rows holding by construction. Throws std::invalid_argument when the backend does not offer
  // KktBackend::solve_inverse_z_rows.
  int solve_inverse_z_rows(const KktVector& r, KktVector& d);
  // Whether solves go through solve_inverse_z_rows (the hkm_dual direction).
  bool inverse_z_rows() const { return inverse_z_rows_; }
  // d.y, d.z of K0 d = r and c'd.x, refined as solve() is, without forming d.x where the
  // backend offers KktBackend::solve_without_x (d.x is left empty then); else solve() and the
  // dot product. Returns the refinement steps.
  int solve_without_x(const KktVector& r, const Vector& c, KktVector& d, double& c_dx);

  double regularization() const { return backend_.used_regularization().primal; }
  InverseFactor inverse_factor() const { return backend_.inverse_factor(); }
  PrimalRecovery primal_recovery() const { return backend_.primal_recovery(); }
  // KktBackend::x_from_exact_rows.
  bool x_from_exact_rows(const Vector& rz, const Vector& dz, Vector& dx) const {
    return backend_.x_from_exact_rows(rz, dz, dx);
  }
  double last_residual() const { return last_residual_; }  // relative, of the last solve

 private:
  // e = r - K0 d; zero on the rows the backend satisfies by construction, where H is not applied.
  void residual(const KktVector& r, const KktVector& d, KktVector& e) const;
  // The same for a solution given by (d.y, d.z) and the products of its dx.
  void residual(const KktVector& r, const KktVector& d, const PrimalProducts& products,
                KktVector& e) const;
  // The end of the leading cones that lie wholly inside the backend's exact rows
  // (rows_satisfied_by_construction()); the residual skips them.
  Index exact_cone_rows() const;
  // H dz on the cones from row exact_rows on, zero before.
  Vector h_dz_outside_exact_rows(const Vector& dz, Index exact_rows) const;

  const ConicProblem& problem_;
  KktBackend& backend_;
  const Options& options_;
  const ConeScaling* scaling_ = nullptr;
  bool inverse_z_rows_ = false;
  double last_residual_ = 0.0;
};

}  // namespace qshape::solver::detail
