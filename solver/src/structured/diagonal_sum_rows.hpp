#pragma once
// The rows of a diagonal-sum structured problem (qshape/solver/diagonal_sum_structure.hpp) in the
// coordinates of their functionals of X.
//
// Every row is a linear functional of X (after dividing the columns by the PSD block's diagonal
// d, so that it acts on svec(X) = svec(s_X - h_X) rather than on x), and lies in the span of the
// 2L + 1 symmetric "basis matrices"
//   T_k    (k = 0 .. L-1)  <T_k, X> = sum_{i-j=k, i,j<L} X_ij   (T_0 = leading identity,
//                                                                T_k = (S_k + S_k')/2),
//   E_cc                    <E_cc, X> = X_{L,L},
//   F_j    (j = 0 .. L-1)   <F_j, X> = X_{L,j}             (F_j = (e_L e_j' + e_j e_L')/2),
// stored in that order: coordinate k for T_k, L for E_cc, L + 1 + j for F_j.
#include <optional>
#include <string>
#include <vector>

#include "qshape/solver/problem.hpp"

namespace qshape::solver::detail {

struct DiagonalSumRows {
  Index order = 0;      // n = L + 1
  Index leading = 0;    // L
  Vector column_scale;  // d: the G rows of the PSD cone are -diag(d)
  // p x (2L + 1): equality rows of A in basis coordinates.
  SparseMatrix equality;
  // |E| x (L + 1): the G rows of the other cones, in the coordinates [E_cc, F_0 .. F_{L-1}].
  Eigen::MatrixXd cone_rows;
  std::vector<ConeSpec> other_cones;  // cones 1 .. q-1, in order

  Index basis_size() const { return 2 * leading + 1; }
  Index corner() const { return leading; }  // first coordinate of [E_cc, F] (the border space)
};

// The coordinates of `problem`'s rows, or the reason why it lacks the structure.
struct DiagonalSumAnalysis {
  std::optional<DiagonalSumRows> rows;
  std::string mismatch;  // empty when rows is set
};
DiagonalSumAnalysis analyze_diagonal_sum_rows(const ConicProblem& problem);

// <basis_r, X> for all basis matrices: the diagonal sums of the leading block, X_LL and the
// border of X (n x n, symmetric).
Vector basis_coordinates(const Eigen::MatrixXd& x);
// sum_r coefficients_r basis_r, the symmetric n x n matrix with those coordinates' dual action.
Eigen::MatrixXd basis_combination(const Eigen::Ref<const Vector>& coefficients, Index leading);

}  // namespace qshape::solver::detail
