#pragma once
// Engine options that follow the structure of a built Q-filter problem (internal).
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/settings.hpp"

namespace qshape::filters::detail {

// With the band bounds' Gram blocks (several diagonal-sum blocks) the structured Schur system's
// scaled pivots fall like mu near the end, and a refinement step then gains less than the
// default 5x while it still gains: with 1.5x, the paper design with |Q| bands at 6-8 and
// 11-13.2 kHz at n_k 128 ends optimal in 30 iterations instead of almost_optimal in 37. A
// refinement_stop_ratio the caller changed from the default is kept.
inline void adapt_to_structure(solver::Options& options,
                               const solver::StructureDescription* structure) {
  constexpr double kBlocksRefinementStopRatio = 1.5;
  if (structure != nullptr && structure->kind() == solver::kDiagonalSumBlocksKind &&
      options.refinement_stop_ratio == solver::Options{}.refinement_stop_ratio)
    options.refinement_stop_ratio = kBlocksRefinementStopRatio;
}

}  // namespace qshape::filters::detail
