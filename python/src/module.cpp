// The `qshape` Python module. The libraries' std::invalid_argument (bad input, with the field
// named) reaches Python as ValueError through pybind11's standard exception translation.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "qshape/filters/version.hpp"

PYBIND11_MODULE(qshape, m) {
  m.doc() =
      "qshape: a conic interior-point solver (solve) and optimal Q-filter / disturbance-observer "
      "design (design_qfilter, TransferFunction, fit, ddob_analysis). Bad input raises ValueError "
      "naming the argument.";
  m.attr("__version__") = qshape::version();
  qshape::python::register_systems(m);
  qshape::python::register_solve(m);
  qshape::python::register_qfilter(m);
  qshape::python::register_fit(m);
  qshape::python::register_ddob(m);
}
