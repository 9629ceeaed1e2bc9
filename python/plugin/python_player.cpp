#include "python_player.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>

#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "model_dict.h"
#include "returned_details.h"

namespace gig::python {

PythonPlayer::PythonPlayer(std::shared_ptr<const mas::Model> model, std::vector<int> controlled,
                           std::shared_ptr<PyRef> instance, std::string name)
    : model_(std::move(model)),
      controlled_(std::move(controlled)),
      instance_(std::move(instance)),
      name_(std::move(name)) {
  for (int r : controlled_) ids_.push_back(model_->robot_ids()[r]);
}

namespace {

// The returned move as k × 3 (z = 0), checked.
Eigen::MatrixXd ReadMove(py::handle value, std::size_t rows, const std::string& who) {
  const py::array_t<double> a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      py::module_::import("numpy").attr("asarray")(value, py::arg("dtype") = "float64"));
  if (!a || a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(rows) || (a.shape(1) != 2 && a.shape(1) != 3))
    throw Error(who + " must return an array of shape (" + std::to_string(rows) +
                ", 2), one row per robot of state['controls']");
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), 3);
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) {
      const double x = a.at(i, j);
      if (!std::isfinite(x) || std::abs(x) > mas::kMaxCoordinate)
        throw Error(who + ": move row " + std::to_string(i) + " has a value that is not a finite coordinate");
      if (j == 2 && x != 0.0) throw Error(who + ": robots move in their layer's plane (dz must be 0)");
      m(i, j) = x;
    }
  return m;
}

}  // namespace

Response PythonPlayer::BestResponse(const State& state,
                                    const std::vector<std::shared_ptr<const Action>>& anticipated,
                                    Solver&) {
  const auto start = std::chrono::steady_clock::now();
  const std::string who = name_ + ".update";
  const mas::MasState& ms = mas::AsMas(state);
  std::vector<int> movable;
  std::vector<std::string> ids;
  for (size_t q = 0; q < controlled_.size(); ++q)
    if (ms.Movable(controlled_[q])) {
      movable.push_back(controlled_[q]);
      ids.push_back(ids_[q]);
    }
  // Each anticipated attack's links (cut) and robots (removed), model indices.
  std::vector<std::vector<int>> cuts, lost;
  for (const auto& action : anticipated) {
    auto* attack = dynamic_cast<const mas::NetworkAttack*>(action.get());
    if (!attack)
      throw Error(name_ + " can anticipate only attacks on the network (links cut, robots removed: "
                          "gig::mas::NetworkAttack)");
    cuts.push_back(attack->links());
    lost.push_back(attack->robots());
  }
  Eigen::MatrixXd deltas;
  Json details;
  {
    py::gil_scoped_acquire gil;
    py::object answer;
    try {
      py::dict d = StateDict(*model_, ms);
      d["controls"] = movable;
      d["anticipated"] = cuts;
      d["anticipated_robots"] = lost;
      PythonCall call;
      answer = instance_->get().attr("update")(d);
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " raised ");
    }
    try {
      py::object move = answer;
      if (py::isinstance<py::dict>(answer)) {
        const py::dict r = py::reinterpret_borrow<py::dict>(answer);
        if (!r.contains("move")) throw Error(who + " returned a dict without 'move'");
        move = r["move"];
        if (r.contains("details")) details = DetailsOf(r["details"], who);
      }
      deltas = ReadMove(move, movable.size(), who);
    } catch (const py::error_already_set& e) {
      RethrowPythonError(e, who + " returned a value gig cannot read: ");
    }
  }
  Response response;
  response.move = std::make_shared<mas::Displacement>(movable, deltas, ids);
  // Its value, computed here: λ₂ after the move under the worst anticipated
  // attack, of the network that remains (a removed robot gone with its links,
  // the attack kit's remaining-network rule).
  mas::MasState next = ms;
  response.move->ApplyTo(next);
  const mas::NetworkOf net = mas::StateNetwork(*model_, next);
  double value = mas::Lambda2(*model_, net);
  for (std::size_t a = 0; a < cuts.size(); ++a) {
    if (!lost[a].empty()) {
      value = std::min(value, mas::Lambda2AfterAttack(*model_, net, cuts[a], lost[a]));
      continue;
    }
    std::vector<bool> removed = net.removed;
    for (int k : cuts[a]) removed[k] = true;
    value = std::min(value, mas::AlgebraicConnectivity(
                                mas::Laplacian(model_->num_robots(), model_->links(), net.weights, removed),
                                net.alive));
  }
  response.value = value;
  response.solve.status = SolveStatus::kOptimal;
  response.solve.solver_code = 0;
  response.solve.solver_message = name_;
  response.solve.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  response.details["python"] = details.is_null() ? Json::object() : details;
  return response;
}

}  // namespace gig::python
