#include "qshape/filters/fit/model_fit.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fit/ceres_refinement.hpp"
#include "fit/fit_common.hpp"
#include "fit/mode_relocation.hpp"
#include "fit/pole_perturbation.hpp"
#include "qshape/filters/fit/linear_fit.hpp"
#include "qshape/filters/fit/vector_fitting.hpp"

namespace qshape::filters::fit {

namespace {

using detail::BandData;
using detail::Refinement;
using Poles = std::vector<std::complex<double>>;

Polynomial integrator_polynomial(int n) {
  return power(Polynomial{1.0, -1.0}, n);
}

BandData checked_band(const FrequencyResponseData& data, const FitOptions& options) {
  options.validate();
  data.validate();
  BandData band = detail::select_band(data, options.band_low_hz, options.band_high_hz,
                                      options.weighting, options.weights);
  if (options.integrators > 0 && band.q.front() == std::complex<double>(1.0))
    throw std::invalid_argument(
        "band_low_hz: the band contains 0 Hz but the model has integrators (poles at z = 1); "
        "start the band above 0 Hz");
  const int unknowns =
      options.numerator_degree + 1 + options.denominator_degree - options.integrators;
  if (band.size() < unknowns)
    throw std::invalid_argument(
        "too few points: the band [" + std::to_string(options.band_low_hz) + ", " +
        std::to_string(options.band_high_hz) + "] Hz holds " + std::to_string(band.size()) +
        " points (" + detail::band_location(data, band) + ") but order " +
        std::to_string(options.numerator_degree) + "/" +
        std::to_string(options.denominator_degree) + " needs at least " + std::to_string(unknowns));
  return band;
}

// Keeps the best refinement: a usable status first, then the lower final cost.
struct BestOfStarts {
  std::vector<FitStart> starts;
  Refinement best;
  bool have = false;

  void add(std::string origin, Refinement r) {
    starts.push_back(FitStart{std::move(origin), r.initial_cost, r.final_cost, r.status});
    const bool usable = r.status != FitStatus::failed;
    const bool best_usable = have && best.status != FitStatus::failed;
    if (!have || (usable && (!best_usable || r.final_cost < best.final_cost))) {
      best = std::move(r);
      best_index = static_cast<int>(starts.size()) - 1;
      have = true;
    }
  }
  int best_index = 0;

