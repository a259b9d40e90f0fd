// Symmetric eigenproblems of the PSD cone through LAPACK: divide and conquer (dsyevd) when the
// vectors are needed, tridiagonalisation plus bisection for one eigenvalue (dsyevr) when only the
// smallest is. Measured at order 130 here: 1.4 ms vs 3.8 ms, and 0.28 ms vs 0.73 ms, for Eigen's
// implicit-QR SelfAdjointEigenSolver, which accumulates Givens rotations or runs QR sweeps that
// LAPACK avoids. Both read the lower triangle only.
#pragma once

#include <Eigen/Core>

namespace qshape::solver::detail {

// A = V diag(values) V' with ascending values and orthonormal V; false when LAPACK fails or A
// has a non-finite entry (in either triangle: the check is on the whole matrix).
bool symmetric_eigen_decomposition(const Eigen::MatrixXd& a, Eigen::VectorXd& values,
                                   Eigen::MatrixXd& vectors);

// How far bisection refines lambda_min: to the absolute accuracy eps ||A|| of any backward stable
// method, or to full relative accuracy of the tridiagonal's eigenvalue (LAPACK's abstol =
// 2 safmin), which near 0 costs hundreds of bisection steps.
enum class EigenvalueAccuracy { absolute, relative };

// lambda_min(A); NaN when LAPACK fails or A has a non-finite entry.
double smallest_eigenvalue(const Eigen::MatrixXd& a, EigenvalueAccuracy accuracy);

}  // namespace qshape::solver::detail
