// Ceres is loaded only when a model is fitted (src/fit/least_squares_module.hpp): a process that
// never fits one, such as `qshape solve`, does not map Ceres or its dependencies. The fit itself is
// checked against the model that generated the data.
#include <catch2/catch.hpp>

#include <complex>
#include <fstream>
#include <string>

#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

using namespace qshape::filters;
using namespace qshape::filters::fit;

namespace {

// Whether a file whose name contains `name` is mapped into this process (Linux).
bool module_mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("the Ceres module and glog are mapped only once a model is fitted", "[fit]") {
  REQUIRE(std::ifstream("/proc/self/maps").good());
  // A static build links the module in; the shared build (every preset) loads it on demand.
  const bool shared = module_mapped("libqshape_filters.so");
  if (shared) {
    CHECK_FALSE(module_mapped("libqshape_fit_ceres"));
    CHECK_FALSE(module_mapped("libglog"));
  }

  // H(z) = 0.5 z^-1 (1 + 0.4 z^-1) / (1 - 1.2 z^-1 + 0.5 z^-2), sampled exactly.
  const Polynomial num{0.5, 0.2};
  const Polynomial den{1.0, -1.2, 0.5};
  const double ts = 1e-4;
  FrequencyResponseData data;
  data.sample_time = ts;
  data.frequency_hz = linear_grid(10.0, 0.45 / ts, 200);
  data.response =
      frequency_response_hz(TransferFunction(num.shifted(1), den, ts), data.frequency_hz);
  FitOptions options;
  options.numerator_degree = 1;
  options.denominator_degree = 2;
  options.delay = 1;
  const FitResult fit = fit_frequency_response(data, options);
  INFO(fit.ceres_brief_report);
  CHECK(fit.status == FitStatus::converged);
  CHECK(fit.ceres_brief_report.find("Ceres Solver Report") != std::string::npos);
  for (int k = 0; k < 3; ++k) CHECK(fit.denominator[k] == Approx(den[k]).margin(1e-8));
  for (int k = 0; k < 2; ++k) CHECK(fit.numerator[k] == Approx(num[k]).margin(1e-8));

  if (shared) {
    CHECK(module_mapped("libqshape_fit_ceres"));
    CHECK(module_mapped("libglog"));
  }
}