  // One more Ceres run from the best model: a fresh trust region sometimes goes on where the
  // first run stopped on its step tolerance (exact data near the stability boundary).
  void polish(const BandData& band, const FitOptions& options, int delay) {
    if (!have || best.free_poles.empty()) return;
    Refinement r = detail::refine_from_poles(band, options, delay, best.free_poles,
                                             best.numerator.to_vector());
    if (r.status == FitStatus::failed || !(r.final_cost < best.final_cost)) return;
    starts[static_cast<std::size_t>(best_index)].final_cost = r.final_cost;
    starts[static_cast<std::size_t>(best_index)].status = r.status;
    r.initial_cost = best.initial_cost;
    best = std::move(r);
  }
};

FitResult finish(const FrequencyResponseData& data, const BandData& band, const FitOptions& options,
                 int delay, BestOfStarts&& runs) {
  FitResult result;
  const Refinement& best = runs.best;
  result.numerator = best.numerator;
  result.denominator = best.denominator;
  result.delay = delay;
  result.sample_time = data.sample_time;
  result.status = best.status;
  result.ceres_brief_report = best.brief_report;
  result.ceres_full_report = best.full_report;
  result.final_cost = best.final_cost;
  auto errors = detail::error_table(data, result.numerator, result.denominator, delay,
                                    options.band_low_hz, options.band_high_hz);
  result.error_table = std::move(errors.table);
  result.max_relative_error = errors.max_in_band;
  result.points_in_band = band.size();
  result.candidates.push_back(
      DelayCandidate{delay, result.final_cost, result.max_relative_error, result.status});
  double zero_model_cost = 0.0;  // 1/2 sum c_k^2 |h_k|^2
  for (int k = 0; k < band.size(); ++k)
    zero_model_cost += 0.5 * std::norm(band.weight[k] * band.h[k]);
  const double threshold =
      best.final_cost * (1.0 + options.best_cost_tolerance) + 1e-20 * zero_model_cost;
  for (const FitStart& s : runs.starts)
    if (s.status != FitStatus::failed && s.final_cost <= threshold) ++result.starts_at_best;
  result.best_start = runs.starts[static_cast<std::size_t>(runs.best_index)].origin;
  result.starts = std::move(runs.starts);
  return result;
}

std::string single_start_warning(const FitResult& r, const FitOptions& options) {
  const int n = static_cast<int>(r.starts.size());
  if (n == 1)
    return "a single start was refined, so the optimum was not cross-checked (enable "
           "vector_fitting_iterations or perturbed_starts)";
  if (r.starts_at_best > 1) return {};
  return fmt::format(
      "only 1 of {} starts ({}) reached the best cost (relative tolerance {:g}): the fit may be "
      "a local minimum; more perturbed_starts or a start near the expected model "
      "(refine_frequency_response) can confirm it",
      n, r.best_start, options.best_cost_tolerance);
}

FitResult fit_one_delay(const FrequencyResponseData& data, const BandData& band,
                        const FitOptions& options, int delay) {
  const int nb = options.numerator_degree;
  const int na_free = options.denominator_degree - options.integrators;
  const Polynomial integ = integrator_polynomial(options.integrators);

  // Linear initial fits on H (1 - q)^integrators, which removes the known poles at z = 1.
  Eigen::VectorXd w(band.size());
  Eigen::VectorXcd h(band.size());
  Eigen::VectorXd c(band.size());
  for (int k = 0; k < band.size(); ++k) {
    w[k] = -std::arg(band.q[k]);
    const std::complex<double> i_k = integ.evaluate(band.q[k]);
    h[k] = band.h[k] * i_k;
    // Keep the residual weight of the original problem: c |H| / |H I| = c / |I| for relative
    // weighting; points where I vanishes (f = 0 with integrators) get weight 0 in the linear fit.
    c[k] = std::abs(i_k) > 0.0 ? band.weight[k] / std::abs(i_k) : 0.0;
  }
  const LinearFitResult linear = sanathanan_koerner_fit(
      w, h, c, nb, na_free, delay, options.sk_iterations, options.sk_tolerance);
  const Polynomial linear_den = linear.denominator * integ;

  // Start 1: the SK poles (made stable by the parameterisation), with the best numerator for
  // them. Without free poles the problem is linear and this start is the only one needed.
  BestOfStarts runs;
  const Eigen::VectorXd no_numerator;
  const Poles sk_poles = na_free > 0 ? linear.denominator.roots() : Poles{};
  runs.add("sanathanan-koerner",
           detail::refine_from_poles(band, options, delay, sk_poles,
                                     na_free > 0 ? no_numerator : linear.numerator.to_vector()));
  if (na_free > 0 && options.vector_fitting_iterations > 0) {
    // Start 2: vector fitting. A singular relocation only loses this start.
    try {
      const VectorFittingResult vf =
          vector_fitting(w, h, c, nb, na_free, delay, options.vector_fitting_iterations,
                         options.vector_fitting_tolerance, options.max_pole_radius);
      runs.add("vector-fitting",
               detail::refine_from_poles(band, options, delay, vf.poles, no_numerator));
    } catch (const std::invalid_argument&) {
    }
  }
  // Restarts from the best model so far with its poles moved, ways out of a local minimum: even
  // ones put one pole pair (in turn) at the residual peak, odd ones move every pole at random.
  for (int i = 0; na_free > 0 && i < options.perturbed_starts; ++i) {
    const Poles moved =
        i % 2 == 0 ? detail::relocate_pair_to_residual_peak(
                         runs.best.free_poles, band, runs.best.numerator, runs.best.denominator,
                         delay, i / 2, options.max_pole_radius)
                   : detail::perturb_poles(runs.best.free_poles, options.perturbation_scale,
                                           options.max_pole_radius, options.seed, i);
    runs.add((i % 2 == 0 ? "relocated " : "perturbed ") + std::to_string(i + 1),
             detail::refine_from_poles(band, options, delay, moved, no_numerator));
  }
  runs.polish(band, options, delay);

  FitResult result = finish(data, band, options, delay, std::move(runs));
  result.sk_iterations = linear.iterations;
  result.initial_cost = detail::weighted_cost(band, linear.numerator, linear_den, delay);
  result.initial_max_relative_error = detail::error_table(data, linear.numerator, linear_den, delay,
                                                          options.band_low_hz, options.band_high_hz)
                                          .max_in_band;
  if (na_free > 0) result.warning = single_start_warning(result, options);
  return result;
}

// The roots of D without the integrators' poles at z = 1 (the nearest ones to 1, which must lie
// within 1e-6 of it).
Poles free_poles_of(const Polynomial& den, int integrators) {
  Poles roots = den.degree() > 0 ? den.roots() : Poles{};
  for (int i = 0; i < integrators; ++i) {
    auto nearest = roots.begin();
    for (auto it = roots.begin(); it != roots.end(); ++it)
      if (std::abs(*it - 1.0) < std::abs(*nearest - 1.0)) nearest = it;
    if (nearest == roots.end() || std::abs(*nearest - 1.0) > 1e-6)
      throw std::invalid_argument("denominator: the initial model must hold the " +
                                  std::to_string(integrators) +
                                  " integrator pole(s) at z = 1 (FitOptions::integrators)");
    roots.erase(nearest);
  }
  return roots;
}

}  // namespace

FitResult fit_frequency_response(const FrequencyResponseData& data, const FitOptions& options) {
  const BandData band = checked_band(data, options);
  if (options.delay_mode == DelayMode::fixed)
    return fit_one_delay(data, band, options, options.delay);

  FitResult best;
  std::vector<DelayCandidate> candidates;
  bool have_best = false;
  for (int m = options.min_delay; m <= options.max_delay; ++m) {
    FitResult r = fit_one_delay(data, band, options, m);
    candidates.push_back(r.candidates.front());
    const bool usable = r.status != FitStatus::failed;
    if (!have_best ||
        (usable && (best.status == FitStatus::failed || r.final_cost < best.final_cost))) {
      best = std::move(r);
      have_best = true;
    }
  }
  best.candidates = std::move(candidates);
  return best;
}

FitResult refine_frequency_response(const FrequencyResponseData& data, const FitOptions& options,
                                    const Polynomial& numerator, const Polynomial& denominator) {
  const BandData band = checked_band(data, options);
  if (options.delay_mode != DelayMode::fixed)
    throw std::invalid_argument(
        "delay_mode: refine_frequency_response refines at the fixed FitOptions::delay");
  if (static_cast<int>(numerator.size()) != options.numerator_degree + 1)
    throw std::invalid_argument("numerator: " + std::to_string(numerator.size()) +
                                " coefficients, numerator_degree " +
                                std::to_string(options.numerator_degree) + " needs " +
                                std::to_string(options.numerator_degree + 1));
  if (static_cast<int>(denominator.size()) != options.denominator_degree + 1)
    throw std::invalid_argument("denominator: " + std::to_string(denominator.size()) +
                                " coefficients, denominator_degree " +
                                std::to_string(options.denominator_degree) + " needs " +
                                std::to_string(options.denominator_degree + 1));
  if (!(std::abs(denominator[0]) > 0.0) || !denominator.to_vector().allFinite() ||
      !numerator.to_vector().allFinite())
    throw std::invalid_argument(
        "denominator: the initial model needs finite coefficients and denominator[0] != 0");
  if (denominator.degree() > 0 && denominator[denominator.size() - 1] == 0.0)
    throw std::invalid_argument("denominator: its last coefficient is zero (a lower degree)");
  // D[0] = 1: scale N and D alike (the model is unchanged).
  const Eigen::VectorXd b = numerator.to_vector() / denominator[0];
  const Poles poles = free_poles_of(denominator, options.integrators);
  BestOfStarts runs;
  runs.add("given", detail::refine_from_poles(band, options, options.delay, poles, b));
  FitResult result = finish(data, band, options, options.delay, std::move(runs));
  result.initial_cost = result.starts.front().initial_cost;
  const Polynomial d0 = denominator / denominator[0];
  result.initial_max_relative_error =
      detail::error_table(data, Polynomial(b, "numerator"), d0, options.delay, options.band_low_hz,
                          options.band_high_hz)
          .max_in_band;
  return result;
}

}  // namespace qshape::filters::fit
