#pragma once
// Arrays and checked arguments shared by the bindings. Arrays handed to Python are float64 (or
// bool / integer) and C-contiguous; arguments are checked here with messages naming the Python
// argument ("cost: must be > 0 and finite, got -1"), raised as ValueError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tie/engine/limits.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::python {

namespace py = pybind11;

// What array arguments are converted to: float64, C-contiguous; an array that already is one is
// used in place (no copy).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> toArray(const Eigen::VectorXd& v);
py::array_t<double> toArray(const Eigen::MatrixXd& m);  // C order: row i is m.row(i)
// rows.size() x width, row i = rows[i].
py::array_t<double> rowsToArray(const std::vector<Eigen::VectorXd>& rows, Eigen::Index width);

// An integer argument (a Python int or anything with __index__, e.g. numpy.int64) in
// [min, max]; ValueError "<name>: must be an integer from <min> to <max>, got <value>" (">= min"
// when max is INT_MAX or more, no practical bound), TypeError for a non-integer.
std::int64_t intArgument(py::handle value, const char* name, std::int64_t min, std::int64_t max);
// An integer argument within a row of the limits table (tie/engine/limits.hpp): ValueError
// "<name>: must be an integer from <min> to <max>, got <value>", TypeError for a non-integer.
std::int64_t intArgument(py::handle value, const char* name, const IntegerLimit& limit);
// intArgument's max for an argument with no upper bound of its own.
inline constexpr std::int64_t kNoMaximum = std::numeric_limits<std::int64_t>::max();
std::uint64_t seedArgument(py::handle value);  // "seed": a non-negative 64-bit integer
// A best cost T: finite and > 0 ("<name>: must be > 0 and finite, got <v>").
double costArgument(double value, const char* name);
// The name of a value's type ("str", "ndarray"), for TypeError messages.
std::string typeName(py::handle value);
// A number (a Python int or float, a numpy scalar: anything with __float__ or __index__ but a
// string); TypeError "<name>: expected a number, got <type>".
double numberArgument(py::handle value, const char* name);
// An array of numbers as float64, C-contiguous (a list, a tuple, an array of any integer, float
// or bool dtype; one already float64 and C-contiguous is used in place); TypeError "<name>:
// expected an array of numbers, got <what>" for anything else (strings, objects, ragged lists).
DoubleArray arrayArgument(py::handle value, const char* name);

// A registry option's value given as a Python string (StrategyOption::parse: ValueError "<key>:
// unknown value ..."), TypeError for a non-string.
std::string optionArgument(const StrategyOption& option, py::handle value);

// InputError with this text (a ValueError in Python).
[[noreturn]] void fail(const std::string& message);

}  // namespace tie::python
