#include "model_dict.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "gig/mas/network.h"

namespace gig::python {

py::object Array(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) a.mutable_at(i, j) = m(i, j);
  return std::move(a);
}

namespace {

py::object Vector(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  for (Eigen::Index k = 0; k < v.size(); ++k) a.mutable_at(k) = v(k);
  return std::move(a);
}

py::object Links(const mas::Model& model) {
  const auto m = static_cast<py::ssize_t>(model.links().size());
  py::array_t<long> a({m, py::ssize_t{2}});
  for (py::ssize_t k = 0; k < m; ++k) {
    a.mutable_at(k, 0) = model.links()[k].i;
    a.mutable_at(k, 1) = model.links()[k].j;
  }
  return std::move(a);
}

py::object Flags(const std::vector<bool>& flags) {
  py::array_t<bool> a(static_cast<py::ssize_t>(flags.size()));
  for (size_t k = 0; k < flags.size(); ++k) a.mutable_at(k) = flags[k];
  return std::move(a);
}

std::vector<bool> ProtectedFlags(const mas::Model& model) {
  std::vector<bool> out;
  for (const mas::Link& l : model.links()) out.push_back(l.is_protected);
  return out;
}

}  // namespace

py::dict ModelDict(const mas::Model& model) {
  py::dict d;
  d["robots"] = model.robot_ids();
  py::list layers;
  for (const mas::Layer& l : model.layers()) {
    py::dict layer;
    layer["name"] = l.name;
    layer["altitude"] = l.altitude;
    layer["min_distance"] = l.min_distance;
    layer["robots"] = l.robots;
    layers.append(layer);
  }
  d["layers"] = layers;
  d["links"] = Links(model);
  py::list kinds;
  for (const mas::Link& l : model.links())
    kinds.append(l.kind == mas::LinkKind::kInLayer ? "in-layer" : "cross-layer");
  d["link_kinds"] = kinds;
  d["protected"] = Flags(ProtectedFlags(model));
  d["initial_positions"] = Array(model.initial_positions());
  d["cross_layer_min_distance"] = model.cross_layer_min_distance();
  return d;
}

py::dict StateDict(const mas::Model& model, const mas::MasState& state) {
  const mas::NetworkOf net = mas::StateNetwork(model, state);
  py::dict d;
  d["positions"] = Array(state.positions());
  d["weights"] = Vector(net.weights);
  d["removed"] = Flags(net.removed);
  d["lambda2"] = mas::Lambda2(model, net);
  d["links"] = Links(model);
  d["protected"] = Flags(net.is_protected);  // the model's and those hardened in the state
  d["robots"] = model.robot_ids();
  d["alive"] = net.alive;
  d["jammed"] = std::vector<int>(state.jammed().begin(), state.jammed().end());
  d["failed"] = std::vector<int>(state.failed().begin(), state.failed().end());
  d["pinned"] = std::vector<int>(state.pinned().begin(), state.pinned().end());
  d["anticipated"] = state.weights_override().has_value();
  return d;
}

}  // namespace gig::python
