// The diagonal-sum structure as a builder's StructureDescription (diagonal_sum_structure.hpp).
#include "qshape/solver/diagonal_sum_structure.hpp"

namespace qshape::solver {

std::optional<std::string> DiagonalSumDescription::mismatch(const ConicProblem& problem) const {
  return diagonal_sum_mismatch(problem);
}

std::optional<std::string> DiagonalSumBlocksDescription::mismatch(
    const ConicProblem& problem) const {
  return diagonal_sum_blocks_mismatch(problem);
}

}  // namespace qshape::solver
