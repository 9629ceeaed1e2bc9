#include "python_attacker.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "gig/error.h"
#include "link_indices.h"
#include "model_dict.h"
#include "returned_details.h"

namespace gig::python {

PythonAttacker::PythonAttacker(std::shared_ptr<const mas::Model> model, int budget,
                               mas::TargetSpec targets, std::shared_ptr<PyRef> instance,
                               std::string name, bool exact)
    : JammingAttacker(std::move(model), budget, std::move(targets)),
      instance_(std::move(instance)),
      name_(std::move(name)),
      exact_(exact) {}

FollowerProperties PythonAttacker::Properties() const {
  FollowerProperties p = JammingAttacker::Properties();
  p.exact = exact_;
  return p;
}

AttackResponse PythonAttacker::BestResponse(const State& state) const {
  const mas::MasState& ms = mas::AsMas(state);
  return Answer(GraphOf(ms), &ms);
}

AttackResponse PythonAttacker::BestResponseOn(const mas::CutGraph& graph) const {
  return Answer(graph, nullptr);
}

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

}  // namespace

AttackResponse PythonAttacker::Answer(const mas::CutGraph& graph, const mas::MasState* ms) const {
  const std::string who = name_ + ".best_response";
  // The candidates as model link indices (the graph may be renumbered).
  std::vector<int> candidates;
  for (int k : graph.candidates) candidates.push_back(graph.model_link.empty() ? k : graph.model_link[k]);
  std::vector<int> cut;
  Json details;
  {
    py::gil_scoped_acquire gil;
    py::object answer;
    try {
      py::dict state = ms ? StateDict(model(), *ms) : py::dict();
      if (!ms) {
        state["positions"] = py::none();
        py::array_t<double> w(graph.weights.size(), graph.weights.data());
        state["weights"] = w;
      }
      state["candidates"] = candidates;
      state["budget"] = budget();
      PythonCall call;
      answer = instance_->get().attr("best_response")(state);
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " raised ");
    }
    try {
      py::object items = answer;
      if (py::isinstance<py::dict>(answer)) {
        const py::dict d = py::reinterpret_borrow<py::dict>(answer);
        items = d.contains("cut") ? py::object(d["cut"]) : py::object(py::none());
        if (d.contains("details")) details = DetailsOf(d["details"], who);
      }
      if (!items.is_none()) cut = CutOf(model(), items, who);
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " returned a value gig cannot read: ");
    }
  }
  std::sort(cut.begin(), cut.end());
  if (std::adjacent_find(cut.begin(), cut.end()) != cut.end())
    throw Error(who + " returned a cut with a link twice");
  if (static_cast<int>(cut.size()) > budget())
    throw Error(who + " returned " + std::to_string(cut.size()) + " links, more than its budget " +
                std::to_string(budget()));
  // In the graph's indices, each a candidate.
  std::vector<int> local;
  for (int k : cut) {
    const auto at = std::find(candidates.begin(), candidates.end(), k);
    if (at == candidates.end())
      throw Error(who + " returned link " + std::to_string(k) + " (" + model().robot_ids()[model().links()[k].i] +
                  "–" + model().robot_ids()[model().links()[k].j] +
                  "), which is not one of its candidates (its targets, not protected, weight > 0)");
    local.push_back(graph.candidates[at - candidates.begin()]);
  }
  mas::CutResult result;
  result.links = local;
  result.value = mas::Lambda2After(graph, local);  // as jamming-exact values its cuts
  result.budget = budget();
  result.candidates = static_cast<int>(graph.candidates.size());
  result.cut_size = static_cast<int>(local.size());
  result.eigen_solves = 1;
  AttackResponse r = Respond(graph, result, name_);
  if (static_cast<int>(local.size()) < std::min<int>(budget(), graph.candidates.size()))
    r.details["cut_below_budget"] = true;
  if (!details.is_null()) r.details["python"] = details;
  return r;
}

}  // namespace gig::python
