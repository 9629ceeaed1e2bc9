#include "python_network_attacker.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "cut_search.h"
#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "model_dict.h"
#include "returned_details.h"
#include "returned_items.h"

namespace gig::python {

PythonNetworkAttacker::PythonNetworkAttacker(std::shared_ptr<const mas::Model> model, int budget,
                                             mas::TargetSpec targets, std::set<int> protected_robots,
                                             ActionDeclaration declaration,
                                             std::shared_ptr<PyRef> instance, std::string name,
                                             bool exact)
    : model_(std::move(model)),
      budget_(budget),
      targets_(std::move(targets)),
      protected_robots_(std::move(protected_robots)),
      declaration_(std::move(declaration)),
      instance_(std::move(instance)),
      name_(std::move(name)),
      exact_(exact) {}

FollowerProperties PythonNetworkAttacker::Properties() const {
  FollowerProperties p = Attacker::Properties();
  p.exact = exact_;
  p.action = declaration_;
  return p;
}

PythonNetworkAttacker::Candidates PythonNetworkAttacker::CandidatesAt(const mas::MasState& state) const {
  const mas::NetworkOf net = mas::StateNetwork(*model_, state);
  Candidates c;
  if (mas::DeclaresItem(declaration_, mas::kLinksItem))
    c.links = targets_.Candidates(*model_, net.weights, net.is_protected);
  if (mas::DeclaresItem(declaration_, mas::kRobotsItem))
    for (int r : net.alive)
      if (!protected_robots_.count(r)) c.robots.push_back(r);
  return c;
}

std::shared_ptr<const mas::NetworkAttack> PythonNetworkAttacker::MakeAttack(std::vector<int> links,
                                                                           std::vector<int> robots) const {
  std::sort(links.begin(), links.end());
  std::sort(robots.begin(), robots.end());
  Json names = Json::array();
  for (int k : links)
    names.push_back({model_->robot_ids()[model_->links()[k].i], model_->robot_ids()[model_->links()[k].j]});
  if (robots.empty()) return std::make_shared<mas::LinkCut>(links, names);
  Json ids = Json::array();
  for (int r : robots) ids.push_back(model_->robot_ids()[r]);
  return std::make_shared<mas::NetworkAttack>(links, robots, Json{{"links", names}, {"robots", ids}});
}

std::vector<std::shared_ptr<const Action>> PythonNetworkAttacker::Actions(const State& state) const {
  const Candidates c = CandidatesAt(mas::AsMas(state));
  // Links and robots as one list: robot r is item links + r's position.
  std::vector<int> items(c.links.size() + c.robots.size());
  for (std::size_t k = 0; k < items.size(); ++k) items[k] = static_cast<int>(k);
  std::vector<std::shared_ptr<const Action>> out;
  mas::ForEachSubset(items, std::min<int>(budget_, static_cast<int>(items.size())),
                     [&](const std::vector<int>& subset) {
                       std::vector<int> links, robots;
                       for (int k : subset)
                         if (k < static_cast<int>(c.links.size())) links.push_back(c.links[k]);
                         else robots.push_back(c.robots[k - c.links.size()]);
                       out.push_back(MakeAttack(links, robots));
                     });
  return out;
}

double PythonNetworkAttacker::RuleValue(const State& state, const mas::NetworkAttack& attack) const {
  return mas::Lambda2AfterAttack(*model_, mas::StateNetwork(*model_, mas::AsMas(state)), attack.links(),
                                 attack.robots());
}

AttackResponse PythonNetworkAttacker::BestResponse(const State& state) const {
  const mas::MasState& ms = mas::AsMas(state);
  const std::string who = name_ + ".best_response";
  const Candidates c = CandidatesAt(ms);
  const bool links_declared = mas::DeclaresItem(declaration_, mas::kLinksItem);
  const bool robots_declared = mas::DeclaresItem(declaration_, mas::kRobotsItem);
  std::vector<int> links, robots;
  std::optional<double> returned_value;
  Json details;
  {
    py::gil_scoped_acquire gil;
    py::object answer;
    try {
      py::dict d = StateDict(*model_, ms);
      d["candidates"] = c.links;
      d["candidate_robots"] = c.robots;
      d["budget"] = budget_;
      d["action_items"] = declaration_.items;
      PythonCall call;
      answer = instance_->get().attr("best_response")(d);
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " raised ");
    }
    try {
      if (py::isinstance<py::dict>(answer)) {
        const py::dict d = py::reinterpret_borrow<py::dict>(answer);
        for (auto item : d) {
          const std::string key = py::str(item.first).cast<std::string>();
          if (key != "links" && key != "robots" && key != "value" && key != "details")
            throw Error(who + " returned a dict with key '" + key + "': expected \"links\", \"robots\", "
                        "\"value\" and \"details\"");
        }
        if (d.contains("links") && !d["links"].is_none()) {
          if (!links_declared)
            throw Error(who + " returned links, but its class declares action_items " +
                        Json(declaration_.items).dump() + " (add \"links\" to cut links)");
          links = CutOf(*model_, d["links"], who);
        }
        if (d.contains("robots") && !d["robots"].is_none()) {
          if (!robots_declared)
            throw Error(who + " returned robots, but its class declares action_items " +
                        Json(declaration_.items).dump() + " (add \"robots\" to remove robots)");
          robots = RobotsOf(*model_, d["robots"], who);
        }
        if (d.contains("value") && !d["value"].is_none()) {
          const py::handle v = d["value"];
          if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v) &&
              !py::isinstance(v, py::module_::import("numpy").attr("number")))
            throw Error(who + " returned value " + py::repr(v).cast<std::string>() + ": expected a number");
          returned_value = v.cast<double>();
        }
        if (d.contains("details")) details = DetailsOf(d["details"], who);
      } else if (!answer.is_none()) {
        if (links_declared && robots_declared)
          throw Error(who + " returned " + py::repr(answer).cast<std::string>().substr(0, 80) +
                      ": a class declaring links and robots returns a dict {\"links\": ..., \"robots\": ...}");
        if (robots_declared) robots = RobotsOf(*model_, answer, who);
        else links = CutOf(*model_, answer, who);
      }
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " returned a value gig cannot read: ");
    }
  }
  std::sort(links.begin(), links.end());
  std::sort(robots.begin(), robots.end());
  if (std::adjacent_find(links.begin(), links.end()) != links.end())
    throw Error(who + " returned a link twice");
  if (std::adjacent_find(robots.begin(), robots.end()) != robots.end())
    throw Error(who + " returned a robot twice");
  for (int k : links)
    if (!std::binary_search(c.links.begin(), c.links.end(), k))
      throw Error(who + " returned link " + std::to_string(k) + " (" + model_->robot_ids()[model_->links()[k].i] +
                  "–" + model_->robot_ids()[model_->links()[k].j] +
                  "), which is not one of its candidates (its targets, not protected, weight > 0)");
  for (int r : robots)
    if (std::find(c.robots.begin(), c.robots.end(), r) == c.robots.end())
      throw Error(who + " returned robot " + model_->robot_ids()[r] +
                  ", which is not one of its candidate robots (alive, not in protected_robots)");
  const int taken = static_cast<int>(links.size() + robots.size());
  if (taken > budget_)
    throw Error(who + " returned " + std::to_string(taken) + " items (links and robots), more than its "
                "budget " + std::to_string(budget_));
  AttackResponse r;
  r.action = MakeAttack(links, robots);
  const auto& attack = dynamic_cast<const mas::NetworkAttack&>(*r.action);
  if (declaration_.value_rule.empty()) {
    // Its own rule: its value, never recomputed.
    if (!returned_value || !std::isfinite(*returned_value))
      throw Error(who + ": its class declares value_rule None (its own value), so best_response "
                  "returns {\"value\": <a finite number>, ...}");
    r.value = *returned_value;
  } else {
    r.value = RuleValue(state, attack);
    r.evaluations = 1;
    if (returned_value && !(std::abs(*returned_value - r.value) <= 1e-8 * std::max(1.0, std::abs(r.value))))
      throw Error(who + " returned value " + std::to_string(*returned_value) + ", but its declared rule "
                  "(remaining-network) gives " + std::to_string(r.value) + " for its action: λ₂ of the "
                  "network that remains, a removed robot gone (not an isolated vertex, whose λ₂ is 0)");
  }
  r.details = Json::object();
  r.details["links"] = static_cast<int>(links.size());
  r.details["robots"] = static_cast<int>(robots.size());
  if (taken < std::min<int>(budget_, static_cast<int>(c.links.size() + c.robots.size())))
    r.details["below_budget"] = true;
  if (!details.is_null()) r.details["python"] = details;
  return r;
}

double PythonRuledNetworkAttacker::ValueAfter(const State& state, const Action& action) const {
  const auto* attack = dynamic_cast<const mas::NetworkAttack*>(&action);
  if (!attack) throw Error("a MAS attacker's ValueAfter needs a gig::mas::NetworkAttack");
  return RuleValue(state, *attack);
}

}  // namespace gig::python
