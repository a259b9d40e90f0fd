#include "qshape/solver/solve.hpp"

#include <chrono>

#include "engine/homogeneous_ipm.hpp"

namespace qshape::solver {

SolveResult solve(const ConicProblem& problem, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  validate(problem);
  options.validate();
  // validate() accepts A (or G) with zero columns when it has no rows; give them full shape.
  const bool full_shape =
      problem.A.cols() == problem.num_variables() && problem.G.cols() == problem.num_variables();
  if (full_shape) return detail::run_homogeneous_ipm(problem, options, start);
  ConicProblem shaped = problem;
  if (shaped.A.cols() != problem.num_variables())
    shaped.A.resize(problem.num_equalities(), problem.num_variables());  // no rows: no entries
  if (shaped.G.cols() != problem.num_variables())
    shaped.G.resize(problem.num_cone_rows(), problem.num_variables());
  return detail::run_homogeneous_ipm(shaped, options, start);
}

}  // namespace qshape::solver
