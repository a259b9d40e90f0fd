#pragma once
// The Gram matrix of the basis functionals of diagonal_sum_rows.hpp in the NT metric:
//   Gamma_pq = <B_p, V B_q V>,   V = R R' the NT scaling point of the PSD block (H(U) = V U V),
// so that the Schur complement block of rows with coordinates C is C Gamma C'.
// With V = [V_L, v; v', nu] (V_L of order L):
//   <T_k, V T_l V>   = (R(k, l) + R(k, -l)) / 2,  R the 2-D autocorrelation of V_L (by FFT),
//   <T_k, V E_cc V>  = v' T_k v = sum_j v_j v_{j+k},
//   <T_k, V F_i V>   = (T_k v)' V_L e_i,
//   <E_cc, V E_cc V> = nu^2,   <E_cc, V F_i V> = nu v_i,
//   <F_i, V F_j V>   = (nu V_L + v v')_ij / 2.
#include <Eigen/Core>

#include "structured/autocorrelation.hpp"

namespace qshape::solver::detail {

class DiagonalSumGram {
 public:
  explicit DiagonalSumGram(Index leading);
  // Gamma for the scaling point v (order L + 1); (2L + 1) x (2L + 1), symmetric.
  const Eigen::MatrixXd& compute(const Eigen::MatrixXd& v);
  const Eigen::MatrixXd& matrix() const { return gamma_; }

 private:
  Index leading_;
  Autocorrelation2d autocorrelation_;
  Eigen::MatrixXd gamma_;
  Eigen::MatrixXd shifted_v_;  // column k = T_k v
};

}  // namespace qshape::solver::detail
