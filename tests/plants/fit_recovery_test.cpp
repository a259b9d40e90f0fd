// Recovery of known random stable discrete models from their exact frequency response, and from
// data with 1 % complex noise. The reference is the model itself (built here from random poles
// and zeros), so nothing is compared against qshape's own output.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <random>

#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

using namespace qshape::filters;
using namespace qshape::filters::fit;

namespace {

struct RandomModel {
  Polynomial num;  // without the delay
  Polynomial den;
  int delay = 0;
};

std::vector<std::complex<double>> random_roots(std::mt19937& rng, int n, double r_lo, double r_hi) {
  std::uniform_real_distribution<double> radius(r_lo, r_hi);
  std::uniform_real_distribution<double> angle(0.15, std::numbers::pi - 0.15);
  std::vector<std::complex<double>> roots;
  while (static_cast<int>(roots.size()) + 1 < n) {
    const auto z = std::polar(radius(rng), angle(rng));
    roots.push_back(z);
    roots.push_back(std::conj(z));
  }
  if (static_cast<int>(roots.size()) < n) roots.emplace_back(radius(rng) * 0.9, 0.0);
  return roots;
}

RandomModel make_model(std::mt19937& rng, int na) {
  RandomModel m;
  const int nb = std::max(0, na - 1);
  m.den = Polynomial::from_roots(random_roots(rng, na, 0.3, 0.9));
  m.num = Polynomial::from_roots(random_roots(rng, nb, 0.2, 1.3), 0.5 + (na % 3));
  m.delay = na % 3;
  return m;
}

FrequencyResponseData exact_data(const RandomModel& m, double ts, int points) {
  FrequencyResponseData data;
  data.sample_time = ts;
  data.frequency_hz = linear_grid(0.0, 0.5 / ts, points);
  const TransferFunction h(m.num.shifted(m.delay), m.den, ts);
  data.response = frequency_response_hz(h, data.frequency_hz);
  return data;
}

double max_coefficient_error(const Polynomial& a, const Polynomial& b) {
  double scale = 0.0;
  double err = 0.0;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    scale = std::max(scale, std::abs(b[k]));
    err = std::max(err, std::abs(a[k] - b[k]));
  }
  return err / scale;
}

FitOptions options_for(const RandomModel& m) {
  FitOptions o;
  o.numerator_degree = m.num.degree();
  o.denominator_degree = m.den.degree();
  o.delay = m.delay;
  o.max_pole_radius = 0.999;
  return o;
}

}  // namespace

TEST_CASE("fit recovers random stable models of orders 2-12 from exact data", "[fit]") {
  std::mt19937 rng(20121017);
  const double ts = 1.0 / 26400.0;
  for (int na = 2; na <= 12; ++na) {
    const RandomModel model = make_model(rng, na);
    const auto data = exact_data(model, ts, 300);
    const FitResult r = fit_frequency_response(data, options_for(model));
    INFO("order " << na << ": " << r.ceres_brief_report);
    CHECK(r.status == FitStatus::converged);
    const double e_num = max_coefficient_error(r.numerator, model.num);
    const double e_den = max_coefficient_error(r.denominator, model.den);
    std::cout << "[recovery exact] order " << na << " coeff err num " << e_num << " den " << e_den
              << " max rel err " << r.max_relative_error << " cost linear " << r.initial_cost
              << " -> ceres " << r.final_cost << "\n";
    CHECK(e_num < 1e-6);
    CHECK(e_den < 1e-6);
    // The multi-start fit still reproduces exact data: the FRF against the data to 1e-9.
    CHECK(r.max_relative_error < 1e-9);
    CHECK(r.denominator[0] == 1.0);
    // Ceres never ends worse than the linear fit it started from.
    CHECK(r.final_cost <= r.initial_cost * (1.0 + 1e-9) + 1e-26);
  }
}

TEST_CASE("fit with 1% complex noise stays within the noise level", "[fit]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double ts = 1.0 / 26400.0;
  const double noise = 0.01;
  for (int na = 2; na <= 12; ++na) {
    const RandomModel model = make_model(rng, na);
    const auto exact = exact_data(model, ts, 300);
    auto noisy = exact;
    for (int k = 0; k < noisy.size(); ++k)
      noisy.response[k] *=
          1.0 + noise * std::complex<double>(normal(rng), normal(rng)) / std::sqrt(2.0);
    const FitResult r = fit_frequency_response(noisy, options_for(model));
    INFO("order " << na << ": " << r.ceres_brief_report);
    CHECK(r.status == FitStatus::converged);
    // Error of the fitted model against the TRUE response.
    const TransferFunction fitted = r.model();
    const Eigen::VectorXcd h = frequency_response_hz(fitted, exact.frequency_hz);
    double worst = 0.0, sum_sq = 0.0, resid_sq = 0.0;
    for (int k = 0; k < exact.size(); ++k) {
      const double e = std::abs(h[k] - exact.response[k]) / std::abs(exact.response[k]);
      worst = std::max(worst, e);
      sum_sq += e * e;
      resid_sq += std::norm((h[k] - noisy.response[k]) / noisy.response[k]);
    }
    const double rms = std::sqrt(sum_sq / exact.size());
    const double residual_rms = std::sqrt(resid_sq / exact.size());
    std::cout << "[recovery 1% noise] order " << na << " rel err vs truth: rms " << rms << " max "
              << worst << "; residual rms vs data " << residual_rms << "; cost linear "
              << r.initial_cost << " -> ceres " << r.final_cost << " (ratio "
              << r.final_cost / r.initial_cost << ")\n";
    // Within the noise level: the model error is below the noise (rms), no point is off by more
    // than the largest noise sample (~3 sigma), and the residual is the noise itself.
    CHECK(rms <= noise);
    CHECK(worst <= 3.0 * noise);
    CHECK(residual_rms == Approx(noise).epsilon(0.25));
    CHECK(r.final_cost < r.initial_cost);  // Ceres strictly improves on the linear fit
  }
}

TEST_CASE("fit searches the integer delay", "[fit]") {
  std::mt19937 rng(3);
  const double ts = 1.0 / 26400.0;
  RandomModel model = make_model(rng, 4);
  model.delay = 2;
  const auto data = exact_data(model, ts, 200);
  FitOptions o = options_for(model);
  o.delay_mode = DelayMode::search;
  o.min_delay = 0;
  o.max_delay = 4;
  const FitResult r = fit_frequency_response(data, o);
  CHECK(r.delay == 2);
  CHECK(r.candidates.size() == 5);
  CHECK(r.max_relative_error < 1e-8);
}

TEST_CASE("fitted poles respect the radius bound even when the data's poles do not", "[fit]") {
  const double ts = 1e-3;
  // A pole at 0.99 fitted with max_pole_radius 0.95: the fit must stay inside 0.95.
  RandomModel model{Polynomial{1.0}, Polynomial{1.0, -0.99}, 1};
  const auto data = exact_data(model, ts, 100);
  FitOptions o = options_for(model);
  o.max_pole_radius = 0.95;
  const FitResult r = fit_frequency_response(data, o);
  CHECK(r.status != FitStatus::failed);
  for (const auto& p : r.model().poles())
    CHECK(std::abs(p) <= 0.95);        // tanh saturates at the bound
  CHECK(r.max_relative_error > 0.01);  // it cannot match, and says so through the error
}
