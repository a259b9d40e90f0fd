#pragma once
// Internal: eigenvalues of a real matrix pencil A - z B by LAPACK's QZ (dggev), the crossing test
// of hinf_norm for state-space models. Eigen's RealQZ does not converge on ~8 % of the level-set
// pencils of random stable IIR models; dggev converged on all of the tests' models.
#include <optional>

#include <Eigen/Core>

namespace qshape::filters::detail {

// Generalised eigenvalues z_k = (alpha_real_k + j alpha_imag_k) / beta_k, k < n; beta_k = 0 (or
// tiny against |alpha_k|) is an eigenvalue at infinity, e.g. for a singular B.
// Complex eigenvalues come in conjugate pairs, the one with positive imaginary part first.
struct GeneralizedEigenvalues {
  Eigen::VectorXd alpha_real, alpha_imag, beta;
};

// Eigenvalues only (no vectors) by dggev, which balances the pencil by permutations only
// (dggbal 'P': isolates eigenvalues exposed by zero patterns, e.g. the nilpotent part of FIR
// models) and scales A and B as wholes away from overflow/underflow. The diagonal scaling of
// dggevx with balanc = 'B' (or 'S') is not used: it made the QZ fail on a FIR of the tests whose
// taps decay to 1e-273, where permutation-only balancing converges. Returns nullopt when the shapes
// differ, an entry is not finite, or dggev reports info != 0 (the QZ iteration did not converge).
std::optional<GeneralizedEigenvalues> generalized_eigenvalues(Eigen::MatrixXd a, Eigen::MatrixXd b);

}  // namespace qshape::filters::detail
