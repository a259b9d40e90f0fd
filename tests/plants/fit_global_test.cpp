// The multi-start fit against an independent reference on 200 random stable models with 0.5-2 %
// complex noise (tests/reference/plants/fit_models, made by scipy): qshape's final cost must be
// within 1.02x of the best of (the fit, Ceres refined from the TRUE model) in >= 99 % of the
// cases. The true-model refinement is itself checked against the noise level the generator put in
// (s e_k with E|e_k|^2 = 1: E cost = s^2/4 (2K - unknowns)). Exact data is recovered to 1e-9, or
// to the rounding floor of evaluating the model's monomial coefficients when that is larger.
#include <catch2/catch.hpp>

#include <complex>
#include <numbers>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "fit_model_set.hpp"
#include "qshape/filters/fit/model_fit.hpp"
#include "test_data.hpp"

using namespace qshape::filters;
using namespace qshape::filters::fit;

namespace {

constexpr double kSampleTime = 1.0 / 26400.0;

const std::vector<qshape::testing::FitModelCase>& model_set() {
  static const std::vector<qshape::testing::FitModelCase> cases =
      qshape::testing::FitModelReader(
          (qshape::testing::reference_dir() / "plants" / "fit_models" / "fit_models.txt").string())
          .read(kSampleTime);
  return cases;
}

}  // namespace

TEST_CASE("multi-start fit reaches the best known cost on 200 noisy random models",
          "[fit][global]") {
  const auto& cases = model_set();
  REQUIRE(cases.size() == 200);
  int within = 0;
  double worst_ratio = 1.0;
  int worst_id = -1;
  double worst_noise_ratio = 1.0;
  for (const auto& c : cases) {
    const FitOptions o = c.options();
    const FitResult r = fit_frequency_response(c.noisy, o);
    const FitResult t = refine_frequency_response(c.noisy, o, c.num, c.den);
    const double best = std::min(r.final_cost, t.final_cost);
    const double ratio = r.final_cost / best;
    if (ratio <= 1.02) ++within;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst_id = c.id;
    }
    if (ratio > 1.02)
      std::cout << "[fit global] model " << c.id << " (" << c.numerator_degree << "/"
                << c.denominator_degree << ", delay " << c.delay << "): cost " << r.final_cost
                << " vs " << t.final_cost << " from the true model, " << r.starts_at_best << " of "
                << r.starts.size() << " starts at the best; warning: " << r.warning << "\n";
    // The reference itself: the true model's cost matches the generator's noise level.
    const double dof = 2.0 * c.noisy.size() - (o.numerator_degree + 1 + o.denominator_degree);
    const double expected = 0.25 * dof * c.noise * c.noise;
    worst_noise_ratio =
        std::max(worst_noise_ratio, std::max(t.final_cost / expected, expected / t.final_cost));
    INFO("model " << c.id);
    CHECK(t.status != FitStatus::failed);
    CHECK(r.starts.size() == 2 + static_cast<std::size_t>(o.perturbed_starts));
    CHECK(r.starts_at_best >= 1);
    CHECK(r.warning.empty() == (r.starts_at_best > 1));
  }
  const double fraction = static_cast<double>(within) / static_cast<double>(cases.size());
  std::cout << "[fit global] within 1.02x of the best: " << within << "/" << cases.size() << " ("
            << fraction << "), worst ratio " << worst_ratio << " (model " << worst_id
            << "); true-model cost vs noise level within a factor " << worst_noise_ratio << "\n";
  CHECK(fraction >= 0.99);
  CHECK(worst_noise_ratio < 1.5);
}

TEST_CASE("multi-start fit recovers exact data of random models to 1e-9", "[fit][global]") {
  const auto& cases = model_set();
  REQUIRE(cases.size() >= 12);
  for (int i = 0; i < 12; i += 2) {
    const auto& c = cases[static_cast<std::size_t>(i)];
    const FrequencyResponseData exact = exact_data(c);
    const FitResult r = fit_frequency_response(exact, c.options());
    double worst = 0.0;
    for (const auto& row : r.error_table) worst = std::max(worst, row.relative_error);
    std::cout << "[fit global exact] model " << c.id << " (" << c.numerator_degree << "/"
              << c.denominator_degree << "): max relative FRF error " << worst << ", "
              << r.starts_at_best << " of " << r.starts.size() << " starts at the best"
              << " (evaluation floor " << evaluation_floor(c) << ")\n";
    INFO("model " << c.id << ": " << r.ceres_brief_report);
    CHECK(r.status == FitStatus::converged);
    CHECK(worst < std::max(1e-9, evaluation_floor(c)));
  }
}
