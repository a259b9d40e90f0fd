#pragma once
// Conversion of Python arguments to the libraries' types. Every check names the argument: a bad
// value raises ValueError "<name>: ..." (py::value_error), so no malformed input reaches the
// libraries, whose own std::invalid_argument pybind11 also raises as ValueError.
#include <string>

#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include "qshape/solver/problem.hpp"

namespace qshape::python {

namespace py = pybind11;

// A 1-D array of real numbers (list, tuple, ndarray of bool, int or float), all finite.
// expected_size >= 0 also checks the length.
Eigen::VectorXd real_vector(py::handle value, const std::string& name,
                            Eigen::Index expected_size = -1);

// A 1-D array of real or complex numbers, all finite.
Eigen::VectorXcd complex_vector(py::handle value, const std::string& name,
                                Eigen::Index expected_size = -1);

// A real matrix given as any scipy.sparse matrix or array (any format; duplicates are summed as
// scipy does) or as anything numpy.asarray turns into a 2-D real array. Entries must be finite;
// explicit zeros are dropped, so dense and sparse input give the same matrix. rows / cols >= 0
// check the shape.
solver::SparseMatrix real_matrix(py::handle value, const std::string& name, Eigen::Index rows,
                                 Eigen::Index cols);

// A finite real number (Python int or float, numpy scalar; not bool).
double real_number(py::handle value, const std::string& name);

// A whole number that fits an int (Python int or numpy integer; not bool or float).
int integer(py::handle value, const std::string& name);

// A Python bool (or numpy bool).
bool boolean(py::handle value, const std::string& name);

// A str.
std::string text(py::handle value, const std::string& name);

// "(3, 4)" for an ndarray's shape, for messages.
std::string shape_text(const py::handle& array);

}  // namespace qshape::python
