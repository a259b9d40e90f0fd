// Public API around the multi-start fit, on models of tests/reference/plants/fit_models (their
// true models and exact responses are the references): refine_frequency_response from a given
// model and its shape checks, the single-start warning, and validate() of the start options.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "fit_model_set.hpp"
#include "qshape/filters/fit/model_fit.hpp"
#include "test_data.hpp"

using namespace qshape::filters;
using namespace qshape::filters::fit;

namespace {

constexpr double kSampleTime = 1.0 / 26400.0;

qshape::testing::FitModelCase first_model() {
  auto cases =
      qshape::testing::FitModelReader(
          (qshape::testing::reference_dir() / "plants" / "fit_models" / "fit_models.txt").string())
          .read(kSampleTime);
  REQUIRE(!cases.empty());
  return cases.front();
}

}  // namespace

TEST_CASE("refine_frequency_response keeps an exact model and checks its shape", "[fit]") {
  const auto c = first_model();
  const FrequencyResponseData exact = exact_data(c);
  FitOptions o = c.options();
  const FitResult r = refine_frequency_response(exact, o, c.num * 3.0, c.den * 3.0);
  REQUIRE(r.starts.size() == 1);
  CHECK(r.starts.front().origin == "given");
  CHECK(r.warning.empty());
  CHECK(r.denominator[0] == 1.0);
  const double floor = std::max(1e-9, evaluation_floor(c));
  CHECK(r.max_relative_error < floor);
  CHECK(r.initial_max_relative_error < floor);
  CHECK_THROWS_WITH(refine_frequency_response(exact, o, Polynomial{1.0}, c.den),
                    Catch::Contains("numerator"));
  CHECK_THROWS_WITH(refine_frequency_response(exact, o, c.num, Polynomial{1.0, 0.5}),
                    Catch::Contains("denominator"));
  o.delay_mode = DelayMode::search;
  CHECK_THROWS_WITH(refine_frequency_response(exact, o, c.num, c.den),
                    Catch::Contains("delay_mode"));
}

TEST_CASE("a single start is reported with a warning; start options are validated", "[fit]") {
  const auto c = first_model();
  FitOptions o = c.options();
  o.vector_fitting_iterations = 0;
  o.perturbed_starts = 0;
  const FitResult r = fit_frequency_response(c.noisy, o);
  CHECK(r.starts.size() == 1);
  CHECK(r.starts_at_best == 1);
  CHECK(r.best_start == "sanathanan-koerner");
  CHECK_THAT(r.warning, Catch::Contains("single start"));
  FitOptions bad = c.options();
  bad.perturbed_starts = -1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("perturbed_starts"));
  bad = c.options();
  bad.perturbation_scale = 0.0;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("perturbation_scale"));
  bad = c.options();
  bad.best_cost_tolerance = -1.0;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("best_cost_tolerance"));
  bad = c.options();
  bad.vector_fitting_iterations = -2;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("vector_fitting_iterations"));
}
