#include "convert.h"

#include <pybind11/numpy.h>

#include <cmath>

#include "gig/error.h"
#include "gig/params.h"

namespace gig::python {

using namespace py::literals;

void BadValue(const std::string& message) { throw py::value_error(message); }

py::object ToPython(const Json& json) {
  // nlohmann writes doubles so that they read back the same: exact.
  return py::module_::import("json").attr("loads")(json.dump());
}

namespace {

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

bool IsNumpy(py::handle value, const char* type) {
  const py::module_ numpy = py::module_::import("numpy");
  return py::isinstance(value, numpy.attr(type));
}

}  // namespace

Json FromPython(py::handle value, const std::string& path) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value) || IsNumpy(value, "bool_")) return value.cast<bool>();
  if (py::isinstance<py::int_>(value) || IsNumpy(value, "integer")) {
    try {
      return value.cast<long long>();
    } catch (const py::cast_error&) {
      throw ConfigError(path, "the integer " + py::str(value).cast<std::string>() +
                                  " does not fit in 64 bits");
    }
  }
  if (py::isinstance<py::float_>(value) || IsNumpy(value, "floating")) {
    const double x = value.cast<double>();
    if (!std::isfinite(x))
      throw ConfigError(path, "expected a finite number, got " + py::repr(value).cast<std::string>());
    return x;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (IsNumpy(value, "ndarray")) return FromPython(value.attr("tolist")(), path);
  if (py::isinstance<py::dict>(value)) {
    Json out = Json::object();
    for (auto item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first))
        throw ConfigError(path, "keys must be strings, got " + py::repr(item.first).cast<std::string>());
      const std::string key = item.first.cast<std::string>();
      out[key] = FromPython(item.second, JoinPath(path, key));
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Json out = Json::array();
    int i = 0;
    for (auto item : value) out.push_back(FromPython(item, JoinPath(path, i++)));
    return out;
  }
  throw ConfigError(path, "expected a dict, list, str, number, bool or None, got a " + TypeName(value));
}

namespace {

py::array_t<double> AsDoubles(py::handle value, const std::string& what) {
  py::object array;
  try {
    array = py::module_::import("numpy").attr("asarray")(value, "dtype"_a = "float64");
  } catch (const py::error_already_set&) {
    BadValue(what + ": expected an array of numbers, got " + py::repr(value).cast<std::string>().substr(0, 80));
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
}

void RequireFinite(const double* data, long count, const std::string& what) {
  for (long k = 0; k < count; ++k)
    if (!std::isfinite(data[k])) BadValue(what + ": every number must be finite (entry " + std::to_string(k) + " is not)");
}

}  // namespace

Eigen::MatrixXd FiniteMatrix(py::handle value, const std::string& what, long rows,
                             const std::vector<long>& columns) {
  const py::array_t<double> a = AsDoubles(value, what);
  std::string allowed;
  for (long c : columns) allowed += (allowed.empty() ? "" : " or ") + std::to_string(c);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) ||
      std::find(columns.begin(), columns.end(), a.shape(1)) == columns.end()) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    BadValue(what + ": expected an array of shape (" + (rows >= 0 ? std::to_string(rows) : "n") + ", " +
             allowed + "), got shape " + shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  RequireFinite(a.data(), static_cast<long>(a.size()), what);
  Eigen::MatrixXd m(a.shape(0), a.shape(1));
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) m(i, j) = a.at(i, j);
  return m;
}

Eigen::VectorXd FiniteVector(py::handle value, const std::string& what, long size) {
  const py::array_t<double> a = AsDoubles(value, what);
  if (a.ndim() != 1 || (size >= 0 && a.shape(0) != size))
    BadValue(what + ": expected a 1-D array of " + (size >= 0 ? std::to_string(size) : "n") +
             " numbers, got " + std::to_string(a.ndim()) + " dimensions of " + std::to_string(a.size()) + " numbers");
  RequireFinite(a.data(), static_cast<long>(a.size()), what);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

}  // namespace gig::python
