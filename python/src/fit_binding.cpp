// qshape.fit: the reduced-order discrete model fit z^-m N/D of filters/fit/model_fit.hpp on
// numpy frequency-response data.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "bindings.hpp"
#include "qshape/filters/fit/model_fit.hpp"

namespace qshape::python {
namespace {

namespace fit = filters::fit;

const char* const kFitDoc =
    R"doc(fit(freq_hz, response, fs, num_order, den_order, delay=0, max_delay=4,
    integrators=0, band=None, weighting="relative", seed=1) -> dict

Fits z^-m N(z^-1)/D(z^-1) (D[0] = 1, deg N = num_order, deg D = den_order, stable poles) to
the complex frequency response `response` at `freq_hz` (strictly increasing, <= fs/2) by
Levenberg-Marquardt from several starts (the `qshape fit` command's library call).
delay: m, or "auto" to search m in [0, max_delay].  integrators: poles fixed at z = 1.
band: (lo_hz, hi_hz) of the fitted points.  weighting: "relative" or "absolute".
Returns model (a TransferFunction with the delay), numerator, denominator, delay, status
("converged", "iteration_limit", "failed"), max_relative_error over the band, initial_cost,
final_cost, starts_at_best, best_start, warning and the Ceres report.)doc";

py::dict fit_response(py::handle freq_hz, py::handle response, py::handle fs_arg,
                      py::handle num_order, py::handle den_order, py::handle delay,
                      py::handle max_delay, py::handle integrators, py::handle band,
                      const std::string& weighting, py::handle seed) {
  const double fs = real_number(fs_arg, "fs");
  if (!(fs > 0.0)) throw py::value_error("fs: must be > 0");
  fit::FrequencyResponseData data;
  data.frequency_hz = real_vector(freq_hz, "freq_hz");
  data.response = complex_vector(response, "response", data.frequency_hz.size());
  data.sample_time = 1.0 / fs;
  try {
    data.validate();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("freq_hz/response: ") + e.what());
  }
  fit::FitOptions options;
  options.numerator_degree = integer(num_order, "num_order");
  options.denominator_degree = integer(den_order, "den_order");
  if (py::isinstance<py::str>(delay)) {
    if (py::cast<std::string>(delay) != "auto")
      throw py::value_error("delay: expected an integer or 'auto'");
    options.delay_mode = fit::DelayMode::search;
    options.max_delay = integer(max_delay, "max_delay");
  } else {
    options.delay = integer(delay, "delay");
  }
  options.integrators = integer(integrators, "integrators");
  if (!band.is_none()) {
    const Eigen::VectorXd b = real_vector(band, "band", 2);
    options.band_low_hz = b(0);
    options.band_high_hz = b(1);
  }
  if (weighting == "absolute") {
    options.weighting = fit::Weighting::absolute;
  } else if (weighting != "relative") {
    throw py::value_error("weighting: expected 'relative' or 'absolute', got '" + weighting + "'");
  }
  const int seed_value = integer(seed, "seed");
  if (seed_value < 0) throw py::value_error("seed: must be >= 0");
  options.seed = static_cast<std::uint64_t>(seed_value);
  options.validate();  // std::invalid_argument naming the field -> ValueError

  fit::FitResult r;
  {
    py::gil_scoped_release release;
    r = fit::fit_frequency_response(data, options);
  }
  py::dict out;
  out["model"] = r.model();
  out["numerator"] = r.numerator.to_vector();
  out["denominator"] = r.denominator.to_vector();
  out["delay"] = r.delay;
  out["status"] = std::string(fit::to_string(r.status));
  out["max_relative_error"] = r.max_relative_error;
  out["initial_cost"] = r.initial_cost;
  out["final_cost"] = r.final_cost;
  out["points_in_band"] = r.points_in_band;
  out["starts_at_best"] = r.starts_at_best;
  out["best_start"] = r.best_start;
  out["warning"] = r.warning;
  out["report"] = r.ceres_brief_report;
  return out;
}

}  // namespace

void register_fit(py::module_& m) {
  m.def("fit", &fit_response, kFitDoc, py::arg("freq_hz"), py::arg("response"), py::arg("fs"),
        py::arg("num_order"), py::arg("den_order"), py::arg("delay") = 0, py::arg("max_delay") = 4,
        py::arg("integrators") = 0, py::arg("band") = py::none(), py::arg("weighting") = "relative",
        py::arg("seed") = 1);
}

}  // namespace qshape::python
