#include "returned_items.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <optional>

#include "gig/error.h"
#include "link_indices.h"

namespace gig::python {

namespace {

// The model link a returned item names: an index, or a pair of robot ids.
int LinkOf(const mas::Model& model, py::handle item, const std::string& who) {
  const auto links = static_cast<long>(model.links().size());
  const std::string got = who + " returned " + ShortRepr(item) + " in its cut: ";
  const std::string form = "a cut item is a link index (an integer) or a pair of robot ids";
  if (IsBool(item)) throw Error(got + "a bool is not a link index (" + form + "; or return a mask of " +
                                std::to_string(links) + " bools as the whole cut)");
  if (const std::optional<long long> k = IntegerOf(item)) {
    if (*k < 0 || *k >= links)
      throw Error(got + "link index " + py::str(item).cast<std::string>() + " is out of range [0, " +
                  std::to_string(links) + ")");
    return static_cast<int>(*k);
  }
  if (py::isinstance<py::float_>(item) || py::isinstance(item, py::module_::import("numpy").attr("floating"))) {
    const double x = item.cast<double>();
    throw Error(got + (std::isnan(x) ? "NaN is not a link index" : "a float is not a link index") + " (" + form + ")");
  }
  if (py::isinstance<py::str>(item)) throw Error(got + form + ", not a string");
  if (!py::hasattr(item, "__len__") || !py::isinstance<py::iterable>(item) || py::len(item) != 2)
    throw Error(got + form);
  std::vector<int> robots;
  for (auto id : item) {
    const std::string text = py::str(id).cast<std::string>();
    const int r = model.FindRobot(text);
    if (r < 0) throw Error(who + ": no robot '" + text + "'");
    robots.push_back(r);
  }
  const int k = model.FindLink(robots[0], robots[1]);
  if (k < 0) throw Error(who + ": robots " + py::str(item).cast<std::string>() + " are not linked");
  return k;
}

// The model robot a returned item names: an index or an id.
int RobotOf(const mas::Model& model, py::handle item, const std::string& who) {
  const std::string got = who + " returned " + ShortRepr(item) + " among its robots: ";
  const std::string form = "a robot is an index (an integer) or an id (e.g. '" + model.robot_ids()[0] + "')";
  if (IsBool(item)) throw Error(got + "a bool is not a robot (" + form + ")");
  if (const std::optional<long long> r = IntegerOf(item)) {
    if (*r < 0 || *r >= model.num_robots())
      throw Error(got + "robot index " + py::str(item).cast<std::string>() + " is out of range [0, " +
                  std::to_string(model.num_robots()) + ")");
    return static_cast<int>(*r);
  }
  if (py::isinstance<py::str>(item)) {
    const std::string id = item.cast<std::string>();
    const int r = model.FindRobot(id);
    if (r < 0) throw Error(got + "no robot '" + id + "'");
    return r;
  }
  throw Error(got + form);
}

}  // namespace

// The cut returned: a mask of the model's links, or its items (LinkOf).
std::vector<int> CutOf(const mas::Model& model, py::handle items, const std::string& who) {
  const auto links = static_cast<long>(model.links().size());
  std::vector<int> cut;
  try {
    if (const auto mask = MaskOf(items, who + " returned a cut", links)) {
      for (long k = 0; k < links; ++k)
        if ((*mask)[k]) cut.push_back(static_cast<int>(k));
      return cut;
    }
  } catch (const py::value_error& e) {
    throw Error(std::string(e.what()));
  }
  if (IsBool(items) || py::isinstance<py::str>(items) || !py::isinstance<py::iterable>(items))
    throw Error(who + " returned " + ShortRepr(items) + ": expected a cut (link indices, robot-id pairs or "
                "a mask of " + std::to_string(links) + " bools) or a dict {\"cut\": ..., \"details\": {...}}");
  for (auto item : items) cut.push_back(LinkOf(model, item, who));
  return cut;
}


std::vector<int> RobotsOf(const mas::Model& model, py::handle items, const std::string& who) {
  if (IsBool(items) || py::isinstance<py::str>(items) || !py::isinstance<py::iterable>(items))
    throw Error(who + " returned " + ShortRepr(items) + " as its robots: expected a list of robot "
                "indices or ids");
  std::vector<int> robots;
  for (auto item : items) robots.push_back(RobotOf(model, item, who));
  return robots;
}

}  // namespace gig::python
