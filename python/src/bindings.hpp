#pragma once
// The parts of the `qshape` Python module, each registered by its own file (module.cpp calls
// them in this order: the TransferFunction class first, since the others return it).
#include <pybind11/pybind11.h>

namespace qshape::python {

void register_systems(pybind11::module_& m);  // systems_binding.cpp: TransferFunction
void register_solve(pybind11::module_& m);    // solve_binding.cpp: solve, SolveResult
void register_qfilter(pybind11::module_& m);  // qfilter_binding.cpp: design_qfilter
void register_fit(pybind11::module_& m);      // fit_binding.cpp: fit
void register_ddob(pybind11::module_& m);     // ddob_binding.cpp: ddob_analysis

}  // namespace qshape::python
