// What a Python attacker's best_response returns, read into model indices:
// links (indices, robot-id pairs or a mask of the model's links) and robots
// (indices or ids). A value that is not one is a gig::Error naming the
// method (`who`) and the value. Need the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "gig/mas/model.h"

namespace gig::python {

namespace py = pybind11;

// The links returned: a mask of the model's links, or link items (an index
// or a pair of robot ids each).
std::vector<int> CutOf(const mas::Model& model, py::handle items, const std::string& who);

// The robots returned: a list of robot indices (integers) or ids (strings).
std::vector<int> RobotsOf(const mas::Model& model, py::handle items, const std::string& who);

}  // namespace gig::python
