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

std::string optionArgument(const StrategyOption& option, py::handle value) {
  if (!PyUnicode_Check(value.ptr())) {
    throw py::type_error(std::string(option.key) + ": expected a string (" + option.valueList() +
                         ")");
  }
  return option.parse(value.cast<std::string>());
}

}  // namespace tie::python
