// The Ceres module (least_squares_module.hpp): a callback cost function and one Solve.
#include <ceres/ceres.h>

#include "fit/least_squares_module.hpp"

namespace qshape::filters::fit::detail {
namespace {

class CallbackCost final : public ceres::CostFunction {
 public:
  explicit CallbackCost(const LeastSquaresProblem& problem) : problem_(problem) {
    set_num_residuals(problem.num_residuals);
    for (const int size : problem.block_sizes) mutable_parameter_block_sizes()->push_back(size);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return problem_.evaluate(parameters, residuals, jacobians);
  }

 private:
  const LeastSquaresProblem& problem_;
};

ceres::Solver::Options solver_options(const CeresSettings& s) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = s.max_iterations;
  o.function_tolerance = s.function_tolerance;
  o.gradient_tolerance = s.gradient_tolerance;
  o.parameter_tolerance = s.parameter_tolerance;
  o.num_threads = 1;  // sweeps parallelise over fits, not inside one
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

FitStatus to_fit_status(const ceres::Solver::Summary& summary) {
  if (!summary.IsSolutionUsable()) return FitStatus::failed;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
      return FitStatus::converged;
    case ceres::NO_CONVERGENCE:
      return FitStatus::iteration_limit;
    default:
      return FitStatus::failed;
  }
}

LeastSquaresOutcome solve(const LeastSquaresProblem& problem, const CeresSettings& settings) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ceres_problem.AddResidualBlock(new CallbackCost(problem), nullptr, problem.parameter_blocks);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(settings), &ceres_problem, &summary);
  LeastSquaresOutcome outcome;
  outcome.status = to_fit_status(summary);
  outcome.brief_report = summary.BriefReport();
  if (settings.full_report) outcome.full_report = summary.FullReport();
  return outcome;
}

}  // namespace
}  // namespace qshape::filters::fit::detail

extern "C" __attribute__((visibility("default")))
const qshape::filters::fit::detail::LeastSquaresModule*
qshape_least_squares_module() {
  static const qshape::filters::fit::detail::LeastSquaresModule module{
      qshape::filters::fit::detail::kLeastSquaresModuleVersion,
      &qshape::filters::fit::detail::solve};
  return &module;
}
