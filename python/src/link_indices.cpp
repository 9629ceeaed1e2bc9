#include "link_indices.h"

#include <climits>

namespace gig::python {

namespace {

bool IsNumpyInstance(py::handle value, const char* type) {
  return py::isinstance(value, py::module_::import("numpy").attr(type));
}

[[noreturn]] void Refuse(const std::string& message) { throw py::value_error(message); }

std::string Range(long links) { return "[0, " + std::to_string(links) + ")"; }

}  // namespace

bool IsBool(py::handle value) { return py::isinstance<py::bool_>(value) || IsNumpyInstance(value, "bool_"); }

std::optional<long long> IntegerOf(py::handle value) {
  if (IsBool(value)) return std::nullopt;
  if (!py::isinstance<py::int_>(value) && !IsNumpyInstance(value, "integer")) return std::nullopt;
  const py::int_ number(py::reinterpret_borrow<py::object>(value));
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
  if (overflow != 0) return overflow > 0 ? LLONG_MAX : LLONG_MIN;
  return x;
}

std::string ShortRepr(py::handle value) {
  std::string text = py::repr(value).cast<std::string>();
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

std::optional<std::vector<bool>> MaskOf(py::handle value, const std::string& what, long links) {
  std::vector<bool> flags;
  if (IsNumpyInstance(value, "ndarray")) {
    if (py::str(value.attr("dtype").attr("kind")).cast<std::string>() != "b") return std::nullopt;
    if (py::len(value.attr("shape")) != 1)
      Refuse(what + ": a mask is a 1-D array of " + std::to_string(links) + " bools, one per link");
    for (auto flag : value) flags.push_back(flag.cast<bool>());
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    if (py::len(value) == 0) return std::nullopt;  // no indices
    for (auto item : value) {
      if (!IsBool(item)) return std::nullopt;  // LinkIndices names the bool among the others
      flags.push_back(item.cast<bool>());
    }
  } else {
    return std::nullopt;
  }
  if (static_cast<long>(flags.size()) != links)
    Refuse(what + ": a mask of " + std::to_string(flags.size()) + " bools, but there are " +
           std::to_string(links) + " links (a mask has one bool per link; link indices are integers)");
  return flags;
}

std::vector<int> LinkIndices(py::handle value, const std::string& what, long links) {
  std::vector<int> out;
  if (const auto mask = MaskOf(value, what, links)) {
    for (long k = 0; k < links; ++k)
      if ((*mask)[k]) out.push_back(static_cast<int>(k));
    return out;
  }
  if (IsBool(value) || py::isinstance<py::str>(value) || !py::isinstance<py::iterable>(value))
    Refuse(what + ": expected link indices (integers in " + Range(links) + ") or a mask of " +
           std::to_string(links) + " bools, got " + ShortRepr(value));
  if (IsNumpyInstance(value, "ndarray") && py::len(value.attr("shape")) != 1 && py::int_(value.attr("size")).cast<long>() != 0)
    Refuse(what + ": expected a 1-D list of link indices");
  long k = 0;
  for (auto item : value) {
    const std::string entry = what + "[" + std::to_string(k++) + "]";
    if (IsBool(item))
      Refuse(entry + ": " + ShortRepr(item) + " is a bool among link indices; give integers, or a mask of " +
             std::to_string(links) + " bools");
    const std::optional<long long> index = IntegerOf(item);
    if (!index)
      Refuse(entry + ": expected an integer link index in " + Range(links) + ", got " + ShortRepr(item) +
             " (" + py::str(py::type::handle_of(item).attr("__name__")).cast<std::string>() + ")");
    if (*index < 0 || *index >= links)
      Refuse(entry + ": link index " + py::str(item).cast<std::string>() + " is out of range " + Range(links));
    out.push_back(static_cast<int>(*index));
  }
  return out;
}

}  // namespace gig::python
