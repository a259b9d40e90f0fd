#include "structured/diagonal_sum_blocks_rows.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "qshape/solver/diagonal_sum_structure.hpp"

namespace qshape::solver::detail {
namespace {

// Block, row and column of X_b of every variable.
struct BlockEntry {
  std::size_t block = 0;
  Index row = 0;
  Index col = 0;
};

// One row's functional of one block: complete diagonals of the leading block with one
// coefficient each, and border and corner coordinates.
class BlockRowCollector {
 public:
  void reset() { diagonals_.clear(); }

  // `coefficient` multiplies X_ij (i > j entries count once) of a block with leading order L.
  void add_diagonal_entry(Index k, double coefficient) {
    Diagonal& d = diagonals_[k];
    if (d.entries == 0) d.tau = coefficient;
    d.spread = std::max(d.spread, std::abs(coefficient - d.tau));
    ++d.entries;
  }

  // Empty when every diagonal is complete and has one coefficient; `write` gets (k, tau).
  template <class Write>
  std::string check(Index leading, DiagonalsPerRow per_row, const Write& write) const {
    if (per_row == DiagonalsPerRow::one && diagonals_.size() > 1)
      return "its leading-block entries lie on more than one diagonal";
    for (const auto& [k, d] : diagonals_) {
      if (d.entries != leading - k)
        return fmt::format("it holds {} of the {} entries of diagonal {}", d.entries, leading - k,
                           k);
      if (d.spread > 1e-10 * std::abs(d.tau))
        return fmt::format("its coefficients on diagonal {} differ", k);
      write(k, d.tau);
    }
    return {};
  }

