// qshape.ddob_analysis: the loop with decoupled disturbance observers of the paper (Sec. 3) on a
// frequency grid: S, T and L from the closed forms, Theorem 1's nominal stability and the mu of
// Theorem 2, all from the library's dob/ functions.
#include <string>
#include <utility>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "bindings.hpp"
#include "qshape/filters/dob/closed_loop.hpp"
#include "qshape/filters/dob/nominal_stability.hpp"
#include "qshape/filters/dob/robust_stability.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::python {
namespace {

using filters::TransferFunction;

const char* const kDdobDoc =
    R"doc(ddob_analysis(plant, controller, q, m, hz, channel=2, nominal=None, weights=None) -> dict

The dual-input loop y = P1 u1 + P2 u2 + d with baseline controller u_i = -C_i y and a
decoupled disturbance observer (paper Figs. 1-2) on `channel` (1, 2 or "both").
plant, controller: pairs (P1, P2), (C1, C2) of TransferFunction.  q, m: the observer's Q
filter and delay (pairs (Q1, Q2), (m1, m2) for "both").  nominal: the models (P1^, P2^)
inside the observers (default: the plant).  hz: frequency grid in Hz.
weights: optional (W1, W2) of the multiplicative uncertainty P_i (1 + W_i Delta_i).
Returns hz, sensitivity S = y/d, complementary T, loop L (complex arrays, true plant),
stability (Theorem 1 and the implemented loop: verdict, messages, spectral_radius) and, with
weights, mu (Theorem 2's structured singular value on the grid), mu_peak, mu_peak_hz.)doc";

TransferFunction transfer_function(py::handle value, const std::string& name) {
  try {
    return py::cast<TransferFunction>(value);
  } catch (const py::cast_error&) {
    throw py::value_error(name + ": expected a qshape.TransferFunction");
  }
}

std::pair<py::object, py::object> pair_of(py::handle value, const std::string& name) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != 2)
    throw py::value_error(name + ": expected a pair");
  const auto s = py::reinterpret_borrow<py::sequence>(value);
  return {s[0], s[1]};
}

std::pair<TransferFunction, TransferFunction> transfer_pair(py::handle value,
                                                            const std::string& name) {
  const auto [a, b] = pair_of(value, name);
  return {transfer_function(a, name + "[0]"), transfer_function(b, name + "[1]")};
}

filters::Ddob make_ddob(py::handle channel, py::handle q, py::handle m,
                        const std::pair<TransferFunction, TransferFunction>& nominal) {
  if (py::isinstance<py::str>(channel)) {
    if (py::cast<std::string>(channel) != "both")
      throw py::value_error("channel: expected 1, 2 or 'both'");
    const auto [q1, q2] = transfer_pair(q, "q");
    const auto [m1, m2] = pair_of(m, "m");
    return filters::Ddob::on_both({nominal.first, integer(m1, "m[0]"), q1},
                                  {nominal.second, integer(m2, "m[1]"), q2});
  }
  const int c = integer(channel, "channel");
  const filters::DdobChannel observer{c == 1 ? nominal.first : nominal.second, integer(m, "m"),
                                      transfer_function(q, "q")};
  if (c == 1) return filters::Ddob::on_channel1(observer, nominal.second);
  if (c == 2) return filters::Ddob::on_channel2(nominal.first, observer);
  throw py::value_error("channel: expected 1, 2 or 'both'");
}

py::dict ddob_analysis(py::handle plant_arg, py::handle controller_arg, py::handle q, py::handle m,
                       py::handle hz_arg, py::handle channel, py::handle nominal_arg,
                       py::handle weights_arg) {
  const auto [p1, p2] = transfer_pair(plant_arg, "plant");
  const auto [c1, c2] = transfer_pair(controller_arg, "controller");
  const auto nominal =
      nominal_arg.is_none() ? std::make_pair(p1, p2) : transfer_pair(nominal_arg, "nominal");
  const filters::Ddob ddob = make_ddob(channel, q, m, nominal);
  const filters::DisoPlant plant{p1, p2};
  const filters::DisoController controller{c1, c2};
  filters::require_consistent_sample_times(plant, controller, ddob);
  const Eigen::VectorXd hz = real_vector(hz_arg, "hz");
  if (hz.size() == 0) throw py::value_error("hz: needs at least one frequency");
  const double ts = ddob.sample_time();
  if ((hz.array() < 0.0).any() || (hz.array() > 0.5 / ts).any())
    throw py::value_error("hz: frequencies must lie in [0, fs/2]");
  const Eigen::VectorXd w = filters::hz_to_rad_per_sample(hz, ts);

  py::dict out;
  out["hz"] = hz;
  {
    filters::DdobLoopResponse response;
    filters::NominalStabilityReport stability;
    {
      py::gil_scoped_release release;
      response = filters::ddob_loop_response(plant, controller, ddob, w);
      stability = filters::analyze_nominal_stability(plant, controller, ddob);
    }
    out["sensitivity"] = response.sensitivity;
    out["complementary"] = response.complementary;
    out["loop"] = response.loop;
    py::dict s;
    s["verdict"] = filters::to_string(stability.verdict);
    s["messages"] = stability.messages;
    s["spectral_radius"] = stability.spectral_radius;
    s["closed_loop_poles"] = stability.closed_loop_poles;
    out["stability"] = s;
  }
  if (!weights_arg.is_none()) {
    const auto [w1, w2] = transfer_pair(weights_arg, "weights");
    filters::RobustStabilityCurve curve;
    {
      py::gil_scoped_release release;
      curve = filters::robust_stability_mu(plant, controller, ddob, w1, w2, w);
    }
    out["mu"] = curve.mu;
    out["mu_peak"] = curve.peak;
    out["mu_peak_hz"] = curve.peak_frequency_hz;
  }
  return out;
}

}  // namespace

void register_ddob(py::module_& m) {
  m.def("ddob_analysis", &ddob_analysis, kDdobDoc, py::arg("plant"), py::arg("controller"),
        py::arg("q"), py::arg("m"), py::arg("hz"), py::arg("channel") = 2,
        py::arg("nominal") = py::none(), py::arg("weights") = py::none());
}

}  // namespace qshape::python
