// Lanczos estimate of the smallest eigenvalue of a symmetric operator known only through
// products (Golub & Van Loan, sec. 10.1). The step-length test of the PSD cone needs lambda_min
// of L^{-1} dV L^{-T} to ~1e-3 relative, which 4-20 steps of O(n^2) each deliver, instead of a
// tridiagonalisation of O(n^3) (20-90x faster than dsyevr at order 514, measured here).
#pragma once

#include <functional>

#include <Eigen/Core>

namespace qshape::solver::detail {

struct LanczosEstimate {
  // Smallest Ritz value theta of the Krylov space: an upper bound on lambda_min in exact
  // arithmetic. `residual` = ||A y - theta y|| of its Ritz vector y, so some eigenvalue lies
  // within `residual` of theta; it is lambda_min unless the start vector missed that direction,
  // which callers must catch by a test of their own (a Cholesky factorisation, here).
  double value = 0.0;
  double residual = 0.0;
  int steps = 0;
  bool converged = false;  // residual <= relative_tolerance |value| within max_steps
};

// y = A x for the symmetric A (x and y of the operator's order, y preallocated).
using SymmetricProduct = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;

// Lanczos with full reorthogonalisation (two classical Gram-Schmidt passes per step, so no
// spurious copies of converged Ritz values) from a fixed start vector: deterministic results.
// Stops at residual <= relative_tolerance |theta|, at max_steps, or on an invariant subspace
// (then the estimate is exact for that subspace).
LanczosEstimate lanczos_smallest_eigenvalue(const SymmetricProduct& apply, Eigen::Index order,
                                            double relative_tolerance, int max_steps);

}  // namespace qshape::solver::detail
