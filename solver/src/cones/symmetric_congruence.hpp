#pragma once
// B X B' for symmetric X: the product the PSD scalings apply to every right-hand side.
#include <Eigen/Core>

namespace qshape::solver::detail {

// B X B' (n x n, both triangles filled) for square B and symmetric X. The second product fills
// only the lower triangle (the result is symmetric), a quarter fewer flops than two full GEMMs.
Eigen::MatrixXd symmetric_congruence(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x);

}  // namespace qshape::solver::detail
