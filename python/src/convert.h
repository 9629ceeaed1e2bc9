// Conversions between Python values and gig's JSON and Eigen types. Every
// Python input is untrusted: shapes, finiteness and types are checked, and
// a bad value is reported with the place it was found (a key path).
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gig/game.h"

namespace gig::python {

namespace py = pybind11;

// A JSON value as Python (dict, list, str, int, float, bool, None).
py::object ToPython(const Json& json);

// A Python value as JSON: dicts with str keys, lists and tuples, str, bool,
// int, finite float, None, and NumPy scalars and arrays (as nested lists).
// Throws ConfigError at `path` (e.g. "game.players[0].max_move") for
// anything else, or a number that is not finite.
Json FromPython(py::handle value, const std::string& path);

// A float array of `rows` × one of `columns` (rows < 0: any), finite; raises
// ValueError naming `what` otherwise.
Eigen::MatrixXd FiniteMatrix(py::handle value, const std::string& what, long rows,
                             const std::vector<long>& columns);
// A 1-D float array of length `size` (< 0: any), finite.
Eigen::VectorXd FiniteVector(py::handle value, const std::string& what, long size);

// Raises ValueError (as pybind11's value_error) with `message`.
[[noreturn]] void BadValue(const std::string& message);

}  // namespace gig::python
