#pragma once
// The engine's view of the KKT system (internal): factorise through a KktBackend, then solve
//     K0 (dx, dy, dz) = (rx, ry, rz),   K0 = [0 A' G'; A 0 0; G 0 -H]
// with iterative refinement against the unregularised K0 around the backend's solve.
#include "qshape/solver/kkt_backend.hpp"

namespace qshape::solver::detail {

struct KktVector {
  Vector x, y, z;
};

class KktSolver {
 public:
  KktSolver(const ConicProblem& scaled_problem, KktBackend& backend, const Options& options);

  FactorStatus factor(const ConeScaling& scaling);
  // Solves K0 d = r; returns the number of refinement steps taken.
  int solve(const KktVector& r, KktVector& d);

  double regularization() const { return backend_.used_regularization().primal; }
  double last_residual() const { return last_residual_; }  // relative, of the last solve

 private:
  // e = r - K0 d; zero on the rows the backend satisfies by construction, where H is not applied.
  void residual(const KktVector& r, const KktVector& d, KktVector& e) const;

  const ConicProblem& problem_;
  KktBackend& backend_;
  const Options& options_;
  const ConeScaling* scaling_ = nullptr;
  double last_residual_ = 0.0;
};

}  // namespace qshape::solver::detail
