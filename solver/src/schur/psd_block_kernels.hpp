#pragma once
// The contribution of one PSD block to the reduced Schur complement,
//     M_ij += <F_i, V F_j V>   for every pair of constraints with entries in the block,
// or, with a second symmetric matrix R (the hkm_dual direction: V = Z, R = S^{-1}),
//     M_ij += <F_i, V F_j R> = <F_i, (V F_j R + R F_j V) / 2>,
// formed row by row with the formula chosen for each row (see formula_choice.hpp).
#include <vector>

#include "block_structure.hpp"

namespace qshape::solver::schur {

// Scratch space reused across rows and iterations (one per assembler; not shared by threads).
struct PsdWorkspace {
  Eigen::MatrixXd v_times_f;  // n x r: (V F_i)(:, support of F_i)
  Eigen::MatrixXd v_f_rows;   // r x n: its transpose (contiguous rows of V F_i for F2)
  Eigen::MatrixXd v_rows;     // r x n: R(support of F_i, :) (R = V for NT)
  Eigen::MatrixXd full;       // n x n: V F_i R for F1
  std::vector<int> position;  // n: index in the support, or -1
};

// Adds the block's part to the lower triangle of M (M(max(i,j), min(i,j)) for columns i, j);
// right = nullptr for R = V. V and R must be exactly symmetric.
void accumulate_psd_block(const PsdBlockPlan& block, const Eigen::MatrixXd& v,
                          const Eigen::MatrixXd* right, PsdWorkspace& workspace,
                          Eigen::MatrixXd& m);

}  // namespace qshape::solver::schur
