#pragma once
// The products the PSD scalings apply to every right-hand side, for symmetric X.
#include <cstdint>

#include <Eigen/Core>

namespace qshape::solver::detail {

// B X B' (n x n, both triangles filled) for square B and symmetric X: two full GEMMs, then the
// lower triangle mirrored (exactly symmetric). Eigen's half product (a quarter fewer flops) runs
// on its own SSE2 kernel, while the full products go to the BLAS (one order-130 GEMM: Eigen
// 0.29 ms, OpenBLAS 0.12 ms here).
Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x);

enum class Triangle : std::uint8_t { lower, upper };

// B X B' for B triangular (the triangle `shape` of b is read): B X, then B (B X)' = B X B', two
// triangular products (dtrmm) of half the flops of two GEMMs; the lower triangle mirrored.
Eigen::MatrixXd triangular_congruence(const Eigen::MatrixXd& b, Triangle shape,
                                      const Eigen::MatrixXd& x);

// (A X B + B X A) / 2 for symmetric A, B, X (both triangles filled). A X is formed as a product
// with a sparse X when X has few nonzeros (the constraint matrices of max-cut, theta and
// box-QP problems: O(n nnz) instead of a GEMM), so the cost is one or two GEMMs.
Eigen::MatrixXd symmetric_two_sided_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& x,
                                            const Eigen::MatrixXd& b);

}  // namespace qshape::solver::detail
