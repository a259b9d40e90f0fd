#pragma once
// The rows of a problem with several diagonal-sum blocks (qshape/solver/diagonal_sum_structure.hpp,
// "diagonal_sum_blocks") in the coordinates of their functionals of the blocks.
//
// Each block X_b of order n_b = L_b + 1 has the basis of diagonal_sum_rows.hpp, 2 L_b + 1
// coordinates (T_0 .. T_{L_b - 1}, E_cc, F_0 .. F_{L_b - 1}), and the blocks' bases are
// concatenated in block order. A row's functional is then a sum over the blocks of combinations
// of these basis matrices; unlike the one-block form, a row may hold several diagonals of a
// block (the d-weighted sums of a band bound's second Gram matrix hold three).
#include <optional>
#include <string>
#include <vector>

#include "qshape/solver/problem.hpp"

namespace qshape::solver::detail {

struct DiagonalSumBlock {
  Index order = 0;            // n_b = L_b + 1
  Index variable_offset = 0;  // first entry of svec(X_b) in x (and its first PSD row of G)
  Index basis_offset = 0;     // first coordinate of the block's basis

  Index leading() const { return order - 1; }
  Index svec_length() const { return svec_size(order); }
  Index basis_size() const { return 2 * leading() + 1; }
};

struct DiagonalSumBlocksRows {
  std::vector<DiagonalSumBlock> blocks;  // cones 0 .. B-1, in order
  Vector column_scale;                   // d: the G rows of the PSD cones are -diag(d)
  // (p + |E|) x basis_size(): the equality rows of A, then the G rows of the other cones (which
  // touch the blocks' last rows only), in basis coordinates.
  SparseMatrix rows;
  Index equality_rows = 0;
  std::vector<ConeSpec> other_cones;  // cones B .. q-1, in order
  Index basis_size = 0;

  Index psd_rows() const { return column_scale.size(); }
  Index cone_rows() const { return rows.rows() - equality_rows; }
};

struct DiagonalSumBlocksAnalysis {
  std::optional<DiagonalSumBlocksRows> rows;
  std::string mismatch;  // empty when rows is set
};
// How many diagonals of a block's leading part one row may hold: any (this structure), or one
// (the one-block structure of diagonal_sum_rows.hpp).
enum class DiagonalsPerRow { any, one };
DiagonalSumBlocksAnalysis analyze_diagonal_sum_blocks(
    const ConicProblem& problem, DiagonalsPerRow diagonals = DiagonalsPerRow::any);

}  // namespace qshape::solver::detail