 private:
  struct Diagonal {
    double tau = 0.0;
    double spread = 0.0;
    Index entries = 0;
  };
  std::map<Index, Diagonal> diagonals_;
};

DiagonalSumBlocksAnalysis mismatch(std::string why) {
  return {std::nullopt, std::move(why)};
}

}  // namespace

DiagonalSumBlocksAnalysis analyze_diagonal_sum_blocks(const ConicProblem& problem,
                                                      DiagonalsPerRow diagonals) {
  DiagonalSumBlocksRows rows;
  const Index n_x = problem.num_variables();
  Index variables = 0;
  Index basis = 0;
  std::size_t cone = 0;
  while (variables < n_x && cone < problem.cones.size() &&
         problem.cones[cone].kind == ConeKind::psd) {
    DiagonalSumBlock b;
    b.order = problem.cones[cone].dim;
    if (b.order < 2) return mismatch(fmt::format("cones[{}] has order < 2 (no border)", cone));
    b.variable_offset = variables;
    b.basis_offset = basis;
    variables += b.svec_length();
    basis += b.basis_size();
    rows.blocks.push_back(b);
    ++cone;
  }
  if (rows.blocks.empty()) return mismatch("cones[0] is not a PSD cone");
  if (variables != n_x)
    return mismatch(fmt::format(
        "the variables are not exactly the svec of the leading PSD cones ({} variables, their "
        "svec {})",
        n_x, variables));
  rows.basis_size = basis;
  rows.other_cones.assign(problem.cones.begin() + static_cast<std::ptrdiff_t>(cone),
                          problem.cones.end());
  rows.column_scale = Vector::Zero(n_x);
  std::vector<BlockEntry> entries;
  entries.reserve(static_cast<std::size_t>(n_x));
  for (std::size_t b = 0; b < rows.blocks.size(); ++b)
    for (Index j = 0; j < rows.blocks[b].order; ++j)
      for (Index i = j; i < rows.blocks[b].order; ++i) entries.push_back({b, i, j});

  // Coordinate of a last-row entry X_b(L, j) (j = L: the corner) and the factor from the svec
  // value to the X entry.
  auto border_coordinate = [&](const BlockEntry& e) {
    const DiagonalSumBlock& b = rows.blocks[e.block];
    const Index L = b.leading();
    return b.basis_offset + (e.col == L ? L : L + 1 + e.col);
  };
  auto entry_scale = [](const BlockEntry& e) { return e.row == e.col ? 1.0 : M_SQRT2; };

  // G: each PSD block's own rows are -diag(d); the other cones' rows touch last rows only.
  const Index other_rows = problem.num_cone_rows() - n_x;
  rows.equality_rows = problem.num_equalities();
  std::vector<Eigen::Triplet<double, int>> triplets;
  for (Index q = 0; q < n_x; ++q) {
    const BlockEntry& e = entries[static_cast<std::size_t>(q)];
    for (SparseMatrix::InnerIterator it(problem.G, q); it; ++it) {
      if (it.value() == 0.0) continue;
      if (it.row() < n_x) {
        if (it.row() != q || !(it.value() < 0.0))
          return mismatch(
              fmt::format("G row {} of the PSD blocks is not -d at its own column", it.row()));
        rows.column_scale(q) = -it.value();
        continue;
      }
      if (e.row != rows.blocks[e.block].leading())
        return mismatch(fmt::format(
            "G row {} (cone rows after the PSD blocks) touches X{}({},{}), not the last row",
            it.row(), e.block, e.row, e.col));
    }
    if (!(rows.column_scale(q) > 0.0))
      return mismatch(fmt::format("G has no PSD-block entry in column {}", q));
  }
  for (Index q = 0; q < n_x; ++q) {
    const BlockEntry& e = entries[static_cast<std::size_t>(q)];
    for (SparseMatrix::InnerIterator it(problem.G, q); it; ++it)
      if (it.row() >= n_x && it.value() != 0.0)
        triplets.emplace_back(static_cast<int>(rows.equality_rows + it.row() - n_x),
                              static_cast<int>(border_coordinate(e)),
                              it.value() * entry_scale(e) / rows.column_scale(q));
  }

  // A: per block, complete diagonals of the leading block, the corner and the border.
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> a_rows(problem.A);
  std::vector<BlockRowCollector> collectors(rows.blocks.size());
  std::vector<bool> touched(rows.blocks.size());
  for (Index r = 0; r < a_rows.rows(); ++r) {
    for (auto& c : collectors) c.reset();
    std::fill(touched.begin(), touched.end(), false);
    bool any = false;
    for (decltype(a_rows)::InnerIterator it(a_rows, r); it; ++it) {
      if (it.value() == 0.0) continue;
      any = true;
      const BlockEntry& e = entries[static_cast<std::size_t>(it.col())];
      const double value = it.value() * entry_scale(e) / rows.column_scale(it.col());
      touched[e.block] = true;
      if (e.row < rows.blocks[e.block].leading()) {
        collectors[e.block].add_diagonal_entry(e.row - e.col, value);
      } else {
        triplets.emplace_back(static_cast<int>(r), static_cast<int>(border_coordinate(e)), value);
      }
    }
    if (!any) return mismatch(fmt::format("equality row {} is zero", r));
    for (std::size_t b = 0; b < rows.blocks.size(); ++b) {
      if (!touched[b]) continue;
      const std::string why =
          collectors[b].check(rows.blocks[b].leading(), diagonals, [&](Index k, double tau) {
            triplets.emplace_back(static_cast<int>(r),
                                  static_cast<int>(rows.blocks[b].basis_offset + k), tau);
          });
      if (!why.empty()) return mismatch(fmt::format("equality row {}, block {}: {}", r, b, why));
    }
  }
  rows.rows.resize(rows.equality_rows + other_rows, basis);
  rows.rows.setFromTriplets(triplets.begin(), triplets.end());
  return {std::move(rows), {}};
}

}  // namespace qshape::solver::detail

namespace qshape::solver {

std::optional<std::string> diagonal_sum_blocks_mismatch(const ConicProblem& problem) {
  detail::DiagonalSumBlocksAnalysis analysis = detail::analyze_diagonal_sum_blocks(problem);
  if (analysis.rows) return std::nullopt;
  return analysis.mismatch;
}

}  // namespace qshape::solver
