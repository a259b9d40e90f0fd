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

//
// For the HKM direction H(U) = (S U V + V U S) / 2 with V = Z^{-1}, and Gamma_pq =
// trace(B_p S B_q V); with S = [S_L, s; s', sigma] and C the 2-D cross-correlation
// C(a, b) = sum_{j,q} S_L(j, q) V_L(j + a, q + b):
//   <T_k, H T_l>   = (C(k, l) + C(k, -l) + C(-k, l) + C(-k, -l)) / 4,
//   <T_k, H E_cc>  = v' T_k s,
//   <T_k, H F_i>   = ((T_k v)' S_L e_i + (T_k s)' V_L e_i) / 2,
//   <E_cc, H E_cc> = sigma nu,   <E_cc, H F_i> = (nu s_i + sigma v_i) / 2,
//   <F_i, H F_j>   = (v s' + s v' + sigma V_L + nu S_L)_ij / 4,
// which are the formulas above when S = V (trace(P_a S P_b' V) = C(a, b) for the down-shift
// P_a, P_{-a} = P_a').
class DiagonalSumGram {
 public:
  explicit DiagonalSumGram(Index leading);
  // Gamma for the scaling point v (order L + 1); (2L + 1) x (2L + 1), symmetric.
  const Eigen::MatrixXd& compute(const Eigen::MatrixXd& v);
  // Gamma of the HKM metric (S, V = Z^{-1}), both of order L + 1; symmetric.
  const Eigen::MatrixXd& compute(const Eigen::MatrixXd& s, const Eigen::MatrixXd& v);
  const Eigen::MatrixXd& matrix() const { return gamma_; }

 private:
  Index leading_;
  Autocorrelation2d autocorrelation_;
  Eigen::MatrixXd gamma_;
  Eigen::MatrixXd shifted_v_;  // column k = T_k v
  Eigen::MatrixXd shifted_s_;  // column k = T_k s (HKM)
};

}  // namespace qshape::solver::detail
