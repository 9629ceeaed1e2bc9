// The `details` a plugin's method returns ({"move": ..., "details": {...}}),
// recorded in run.json: JSON data only, checked key by key, so that a NaN or
// an object is reported at its key ("details.gap") rather than as a parser's
// complaint. Needs the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "gig/game.h"

namespace gig::python {

namespace py = pybind11;

// `who`: the method ("python:m.C.update"), named in the gig::Error thrown for
// details that are not JSON data.
Json DetailsOf(py::handle details, const std::string& who);

}  // namespace gig::python
