// qshape.TransferFunction: the library's SISO discrete-time transfer function N(z^-1)/D(z^-1),
// with its frequency response, poles and zeros, and series/parallel connection by operators.
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "bindings.hpp"
#include "qshape/filters/systems/frequency_response.hpp"
#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::python {
namespace {

using filters::TransferFunction;

std::vector<double> to_std(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

TransferFunction make_transfer_function(py::handle num, py::handle den, py::handle dt) {
  const double ts = real_number(dt, "dt");
  if (!(ts > 0.0)) throw py::value_error("dt: the sample time must be > 0");
  const Eigen::VectorXd n = real_vector(num, "num"), d = real_vector(den, "den");
  if (n.size() == 0) throw py::value_error("num: needs at least one coefficient");
  if (d.size() == 0) throw py::value_error("den: needs at least one coefficient");
  if (d(0) == 0.0) throw py::value_error("den: den[0] must be nonzero (a causal system)");
  return TransferFunction(to_std(n), to_std(d), ts);
}

Eigen::VectorXcd roots_array(const std::vector<std::complex<double>>& roots) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(roots.size()));
  for (std::size_t i = 0; i < roots.size(); ++i) v(static_cast<Eigen::Index>(i)) = roots[i];
  return v;
}

Eigen::VectorXcd freqresp(const TransferFunction& tf, py::handle w, py::handle hz) {
  if (w.is_none() == hz.is_none()) throw py::value_error("freqresp: give exactly one of w and hz");
  if (!w.is_none()) return filters::frequency_response(tf, real_vector(w, "w"));
  const Eigen::VectorXd f = real_vector(hz, "hz");
  return filters::frequency_response_hz(tf, f);
}

std::string repr(const TransferFunction& tf) {
  const auto array = [](const filters::Polynomial& p) {
    return std::string(py::repr(py::cast(p.to_vector())));
  };
  return "TransferFunction(num=" + array(tf.numerator()) + ", den=" + array(tf.denominator()) +
         ", dt=" + std::string(py::repr(py::float_(tf.sample_time()))) + ")";
}

}  // namespace

void register_systems(py::module_& m) {
  py::class_<TransferFunction>(
      m, "TransferFunction",
      "H(z^-1) = N(z^-1)/D(z^-1) sampled every dt seconds. Coefficients are in ASCENDING powers "
      "of z^-1: num = [b0, b1, ...] is b0 + b1 z^-1 + ... (the order of scipy.signal.freqz's b "
      "and a). a * b is the series connection, a + b and a - b the parallel ones; sample times "
      "must agree.")
      .def(py::init(&make_transfer_function), py::arg("num"), py::arg("den"), py::arg("dt"))
      .def_property_readonly(
          "num", [](const TransferFunction& tf) { return tf.numerator().to_vector(); },
          "numerator coefficients, ascending powers of z^-1")
      .def_property_readonly(
          "den", [](const TransferFunction& tf) { return tf.denominator().to_vector(); },
          "denominator coefficients, ascending powers of z^-1")
      .def_property_readonly("dt", &TransferFunction::sample_time, "sample time in seconds")
      .def("freqresp", &freqresp, py::arg("w") = py::none(), py::kw_only(),
           py::arg("hz") = py::none(),
           "H(e^{j w}) at w in rad/sample, or (hz=...) at frequencies in Hz; complex array")
      .def(
          "poles", [](const TransferFunction& tf) { return roots_array(tf.poles()); },
          "poles in the z-plane (complex array)")
      .def(
          "zeros", [](const TransferFunction& tf) { return roots_array(tf.zeros()); },
          "zeros in the z-plane (complex array)")
      .def("is_stable", &TransferFunction::is_stable, py::arg("margin") = 0.0,
           "all poles inside |z| < 1 - margin")
      .def("dc_gain", &TransferFunction::dc_gain)
      .def("__mul__", [](const TransferFunction& a,
                         const TransferFunction& b) { return filters::series(b, a); })
      .def("__mul__", [](const TransferFunction& a, double k) { return k * a; })
      .def("__rmul__", [](const TransferFunction& a, double k) { return k * a; })
      .def("__add__", [](const TransferFunction& a,
                         const TransferFunction& b) { return filters::parallel(a, b); })
      .def("__sub__", [](const TransferFunction& a, const TransferFunction& b) { return a - b; })
      .def("__repr__", &repr);
}

}  // namespace qshape::python
