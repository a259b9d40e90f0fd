#include "qshape/solver/solve.hpp"

#include <chrono>

#include "engine/homogeneous_ipm.hpp"
#include "engine/prepared_problem.hpp"

namespace qshape::solver {

// The route of the Solver object (solver_object.cpp) for one solve.
SolveResult solve(const ConicProblem& problem, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<detail::PreparedProblem> prepared =
      detail::prepare(problem, options, detail::ProblemCopy::when_reshaped);
  return detail::run_homogeneous_ipm(*prepared, options, start);
}

}  // namespace qshape::solver
