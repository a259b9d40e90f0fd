#pragma once
// Reuse of the conic engine's set-up across optimal Q-filter designs whose problems have one
// shape (same formulation, nk, delay, objective and number of magnitude bounds: a sweep over
// bound levels, frequencies or the notch's alpha). The cache holds one solver::Solver
// (qshape/solver/solver.hpp) for the last shape and replaces it when the shape changes; designs
// through it equal those of design_optimal_qfilter(spec, options) bit for bit (timings aside).
// Not thread safe: one cache per thread.
#include <memory>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver {
class Solver;
class StructureDescription;
}  // namespace qshape::solver

namespace qshape::filters {

class QFilterSolverCache {
 public:
  // Validates the options (std::invalid_argument naming the field); every design through this
  // cache uses them.
  explicit QFilterSolverCache(QFilterSolveOptions options = {});
  ~QFilterSolverCache();
  QFilterSolverCache(QFilterSolverCache&&) noexcept;
  QFilterSolverCache& operator=(QFilterSolverCache&&) noexcept;

  const QFilterSolveOptions& options() const { return options_; }
  // Solves `problem` with engine_options(options()): by the held Solver when it has this shape,
  // else by a new one that is kept, given `structure` (the problem's description, or null) as
  // solver::Options::known_structure.
  solver::SolveResult solve(const solver::ConicProblem& problem,
                            std::shared_ptr<const solver::StructureDescription> structure = {});
  // Solves that found the shape of the previous one (for logs and tests).
  long long reused() const { return reused_; }

 private:
  QFilterSolveOptions options_;
  std::unique_ptr<solver::Solver> solver_;
  long long reused_ = 0;
};

// design_optimal_qfilter(spec, cache.options()) with the engine's set-up kept in `cache`.
QFilterDesign design_optimal_qfilter(const QFilterSpec& spec, QFilterSolverCache& cache);

}  // namespace qshape::filters
