#include "argument_checks.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <pybind11/numpy.h>

namespace qshape::python {
namespace {

py::module_ numpy() {
  return py::module_::import("numpy");
}

bool is_boolean(py::handle value) {
  return py::isinstance<py::bool_>(value) || py::isinstance(value, numpy().attr("bool_"));
}

// numpy.asarray(value), refused unless its dtype kind is one of `kinds` ("biuf" real, "biufc"
// complex): object, string and datetime arrays never reach a cast.
py::array numeric_array(py::handle value, const std::string& name, const char* kinds) {
  if (value.is_none()) throw py::value_error(name + ": expected an array of numbers, got None");
  py::object array;
  try {
    array = numpy().attr("asarray")(value);
  } catch (py::error_already_set& e) {
    throw py::value_error(name + ": not an array of numbers (" + std::string(e.what()) + ")");
  }
  const std::string kind = py::str(array.attr("dtype").attr("kind"));
  if (kind.size() != 1 || std::string(kinds).find(kind[0]) == std::string::npos)
    throw py::value_error(
        name + ": expected " +
        (std::string(kinds).find('c') != std::string::npos ? "real or complex" : "real") +
        " numbers, got dtype " + std::string(py::str(array.attr("dtype"))));
  return array;
}

void require_length(const std::string& name, Eigen::Index size, Eigen::Index expected) {
  if (expected >= 0 && size != expected)
    throw py::value_error(name + ": expected " + std::to_string(expected) + " entries, got " +
                          std::to_string(size));
}

void require_int_range(const std::string& name, Eigen::Index rows, Eigen::Index cols) {
  constexpr Eigen::Index limit = std::numeric_limits<int>::max();
  if (rows > limit || cols > limit)
    throw py::value_error(name + ": too large for qshape's int-indexed sparse matrices");
}

void require_shape(const std::string& name, Eigen::Index rows, Eigen::Index cols,
                   Eigen::Index expected_rows, Eigen::Index expected_cols) {
  if ((expected_rows >= 0 && rows != expected_rows) ||
      (expected_cols >= 0 && cols != expected_cols))
    throw py::value_error(name + ": expected shape (" +
                          (expected_rows >= 0 ? std::to_string(expected_rows) : "*") + ", " +
                          (expected_cols >= 0 ? std::to_string(expected_cols) : "*") + "), got (" +
                          std::to_string(rows) + ", " + std::to_string(cols) + ")");
  require_int_range(name, rows, cols);
}

solver::SparseMatrix from_triplets(Eigen::Index rows, Eigen::Index cols,
                                   const std::vector<Eigen::Triplet<double, int>>& triplets) {
  solver::SparseMatrix matrix(rows, cols);
  matrix.setFromTriplets(triplets.begin(), triplets.end());  // sums duplicates, as scipy does
  matrix.prune(0.0);  // exact zeros (explicit, or duplicates that cancel) are not structure
  matrix.makeCompressed();
  return matrix;
}

solver::SparseMatrix scipy_sparse_matrix(py::handle value, const std::string& name,
                                         Eigen::Index expected_rows, Eigen::Index expected_cols) {
  py::object coo;
  try {
    coo = value.attr("tocoo")();
  } catch (py::error_already_set& e) {
    throw py::value_error(name + ": cannot convert the sparse matrix (" + std::string(e.what()) +
                          ")");
  }
  const py::tuple shape = coo.attr("shape");
  if (shape.size() != 2) throw py::value_error(name + ": expected a 2-D sparse matrix");
  const auto rows = py::cast<Eigen::Index>(shape[0]), cols = py::cast<Eigen::Index>(shape[1]);
  require_shape(name, rows, cols, expected_rows, expected_cols);
  const py::array data_array = numeric_array(coo.attr("data"), name + ".data", "biuf");
  const auto data = py::array_t<double, py::array::c_style | py::array::forcecast>(data_array);
  const auto row = py::array_t<long long, py::array::c_style | py::array::forcecast>(
      numpy().attr("asarray")(coo.attr("row")));
  const auto col = py::array_t<long long, py::array::c_style | py::array::forcecast>(
      numpy().attr("asarray")(coo.attr("col")));
  if (data.size() != row.size() || data.size() != col.size())
    throw py::value_error(name + ": inconsistent sparse data");
  if (data.size() > std::numeric_limits<int>::max())
    throw py::value_error(name + ": too many stored entries");
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(static_cast<std::size_t>(data.size()));
  for (py::ssize_t k = 0; k < data.size(); ++k) {
    const long long i = row.data()[k], j = col.data()[k];
    const double v = data.data()[k];
    if (i < 0 || i >= rows || j < 0 || j >= cols)
      throw py::value_error(name + ": stored entry " + std::to_string(k) + " lies outside the " +
                            "matrix");
    if (!std::isfinite(v))
      throw py::value_error(name + ": entry (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") is not finite");
    triplets.emplace_back(static_cast<int>(i), static_cast<int>(j), v);
  }
  return from_triplets(rows, cols, triplets);
}

}  // namespace

std::string shape_text(const py::handle& array) {
  return py::str(py::tuple(array.attr("shape")));
}

Eigen::VectorXd real_vector(py::handle value, const std::string& name, Eigen::Index expected_size) {
  const py::array array = numeric_array(value, name, "biuf");
  if (array.ndim() != 1)
    throw py::value_error(name + ": expected a 1-D array, got shape " + shape_text(array));
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>(array);
  require_length(name, a.size(), expected_size);
  Eigen::VectorXd v(a.size());
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a.data()[i]))
      throw py::value_error(name + ": entry " + std::to_string(i) + " is not finite");
    v(i) = a.data()[i];
  }
  return v;
}

