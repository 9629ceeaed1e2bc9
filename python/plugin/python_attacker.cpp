#include "python_attacker.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "gig/error.h"
#include "gig/mas/network.h"
#include "link_indices.h"
#include "returned_items.h"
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
        // Robots are an action of their own, which this class did not declare.
        if (d.contains("robots"))
          throw Error(who + " returned robots, but its class declares no action_items (a link attacker); "
                      "declare action_items = [\"robots\"] (or [\"links\", \"robots\"]) to remove robots");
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
  // A cut that takes every link of a robot leaves it an isolated vertex (λ₂
  // 0): said, since a class that means to remove robots declares them.
  if (ms) {
    const mas::NetworkOf net = mas::StateNetwork(model(), *ms);
    std::vector<bool> gone = net.removed;
    for (int k : cut) gone[static_cast<std::size_t>(k)] = true;
    Json isolated = Json::array();
    for (int robot : net.alive) {
      bool linked = false;
      for (std::size_t k = 0; k < model().links().size() && !linked; ++k)
        linked = !gone[k] && net.weights(static_cast<Eigen::Index>(k)) > 0 &&
                 (model().links()[k].i == robot || model().links()[k].j == robot);
      if (!linked) isolated.push_back(model().robot_ids()[robot]);
    }
    if (!isolated.empty() && net.alive.size() > 1) {
      r.details["isolated_robots"] = isolated;
      r.details["note"] = "the cut leaves these robots without a link, as isolated vertices (λ₂ 0); "
                          "to remove robots, declare action_items = [\"robots\"] (docs/python.md)";
    }
  }
  return r;
}

}  // namespace gig::python
