#pragma once
// Internal: the nonlinear least squares of the model fit and of the NMP-zero replacement, solved by
// Ceres (Levenberg-Marquardt) in a module that qshape_filters loads on the first call.
//
// Why a module: Ceres brings glog, gflags, CHOLMOD and CXSparse, a dozen shared libraries whose
// loading and symbol binding cost every process several milliseconds at start-up, including the
// ones that never fit a model (`qshape solve` on a small SDP runs about as long as that). The
// module knows nothing of filters: it receives the residual as a callback with Ceres'
// CostFunction::Evaluate contract, so it needs no symbol of qshape_filters and loads the same way
// into a program and into Python (which loads extensions with RTLD_LOCAL). In a static build
// (BUILD_SHARED_LIBS off) the module's source is linked in instead.
#include <functional>
#include <string>
#include <vector>

#include "qshape/filters/fit/fit_options.hpp"

namespace qshape::filters::fit::detail {

struct CeresSettings {
  int max_iterations = 300;
  double function_tolerance = 1e-15;
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-14;
  bool full_report = false;
};

// The Ceres settings of FitOptions or NmpReplacementOptions.
template <class Options>
CeresSettings ceres_settings(const Options& options) {
  return {options.max_iterations, options.function_tolerance, options.gradient_tolerance,
          options.parameter_tolerance, options.full_report};
}

// min over the parameter blocks of 1/2 ||r||^2. `evaluate` has the contract of Ceres'
// CostFunction::Evaluate: residuals of size num_residuals; jacobians null, or one row-major
// num_residuals x block_sizes[i] array per block (each possibly null); false when the residual
// cannot be evaluated at this point (Ceres then shortens the step).
struct LeastSquaresProblem {
  int num_residuals = 0;
  std::vector<double*> parameter_blocks;  // updated in place with the solution
  std::vector<int> block_sizes;
  std::function<bool(double const* const* parameters, double* residuals, double** jacobians)>
      evaluate;
};

struct LeastSquaresOutcome {
  FitStatus status = FitStatus::failed;
  std::string brief_report;  // Ceres' Summary::BriefReport()
  std::string full_report;   // Summary::FullReport(), only with CeresSettings::full_report
};

// Solves `problem` in the Ceres module, loading it on the first call (thread-safe). Throws
// std::runtime_error naming the module's path when it cannot be loaded.
LeastSquaresOutcome solve_least_squares(const LeastSquaresProblem& problem,
                                        const CeresSettings& settings);

// The module's side of the interface. The version guards against a module left over from another
// build in the same directory.
inline constexpr int kLeastSquaresModuleVersion = 1;
struct LeastSquaresModule {
  int version = kLeastSquaresModuleVersion;
  LeastSquaresOutcome (*solve)(const LeastSquaresProblem&, const CeresSettings&) = nullptr;
};
inline constexpr const char* kLeastSquaresModuleEntry = "qshape_least_squares_module";

}  // namespace qshape::filters::fit::detail

// The module's one exported symbol.
extern "C" const qshape::filters::fit::detail::LeastSquaresModule* qshape_least_squares_module();
