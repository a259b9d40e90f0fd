#pragma once
// The problem structure that BackendKind::diagonal_sum exploits: one PSD matrix X of order n
// whose leading (n-1) x (n-1) block is constrained only through its diagonal sums. This is the
// reduced form of the bounded-real LMI of an FIR filter (the KYP / autocorrelation structure of
// Alkire & Vandenberghe 2002): for L = n - 1 and X = [Y, b; b', x_c],
//
//   sum_{i-j=k} Y_ij  (k = 0 .. L-1, "diagonal sums"),   x_c = X_{n-1,n-1} ("corner"),
//   b_j = X_{n-1,j}   (j = 0 .. L-1, "border").
//
// Requirements, in the engine's standard form (problem.hpp):
//   - the variables are exactly svec(X): num_variables() == svec_size(n);
//   - cones[0] is psd(n), and its rows of G are -diag(d) with d > 0 (s_X = h_X + d .* x; d = 1
//     and h_X = 0 in the natural formulation, other d after equilibration);
//   - every other cone (nonnegative or second-order) has G rows that touch border and corner
//     entries of svec(X) only (the last row of X);
//   - every equality row of A is  tau * sum_{i-j=k, i,j < L} X_ij + alpha * x_c + f'b  for one
//     diagonal k, with any of the three parts absent. In svec coordinates the diagonal part is
//     the coefficient tau on each entry (j+k, j) of diagonal k = 0 and tau / sqrt(2) on the
//     entries of diagonal k > 0, all L - k entries present.
//   c, b and h are free.
//
// Each row is then a symmetric matrix in span{T_k, E_cc, border}, and the Schur complement of
// the KKT system is the Gram matrix of these functionals in the NT metric, whose diagonal-sum
// block is a 2-D autocorrelation of the scaling point (computed by FFT).
#include <optional>
#include <string>

#include "qshape/solver/builder.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::solver {

// std::nullopt when `problem` has the structure above, else the first reason it does not
// (naming the row or cone).
std::optional<std::string> diagonal_sum_mismatch(const ConicProblem& problem);

// StructureDescription::kind() of the description below.
inline constexpr const char* kDiagonalSumKind = "diagonal_sum";

// The structure above as a builder's StructureDescription (builder.hpp): a builder that writes
// a problem of this form attaches it, and BackendKind::automatic then picks diagonal_sum
// without detecting it again (Options::known_structure).
class DiagonalSumDescription : public StructureDescription {
 public:
  std::string kind() const override { return kDiagonalSumKind; }
  // diagonal_sum_mismatch(problem).
  std::optional<std::string> mismatch(const ConicProblem& problem) const override;
};

// Several such blocks ("diagonal_sum_blocks"), which BackendKind::diagonal_sum also solves: the
// Gram matrices of a band bound's sums of squares beside the bounded-real block.
//   - the variables are exactly svec(X_0), .., svec(X_{B-1}), in this order, and cones 0 .. B-1
//     are psd(n_0), .., psd(n_{B-1}) (B >= 1, each n_b >= 2) with G rows -diag(d), d > 0;
//   - every other cone's G rows touch last-row entries (border and corner) of the blocks only;
//   - every equality row is a sum over the blocks of
//         sum_k tau_{b,k} diag_k(leading block of X_b) + alpha_b X_b(L_b, L_b) + f_b' b_b
//     with any number of complete diagonals k, each with one coefficient.
// Then the Schur complement is the sum over the blocks of the Gram matrices of their basis
// functionals, each a 2-D autocorrelation as above, coupled only through the rows.
std::optional<std::string> diagonal_sum_blocks_mismatch(const ConicProblem& problem);

inline constexpr const char* kDiagonalSumBlocksKind = "diagonal_sum_blocks";

class DiagonalSumBlocksDescription : public StructureDescription {
 public:
  std::string kind() const override { return kDiagonalSumBlocksKind; }
  // diagonal_sum_blocks_mismatch(problem).
  std::optional<std::string> mismatch(const ConicProblem& problem) const override;
};

}  // namespace qshape::solver
