#include "qshape/filters/fit/nmp_replacement.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "fit/fit_common.hpp"
#include "fit/least_squares_module.hpp"
#include "fit/section_product.hpp"
#include "support/argument_checks.hpp"

namespace qshape::filters::fit {

namespace {

using filters::detail::require;

using detail::BandData;
using detail::SectionProduct;

// r_k = c_k (q^m g F(q) Z(q) R(q) / D(q) - h_k) with F the fixed (moved, not optimised) zeros,
// Z the free zeros and R the moved zeros when they are optimised. Parameter blocks: [g],
// [theta_Z] (if any), [theta_R] (if any). evaluate() has the contract of Ceres'
// CostFunction::Evaluate (least_squares_module.hpp).
class ZeroResidual {
 public:
  ZeroResidual(const BandData& band, int delay, const Polynomial& fixed, const Polynomial& den,
               const SectionProduct& free_zeros, const SectionProduct& moved_zeros)
      : band_(band), free_(free_zeros), moved_(moved_zeros) {
    base_.reserve(static_cast<std::size_t>(band.size()));
    for (int k = 0; k < band.size(); ++k) {
      const auto q = band.q[k];
      base_.push_back(band.weight[k] * std::pow(q, delay) * fixed.evaluate(q) / den.evaluate(q));
    }
  }

  bool evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
    const double g = parameters[0][0];
    int block = 1;
    const double* theta_free = free_.parameters() > 0 ? parameters[block++] : nullptr;
    const int free_block = theta_free != nullptr ? block - 1 : -1;
    const double* theta_moved = moved_.parameters() > 0 ? parameters[block++] : nullptr;
    const int moved_block = theta_moved != nullptr ? block - 1 : -1;
    std::vector<std::complex<double>> grad_free(static_cast<std::size_t>(free_.parameters()));
    std::vector<std::complex<double>> grad_moved(static_cast<std::size_t>(moved_.parameters()));
    for (int k = 0; k < band_.size(); ++k) {
      const auto q = band_.q[k];
      const std::complex<double> z =
          theta_free != nullptr ? free_.evaluate(theta_free, q, grad_free.data()) : 1.0;
      const std::complex<double> rm =
          theta_moved != nullptr ? moved_.evaluate(theta_moved, q, grad_moved.data()) : 1.0;
      const std::complex<double> unit = base_[k] * z * rm;  // weighted model with g = 1
      const std::complex<double> r = g * unit - band_.weight[k] * band_.h[k];
      if (!std::isfinite(r.real()) || !std::isfinite(r.imag())) return false;
      residuals[2 * k] = r.real();
      residuals[2 * k + 1] = r.imag();
      if (jacobians == nullptr) continue;
      if (jacobians[0] != nullptr) {
        jacobians[0][2 * k] = unit.real();
        jacobians[0][2 * k + 1] = unit.imag();
      }
      if (free_block > 0 && jacobians[free_block] != nullptr) {
        const int p = free_.parameters();
        for (int i = 0; i < p; ++i) {
          const auto d = g * base_[k] * rm * grad_free[static_cast<std::size_t>(i)];
          jacobians[free_block][(2 * k) * p + i] = d.real();
          jacobians[free_block][(2 * k + 1) * p + i] = d.imag();
        }
      }
      if (moved_block > 0 && jacobians[moved_block] != nullptr) {
        const int p = moved_.parameters();
        for (int i = 0; i < p; ++i) {
          const auto d = g * base_[k] * z * grad_moved[static_cast<std::size_t>(i)];
          jacobians[moved_block][(2 * k) * p + i] = d.real();
          jacobians[moved_block][(2 * k + 1) * p + i] = d.imag();
        }
      }
    }
    return true;
  }

 private:
  const BandData& band_;
  const SectionProduct& free_;
  const SectionProduct& moved_;
  std::vector<std::complex<double>> base_;
};

}  // namespace

void NmpReplacementOptions::validate() const {
  require(std::isfinite(nmp_threshold) && nmp_threshold >= 1.0 - 1e-9,
          "nmp_threshold must be >= 1 (zeros outside the unit circle)");
  require(replacement_radius > 0.0 && replacement_radius < 1.0,
          "replacement_radius must be in (0, 1)");
  require(max_zero_radius >= replacement_radius && max_zero_radius < 1.0,
          "max_zero_radius must be in [replacement_radius, 1)");
  require(band_low_hz >= 0.0 && !std::isnan(band_low_hz), "band_low_hz must be >= 0");
  require(!std::isnan(band_high_hz) && band_high_hz > band_low_hz,
          "band_high_hz must be > band_low_hz");
  require(max_iterations >= 0, "max_iterations must be >= 0");
  require(function_tolerance >= 0.0 && gradient_tolerance >= 0.0 && parameter_tolerance >= 0.0,
          "function_tolerance, gradient_tolerance and parameter_tolerance must be >= 0");
}

TransferFunction NmpReplacementResult::model() const {
  return TransferFunction(numerator.shifted(delay), denominator, sample_time);
}

