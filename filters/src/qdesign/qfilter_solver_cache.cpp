#include "qshape/filters/qdesign/qfilter_solver_cache.hpp"

#include "qdesign/structure_options.hpp"
#include "qshape/solver/solver.hpp"

namespace qshape::filters {

QFilterSolverCache::QFilterSolverCache(QFilterSolveOptions options) : options_(std::move(options)) {
  options_.validate();
}

QFilterSolverCache::~QFilterSolverCache() = default;
QFilterSolverCache::QFilterSolverCache(QFilterSolverCache&&) noexcept = default;
QFilterSolverCache& QFilterSolverCache::operator=(QFilterSolverCache&&) noexcept = default;

solver::SolveResult QFilterSolverCache::solve(
    const solver::ConicProblem& problem,
    std::shared_ptr<const solver::StructureDescription> structure) {
  if (solver_ && solver_->has_shape_of(problem)) {
    solver_->update(problem);
    ++reused_;
  } else {
    solver_.reset();  // before the new one: at most one set-up in memory
    solver::Options options = engine_options(options_);
    detail::adapt_to_structure(options, structure.get());
    options.known_structure = std::move(structure);
    solver_ = std::make_unique<solver::Solver>(problem, options);
  }
  return solver_->solve();
}

}  // namespace qshape::filters
