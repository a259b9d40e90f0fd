#pragma once
// Shared helpers of the built-in backends (internal).
#include <limits>

#include <Eigen/Cholesky>

#include "qshape/solver/kkt_backend.hpp"

namespace qshape::solver::detail {

// Static regularisation to use for this scaling: reg.primal / reg.dual as requested, each plus
// `proportional` times the largest diagonal entry of H (a cheap bound of max |diag K|).
double largest_scaling_diagonal(const ConeScaling& scaling);

// The Regularization the engine passes to factor(), from the options.
Regularization regularization_from(const Options& options, const ConeScaling& scaling);

// Sign each pivot of the quasi-definite K_reg must have: + for the n x-rows, - for the rest.
inline bool pivot_ok(double pivot, bool positive, double threshold) {
  return positive ? pivot > threshold : pivot < -threshold;
}

// Smallest pivot d_i = L_ii^2 of a Cholesky factor (+inf for order 0); the backends that factor
// positive definite blocks compare it with Regularization::threshold.
inline double smallest_pivot(const Eigen::LLT<Eigen::MatrixXd, Eigen::Lower>& factor) {
  const Eigen::MatrixXd& l = factor.matrixLLT();
  if (l.rows() == 0) return std::numeric_limits<double>::infinity();
  return l.diagonal().array().square().minCoeff();
}

// The factorisation of the structured backends, whose reduced matrices are positive definite
// without regularisation: first factor_with(0, reg.threshold) (K0 itself, so the engine's
// refinement has nothing left to correct), then the requested regularisation dd = reg.dual and
// its dynamic growth. factor_with(dd, pivot_threshold) returns false when it fails; `used` gets
// the regularisation of the accepted attempt.
template <class FactorWith>
FactorStatus factor_exact_then_regularized(const Regularization& reg, Regularization& used,
                                           FactorWith&& factor_with) {
  if (factor_with(0.0, reg.threshold)) {
    used = reg;
    used.dual = 0.0;
    used.primal = 0.0;
    return FactorStatus::ok;
  }
  Regularization current = reg;
  for (int attempt = 0;; ++attempt) {
    if (factor_with(current.dual, current.threshold)) {
      used = current;
      return attempt == 0 ? FactorStatus::ok : FactorStatus::regularized;
    }
    if (!current.dynamic || attempt >= current.max_retries) return FactorStatus::failed;
    current.grow();
  }
}

}  // namespace qshape::solver::detail
