#include "structured/diagonal_sum_rows.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "qshape/solver/diagonal_sum_structure.hpp"
#include "structured/diagonal_sum_blocks_rows.hpp"

namespace qshape::solver::detail {
namespace {

DiagonalSumAnalysis mismatch(std::string why) {
  return {std::nullopt, std::move(why)};
}

}  // namespace

// The blocks' analysis (diagonal_sum_blocks_rows.hpp) with one block, whose basis coordinates are
// these, and one diagonal per row.
DiagonalSumAnalysis analyze_diagonal_sum_rows(const ConicProblem& problem) {
  if (problem.cones.empty() || problem.cones[0].kind != ConeKind::psd)
    return mismatch("cones[0] is not a PSD cone");
  const Index n = problem.cones[0].dim;
  const Index svec_n = svec_size(n);
  if (n < 2) return mismatch("cones[0] has order < 2 (no border)");
  if (problem.num_variables() != svec_n)
    return mismatch(
        fmt::format("the variables are not exactly svec(X) ({} variables, svec of "
                    "order {} is {})",
                    problem.num_variables(), n, svec_n));
  DiagonalSumBlocksAnalysis blocks = analyze_diagonal_sum_blocks(problem, DiagonalsPerRow::one);
  if (!blocks.rows) return mismatch(std::move(blocks.mismatch));
  const DiagonalSumBlocksRows& b = *blocks.rows;
  const Index L = n - 1;
  DiagonalSumRows rows;
  rows.order = n;
  rows.leading = L;
  rows.column_scale = b.column_scale;
  rows.equality = b.rows.topRows(b.equality_rows);
  // The cone rows touch the border space [E_cc, F] only (the blocks' analysis checked it).
  rows.cone_rows = Eigen::MatrixXd(b.rows.bottomRows(b.cone_rows())).rightCols(L + 1);
  rows.other_cones = b.other_cones;
  return {std::move(rows), {}};
}

Vector basis_coordinates(const Eigen::MatrixXd& x) {
  const Index L = x.rows() - 1;
  Vector c(2 * L + 1);
  for (Index k = 0; k < L; ++k) c(k) = x.block(k, 0, L - k, L - k).diagonal().sum();
  c(L) = x(L, L);
  c.tail(L) = x.row(L).head(L).transpose();
  return c;
}

Eigen::MatrixXd basis_combination(const Eigen::Ref<const Vector>& coefficients, Index leading) {
  const Index L = leading;
  Eigen::MatrixXd m(L + 1, L + 1);
  for (Index j = 0; j < L; ++j)
    for (Index i = j; i < L; ++i) {
      const double value = i == j ? coefficients(0) : 0.5 * coefficients(i - j);
      m(i, j) = value;
      m(j, i) = value;
    }
  m(L, L) = coefficients(L);
  for (Index j = 0; j < L; ++j) {
    m(L, j) = 0.5 * coefficients(L + 1 + j);
    m(j, L) = m(L, j);
  }
  return m;
}

}  // namespace qshape::solver::detail

namespace qshape::solver {

std::optional<std::string> diagonal_sum_mismatch(const ConicProblem& problem) {
  detail::DiagonalSumAnalysis analysis = detail::analyze_diagonal_sum_rows(problem);
  if (analysis.rows) return std::nullopt;
  return analysis.mismatch;
}

}  // namespace qshape::solver
