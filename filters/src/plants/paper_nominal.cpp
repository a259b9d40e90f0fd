#include "qshape/filters/plants/paper_nominal.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qshape/filters/systems/frequency_response.hpp"

#include "support/argument_checks.hpp"

namespace qshape::filters::plants {

namespace {

using filters::detail::require;

double pole_at(double f_hz, double ts) {
  return std::exp(-2.0 * std::numbers::pi * f_hz * ts);
}

std::complex<double> response_at(const StateSpace& sys, double f_hz) {
  Eigen::VectorXd f(1);
  f[0] = f_hz;
  return frequency_response_hz(sys, f)[0];
}

}  // namespace

void PaperNominalOptions::validate() const {
  require(grid_low_hz > 0.0, "grid_low_hz must be > 0");
  require(grid_points >= 50, "grid_points must be >= 50");
  require(m1 >= 0 && m2 >= 0, "m1 and m2 must be >= 0");
  require(p1_band_high_hz > grid_low_hz && p1_fit_high_hz > grid_low_hz &&
              p2_band_high_hz > grid_low_hz && p2_fit_high_hz > grid_low_hz,
          "band limits must exceed grid_low_hz");
  require(replacement_radius > 0.0 && replacement_radius < 1.0,
          "replacement_radius must be in (0, 1)");
}

PaperNominalModels fit_paper_nominal_models(const PaperHddPlant& plant,
                                            const PaperNominalOptions& options) {
  options.validate();
  const double ts = plant.parameters.sample_time();
  const Eigen::VectorXd f =
      log_grid(options.grid_low_hz, 0.5 / ts * (1.0 - 1e-6), options.grid_points);
  const fit::FrequencyResponseData d1 = fit::sample_response(plant.p1, f);
  const fit::FrequencyResponseData d2 = fit::sample_response(plant.p2, f);

  fit::FitOptions o1;
  o1.numerator_degree = options.p1_numerator_degree;
  o1.denominator_degree = options.p1_denominator_degree;
  o1.integrators = 2;  // the rigid body: ZOH keeps its double pole exactly at z = 1
  o1.delay = options.m1;
  o1.band_high_hz = options.p1_fit_high_hz;
  fit::FitResult p1_fit = fit::fit_frequency_response(d1, o1);

  fit::NmpReplacementOptions r1;
  r1.replacement_radius = options.replacement_radius;
  r1.band_high_hz = options.p1_band_high_hz;
  fit::NmpReplacementResult p1_rep = fit::replace_nonminimum_phase_zeros(p1_fit, d1, r1);

  fit::FitOptions o2;
  o2.numerator_degree = options.p2_numerator_degree;
  o2.denominator_degree = options.p2_denominator_degree;
  o2.delay = options.m2;
  o2.band_high_hz = options.p2_fit_high_hz;
  fit::FitResult p2_fit = fit::fit_frequency_response(d2, o2);
  fit::NmpReplacementOptions r2 = r1;
  r2.band_high_hz = options.p2_band_high_hz;
  fit::NmpReplacementResult p2_rep = fit::replace_nonminimum_phase_zeros(p2_fit, d2, r2);

  TransferFunction p1_hat = p1_rep.model();
  TransferFunction p2_hat = p2_rep.model();
  return PaperNominalModels{
      std::move(p1_fit), std::move(p1_rep), std::move(p2_fit), std::move(p2_rep), p1_hat, p2_hat,
      options.m1,        options.m2};
}

void BaselineControllerParameters::validate(double sample_time) const {
  const double nyquist = 0.5 / sample_time;
  require(std::isfinite(c2_gain) && c2_gain > 0.0, "c2_gain must be > 0");
  require(std::isfinite(c1_gain) && c1_gain > 0.0, "c1_gain must be > 0");
  for (auto [v, name] : {std::pair{c2_pole_hz, "c2_pole_hz"},
                         {c1_lead_zero_hz, "c1_lead_zero_hz"},
                         {c1_lead_pole_hz, "c1_lead_pole_hz"},
                         {c1_integral_hz, "c1_integral_hz"}})
    require(v > 0.0 && v < nyquist, std::string(name) + " must be in (0, Nyquist)");
}

BaselineController make_baseline_controller(const TransferFunction& p2_hat,
                                            const BaselineControllerParameters& p) {
  const double ts = p2_hat.sample_time();
  p.validate(ts);
  const TransferFunction c2(Polynomial{p.c2_gain}, Polynomial{1.0, -pole_at(p.c2_pole_hz, ts)}, ts);
  const TransferFunction lead(Polynomial{1.0, -pole_at(p.c1_lead_zero_hz, ts)},
                              Polynomial{1.0, -pole_at(p.c1_lead_pole_hz, ts)}, ts);
  const TransferFunction pi(Polynomial{1.0, -pole_at(p.c1_integral_hz, ts)}, Polynomial{1.0, -1.0},
                            ts);
  const TransferFunction c1_prime = p.c1_gain * (lead * pi);
  const TransferFunction c1 = c1_prime * (TransferFunction::gain(1.0, ts) + p2_hat * c2);
  return BaselineController{c1_prime, c2, c1};
}

std::complex<double> dual_stage_loop(const PaperHddPlant& plant, const BaselineController& c,
                                     double f_hz) {
  const double w = 2.0 * std::numbers::pi * f_hz * plant.parameters.sample_time();
  return response_at(plant.p1, f_hz) * c.c1.evaluate(w) +
         response_at(plant.p2, f_hz) * c.c2.evaluate(w);
}

}  // namespace qshape::filters::plants
