// Links named from Python: integers are link indices; a bool array (or a list
// of bools) as long as the list of links is a mask. A bool is never read as
// an index (True would be link 1), so gig's own masks (a state's
// `protected`, `removed`) can be handed back as they are. Shared by the
// module (gig.mas) and the python: plugins.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

namespace gig::python {

namespace py = pybind11;

// Python's bool or NumPy's bool_.
bool IsBool(py::handle value);

// An int or a NumPy integer (never a bool): its value, clamped to the 64-bit
// range (a range check then refuses it, naming the value as Python wrote it).
// nullopt for anything else.
std::optional<long long> IntegerOf(py::handle value);

// A value's repr for a message, at most 80 characters.
std::string ShortRepr(py::handle value);

// A mask of `links` links: a bool NumPy array, or a list or tuple of bools
// only; nullopt when `value` is not one. Raises ValueError naming `what` for a
// mask of another length.
std::optional<std::vector<bool>> MaskOf(py::handle value, const std::string& what, long links);

// Link indices in [0, links), in the order given: a mask (MaskOf) or a list
// or 1-D array of integers. Raises ValueError naming `what` and the entry for
// anything else (a bool among integers, a float, NaN, an index out of range).
std::vector<int> LinkIndices(py::handle value, const std::string& what, long links);

}  // namespace gig::python
