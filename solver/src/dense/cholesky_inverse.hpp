// The inverse of A = L L' from its Cholesky factor, by LAPACK's dtrtri (L^{-1}) and dlauum
// (L^{-T} L^{-1}): n^3/3 flops each, where a triangular solve against the identity and a product
// of the two triangles take n^3 each. The hkm_dual scaling needs both matrices every iteration.
#pragma once

#include <Eigen/Core>

namespace qshape::solver::detail {

// l_inv = L^{-1} (lower triangular, zero above) and a_inv = L^{-T} L^{-1} (both triangles) for a
// lower triangular L; false when L has a zero diagonal entry or a result is not finite.
bool cholesky_inverse(const Eigen::MatrixXd& l, Eigen::MatrixXd& l_inv, Eigen::MatrixXd& a_inv);

}  // namespace qshape::solver::detail
