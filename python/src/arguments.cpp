#include "arguments.hpp"

#include <cmath>
#include <limits>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"

namespace tie::python {

py::array_t<double> toArray(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> toArray(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

py::array_t<double> rowsToArray(const std::vector<Eigen::VectorXd>& rows, Eigen::Index width) {
  py::array_t<double> out({static_cast<Eigen::Index>(rows.size()), width});
  double* data = out.mutable_data();
  for (const Eigen::VectorXd& row : rows) data = std::copy(row.data(), row.data() + width, data);
  return out;
}

[[noreturn]] void fail(const std::string& message) {
  throw InputError(message);
}

namespace {

// The exact value of an integer argument, or TypeError.
py::int_ exactInteger(py::handle value, const char* name) {
  if (PyBool_Check(value.ptr()) || PyFloat_Check(value.ptr()) || !PyIndex_Check(value.ptr())) {
    throw py::type_error(std::string(name) + ": expected an integer, got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  return py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
}

}  // namespace

std::int64_t intArgument(py::handle value, const char* name, std::int64_t min, std::int64_t max) {
  const py::int_ exact = exactInteger(value, name);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(exact.ptr(), &overflow);
  if (overflow != 0 || v < min || v > max) {
    const std::string range = max >= std::numeric_limits<int>::max()
                                  ? ">= " + std::to_string(min)
                                  : IntegerLimit{min, max}.rangeText();
    fail(std::string(name) + ": must be an integer " + range + ", got " +
         std::string(py::str(py::handle(exact))));
  }
  return v;
}

std::int64_t intArgument(py::handle value, const char* name, const IntegerLimit& limit) {
  const py::int_ exact = exactInteger(value, name);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(exact.ptr(), &overflow);
  if (overflow != 0 || !limit.contains(v))
    fail(std::string(name) + ": must be an integer " + limit.rangeText() + ", got " +
         std::string(py::str(py::handle(exact))));
  return v;
}

std::uint64_t seedArgument(py::handle value) {
  const py::int_ exact = exactInteger(value, "seed");
  const unsigned long long v = PyLong_AsUnsignedLongLong(exact.ptr());
  if (PyErr_Occurred()) {  // negative or above 2^64 - 1
    PyErr_Clear();
    fail("seed: must be a non-negative 64-bit integer, got " +
         std::string(py::str(py::handle(exact))));
  }
  return v;
}

double costArgument(double value, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    fail(std::string(name) + ": must be > 0 and finite, got " + input::numberText(value));
  }
  return value;
}

std::string typeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

double numberArgument(py::handle value, const char* name) {
  PyObject* v = value.ptr();
  if (PyUnicode_Check(v) || PyBytes_Check(v) || !PyNumber_Check(v) || PyComplex_Check(v))
    throw py::type_error(std::string(name) + ": expected a number, got " + typeName(value));
  const double x = PyFloat_AsDouble(v);
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + ": expected a number, got " + typeName(value));
  }
  return x;
}

DoubleArray arrayArgument(py::handle value, const char* name) {
  const std::string what = std::string(name) + ": expected an array of numbers, got ";
  if (value.is_none() || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()))
    throw py::type_error(what + typeName(value));
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(value);
  } catch (const py::error_already_set&) {  // ragged nesting, objects numpy cannot hold
    throw py::type_error(what + "a " + typeName(value) + " numpy cannot read as one");
  }
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
    throw py::type_error(what + "an array of dtype " + std::string(py::str(a.dtype())));
  return DoubleArray::ensure(a);
}

std::string optionArgument(const StrategyOption& option, py::handle value) {
  if (!PyUnicode_Check(value.ptr())) {
    throw py::type_error(std::string(option.key) + ": expected a string (" + option.valueList() +
                         ")");
  }
  return option.parse(value.cast<std::string>());
}

}  // namespace tie::python
