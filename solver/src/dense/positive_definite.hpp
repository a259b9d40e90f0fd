// Whether a symmetric matrix is positive definite, by LAPACK's Cholesky factorisation dpotrf
// (blocked, level-3 BLAS): the PSD cone's interior tests, two to four per iteration (the
// iterate after a step, the step lengths' verified bounds). Measured here with one BLAS thread:
// 1.9 us against Eigen's LLT 8.7 us at order 34, 30 us against 49 us at order 130. The factors
// that enter the iterates stay Eigen's LLT: with dpotrf's rounding in the scaling's factors the
// endgames of SDPLIB gpp100 and hinf5 and of the weighted-Nyquist Q filter changed status, and in
// the exact step's factor alone those of hinf5 and hinf10 did.
#pragma once

#include <Eigen/Core>

namespace qshape::solver::detail {

// True when A = L L' exists numerically: every pivot of dpotrf > 0 (NaN is not). Reads the lower
// triangle only; false for a non-square A or a non-finite entry in its lower triangle.
bool is_positive_definite(const Eigen::MatrixXd& a);

}  // namespace qshape::solver::detail