NmpReplacementResult replace_nonminimum_phase_zeros(const Polynomial& numerator_in,
                                                    const Polynomial& denominator, int delay,
                                                    const FrequencyResponseData& data,
                                                    const NmpReplacementOptions& options) {
  options.validate();
  data.validate();
  require(delay >= 0, "delay must be >= 0");
  require(!numerator_in.is_zero(), "numerator: the zero polynomial has no zeros to replace");
  require(denominator[0] != 0.0, "denominator[0] must be nonzero");
  // Leading zero coefficients are extra delay.
  const int lead = numerator_in.leading_zeros();
  const Polynomial numerator = numerator_in.shifted(-lead).trimmed();
  const int m = delay + lead;
  const BandData band = detail::select_band(data, options.band_low_hz, options.band_high_hz,
                                            options.weighting, Eigen::VectorXd());

  NmpReplacementResult result;
  result.delay = m;
  result.sample_time = data.sample_time;
  result.denominator = denominator;
  result.max_relative_error_before = detail::error_table(data, numerator, denominator, m,
                                                         options.band_low_hz, options.band_high_hz)
                                         .max_in_band;

  // Split the zeros: N = b0 prod (1 - z_i q).
  std::vector<std::complex<double>> free_zeros;
  std::vector<std::complex<double>> moved_zeros;
  for (const auto& z :
       numerator.degree() > 0 ? numerator.roots() : std::vector<std::complex<double>>{}) {
    if (std::abs(z) >= options.nmp_threshold) {
      const double radius = std::min(1.0 / std::abs(z), options.replacement_radius);
      const std::complex<double> moved = std::polar(radius, std::arg(z));
      result.replaced.push_back({z, moved});
      moved_zeros.push_back(moved);
    } else {
      free_zeros.push_back(z);
    }
  }
  // Conjugate-symmetric by construction (polar of conjugate arguments), so the factor is real.
  const Polynomial moved_factor = Polynomial::from_roots(moved_zeros);
  const Polynomial free_factor = Polynomial::from_roots(free_zeros);
  double gain = numerator[0];
  // Step 1 only: gain matched in magnitude at the band's first point.
  {
    const auto q0 = band.q.front();
    const double scale = std::abs(Polynomial::from_roots([&] {
                                    std::vector<std::complex<double>> all = free_zeros;
                                    for (const auto& r : result.replaced) all.push_back(r.original);
                                    return all;
                                  }())
                                      .evaluate(q0)) /
                         std::abs((moved_factor * free_factor).evaluate(q0));
    if (std::isfinite(scale) && scale > 0.0) gain *= scale;
  }
  result.max_relative_error_moved =
      detail::error_table(data, gain * moved_factor * free_factor, denominator, m,
                          options.band_low_hz, options.band_high_hz)
          .max_in_band;

  if (result.replaced.empty()) {
    result.numerator = numerator;
    result.max_relative_error_after = result.max_relative_error_before;
    auto errors = detail::error_table(data, numerator, denominator, m, options.band_low_hz,
                                      options.band_high_hz);
    result.error_table = std::move(errors.table);
    result.status = FitStatus::converged;
    result.ceres_brief_report = "no non-minimum-phase zero: nothing to replace";
    return result;
  }

  // Step 2: Ceres on the gain and the free zeros (and the moved ones if requested).
  const SectionProduct free_param(static_cast<int>(free_zeros.size()), options.max_zero_radius);
  const SectionProduct moved_param(
      options.optimize_replaced_zeros ? static_cast<int>(moved_zeros.size()) : 0,
      options.replacement_radius);
  std::vector<double> theta_free = free_param.parameters() > 0
                                       ? free_param.parameters_from_roots(free_zeros)
                                       : std::vector<double>{};
  std::vector<double> theta_moved = moved_param.parameters() > 0
                                        ? moved_param.parameters_from_roots(moved_zeros)
                                        : std::vector<double>{};
  const Polynomial fixed =
      options.optimize_replaced_zeros ? Polynomial::constant(1.0) : moved_factor;
  const ZeroResidual residual(band, m, fixed, denominator, free_param, moved_param);
  detail::LeastSquaresProblem problem;
  problem.num_residuals = 2 * band.size();
  problem.parameter_blocks = {&gain};
  problem.block_sizes = {1};
  if (!theta_free.empty()) {
    problem.parameter_blocks.push_back(theta_free.data());
    problem.block_sizes.push_back(free_param.parameters());
  }
  if (!theta_moved.empty()) {
    problem.parameter_blocks.push_back(theta_moved.data());
    problem.block_sizes.push_back(moved_param.parameters());
  }
  problem.evaluate = [&residual](double const* const* parameters, double* residuals,
                                 double** jacobians) {
    return residual.evaluate(parameters, residuals, jacobians);
  };
  detail::LeastSquaresOutcome outcome =
      detail::solve_least_squares(problem, detail::ceres_settings(options));
  result.status = outcome.status;
  result.ceres_brief_report = std::move(outcome.brief_report);
  result.ceres_full_report = std::move(outcome.full_report);

  Polynomial new_num = gain * fixed;
  if (!theta_free.empty()) new_num *= free_param.polynomial(theta_free.data());
  if (!theta_moved.empty()) {
    new_num *= moved_param.polynomial(theta_moved.data());
    const auto moved_now = moved_param.polynomial(theta_moved.data()).roots();
    for (std::size_t i = 0; i < result.replaced.size() && i < moved_now.size(); ++i)
      result.replaced[i].replacement = moved_now[i];
  }
  result.numerator = new_num;
  auto errors =
      detail::error_table(data, new_num, denominator, m, options.band_low_hz, options.band_high_hz);
  result.error_table = std::move(errors.table);
  result.max_relative_error_after = errors.max_in_band;
  return result;
}

NmpReplacementResult replace_nonminimum_phase_zeros(const FitResult& fit,
                                                    const FrequencyResponseData& data,
                                                    const NmpReplacementOptions& options) {
  return replace_nonminimum_phase_zeros(fit.numerator, fit.denominator, fit.delay, data, options);
}

}  // namespace qshape::filters::fit
