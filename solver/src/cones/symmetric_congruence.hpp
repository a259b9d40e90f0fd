#pragma once
// B X B' for symmetric X: the product the PSD scalings apply to every right-hand side.
#include <Eigen/Core>

namespace qshape::solver::detail {

// B X B' (n x n, both triangles filled) for square B and symmetric X: two full GEMMs, then the
// lower triangle mirrored (exactly symmetric). Eigen's half product (a quarter fewer flops) runs
// on its own SSE2 kernel, while the full products go to the BLAS (one order-130 GEMM: Eigen
// 0.29 ms, OpenBLAS 0.12 ms here).
Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x);

}  // namespace qshape::solver::detail
