#include "qshape/filters/fit/fit_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "support/argument_checks.hpp"

namespace qshape::filters::fit {

const char* to_string(FitStatus status) {
  switch (status) {
    case FitStatus::converged:
      return "converged";
    case FitStatus::iteration_limit:
      return "iteration_limit";
    case FitStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {
using filters::detail::require;
}  // namespace

void FitOptions::validate() const {
  require(numerator_degree >= 0, "numerator_degree must be >= 0");
  require(denominator_degree >= 0, "denominator_degree must be >= 0");
  require(integrators >= 0, "integrators must be >= 0");
  require(integrators <= denominator_degree, "integrators (" + std::to_string(integrators) +
                                                 ") exceeds denominator_degree (" +
                                                 std::to_string(denominator_degree) + ")");
  require(delay >= 0, "delay must be >= 0");
  if (delay_mode == DelayMode::search) {
    require(min_delay >= 0, "min_delay must be >= 0");
    require(max_delay >= min_delay, "max_delay must be >= min_delay");
    require(max_delay <= 64, "max_delay must be <= 64");
  }
  require(band_low_hz >= 0.0 && !std::isnan(band_low_hz), "band_low_hz must be >= 0");
  require(!std::isnan(band_high_hz) && band_high_hz > band_low_hz,
          "band_high_hz must be > band_low_hz");
  for (Eigen::Index k = 0; k < weights.size(); ++k)
    require(std::isfinite(weights[k]) && weights[k] >= 0.0,
            "weights[" + std::to_string(k) + "] must be finite and >= 0");
  require(max_pole_radius > 0.0 && max_pole_radius <= 1.0, "max_pole_radius must be in (0, 1]");
  require(sk_iterations >= 1, "sk_iterations must be >= 1");
  require(sk_tolerance >= 0.0, "sk_tolerance must be >= 0");
  require(vector_fitting_iterations >= 0, "vector_fitting_iterations must be >= 0");
  require(vector_fitting_tolerance >= 0.0, "vector_fitting_tolerance must be >= 0");
  require(perturbed_starts >= 0 && perturbed_starts <= 1000,
          "perturbed_starts must be in [0, 1000]");
  require(
      std::isfinite(perturbation_scale) && perturbation_scale > 0.0 && perturbation_scale <= 10.0,
      "perturbation_scale must be in (0, 10]");
  require(std::isfinite(best_cost_tolerance) && best_cost_tolerance >= 0.0,
          "best_cost_tolerance must be finite and >= 0");
  require(max_iterations >= 0, "max_iterations must be >= 0");
  require(function_tolerance >= 0.0, "function_tolerance must be >= 0");
  require(gradient_tolerance >= 0.0, "gradient_tolerance must be >= 0");
  require(parameter_tolerance >= 0.0, "parameter_tolerance must be >= 0");
}

TransferFunction FitResult::model() const {
  return TransferFunction(numerator.shifted(delay), denominator, sample_time);
}

TransferFunction FitResult::model_without_delay() const {
  return TransferFunction(numerator, denominator, sample_time);
}

}  // namespace qshape::filters::fit