Eigen::VectorXcd complex_vector(py::handle value, const std::string& name,
                                Eigen::Index expected_size) {
  const py::array array = numeric_array(value, name, "biufc");
  if (array.ndim() != 1)
    throw py::value_error(name + ": expected a 1-D array, got shape " + shape_text(array));
  const auto a =
      py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>(array);
  require_length(name, a.size(), expected_size);
  Eigen::VectorXcd v(a.size());
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    const std::complex<double> x = a.data()[i];
    if (!std::isfinite(x.real()) || !std::isfinite(x.imag()))
      throw py::value_error(name + ": entry " + std::to_string(i) + " is not finite");
    v(i) = x;
  }
  return v;
}

solver::SparseMatrix real_matrix(py::handle value, const std::string& name, Eigen::Index rows,
                                 Eigen::Index cols) {
  if (py::hasattr(value, "tocoo") && py::hasattr(value, "nnz"))
    return scipy_sparse_matrix(value, name, rows, cols);
  const py::array array = numeric_array(value, name, "biuf");
  if (array.ndim() != 2)
    throw py::value_error(name + ": expected a 2-D array or a scipy.sparse matrix, got shape " +
                          shape_text(array));
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>(array);
  const auto view = a.unchecked<2>();
  require_shape(name, view.shape(0), view.shape(1), rows, cols);
  std::vector<Eigen::Triplet<double, int>> triplets;
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    for (py::ssize_t j = 0; j < view.shape(1); ++j) {
      const double v = view(i, j);
      if (!std::isfinite(v))
        throw py::value_error(name + ": entry (" + std::to_string(i) + ", " + std::to_string(j) +
                              ") is not finite");
      if (v != 0.0) triplets.emplace_back(static_cast<int>(i), static_cast<int>(j), v);
    }
  return from_triplets(view.shape(0), view.shape(1), triplets);
}

double real_number(py::handle value, const std::string& name) {
  const py::module_ np = numpy();
  const bool numeric = py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
                       py::isinstance(value, np.attr("integer")) ||
                       py::isinstance(value, np.attr("floating"));
  if (!numeric || is_boolean(value))
    throw py::value_error(name + ": expected a real number, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(name + ": not representable as a double");
  }
  if (!std::isfinite(v)) throw py::value_error(name + ": must be finite, got " + std::to_string(v));
  return v;
}

int integer(py::handle value, const std::string& name) {
  const bool whole =
      py::isinstance<py::int_>(value) || py::isinstance(value, numpy().attr("integer"));
  if (!whole || is_boolean(value))
    throw py::value_error(name + ": expected an integer, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  int overflow = 0;
  const py::int_ as_int(py::reinterpret_borrow<py::object>(value));
  const long long v = PyLong_AsLongLongAndOverflow(as_int.ptr(), &overflow);
  if (overflow != 0 || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw py::value_error(name + ": out of the range of int");
  return static_cast<int>(v);
}

bool boolean(py::handle value, const std::string& name) {
  if (!is_boolean(value))
    throw py::value_error(name + ": expected True or False, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  return py::cast<bool>(py::bool_(py::reinterpret_borrow<py::object>(value)));
}

std::string text(py::handle value, const std::string& name) {
  if (!py::isinstance<py::str>(value))
    throw py::value_error(name + ": expected a string, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  return py::cast<std::string>(value);
}

}  // namespace qshape::python
