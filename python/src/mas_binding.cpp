// gig.mas: the MAS model's analysis functions on plain arrays (λ₂ of a
// weighted network, the worst jamming attack) and one player's robust best
// response at a given state of a config.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <set>

#include "bindings.h"
#include "convert.h"
#include "cut_search.h"
#include "document.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/mas/network.h"
#include "gig/mas/sparse_spectrum.h"
#include "gig/mas/state.h"
#include "gig/mas/weight_function.h"
#include "gig/slot.h"
#include "link_indices.h"

namespace gig::python {

namespace {

using mas::Link;

// A network given as arrays: robots, links (i < j), one weight per link.
struct Network {
  Eigen::MatrixXd positions;  // n × 3
  std::vector<Link> links;
  Eigen::VectorXd weights;
};

std::vector<Link> ReadLinks(py::handle links, int n) {
  const Eigen::MatrixXd pairs = [&] {
    // An empty list has no second dimension: no links.
    if (py::len(links) == 0) return Eigen::MatrixXd(0, 2);
    return FiniteMatrix(links, "links", -1, {2});
  }();
  std::vector<Link> out;
  std::set<std::pair<int, int>> seen;
  for (Eigen::Index k = 0; k < pairs.rows(); ++k) {
    const double a = pairs(k, 0), b = pairs(k, 1);
    if (a != std::floor(a) || b != std::floor(b) || a < 0 || b < 0 || a >= n || b >= n)
      BadValue("links[" + std::to_string(k) + "]: expected two robot indices in [0, " +
               std::to_string(n) + ")");
    Link l;
    l.i = static_cast<int>(std::min(a, b));
    l.j = static_cast<int>(std::max(a, b));
    if (l.i == l.j) BadValue("links[" + std::to_string(k) + "]: a robot cannot be linked to itself");
    if (!seen.insert({l.i, l.j}).second)
      BadValue("links[" + std::to_string(k) + "]: the link " + std::to_string(l.i) + "–" +
               std::to_string(l.j) + " is listed twice");
    out.push_back(l);
  }
  return out;
}

Eigen::VectorXd SquaredDistances(const Network& net) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(net.links.size()));
  for (size_t k = 0; k < net.links.size(); ++k)
    d(static_cast<Eigen::Index>(k)) =
        (net.positions.row(net.links[k].i) - net.positions.row(net.links[k].j)).squaredNorm();
  return d;
}

// `weight`: None (the paper's exponential decay with its defaults), a weight
// plugin's section as a dict ({"plugin": "exponential-decay", "delta": 0.1}),
// a function of the squared distances (an array in, an array out), or the
// weights themselves (one per link).
Eigen::VectorXd ReadWeights(const Network& net, py::handle weight) {
  const auto m = static_cast<long>(net.links.size());
  const Eigen::VectorXd d = SquaredDistances(net);
  Eigen::VectorXd w;
  if (weight.is_none() || py::isinstance<py::dict>(weight)) {
    const Json section = weight.is_none() ? Json{{"plugin", "exponential-decay"}} : FromPython(weight, "weight");
    py::gil_scoped_release release;
    std::unique_ptr<Registry> registry = DiscoveredRegistry();
    const SlotSection slot =
        ValidateSlot(*registry, mas::kWeightKind, FromJson(section), "weight", SourceInfo{"<weight>"});
    const auto f = CreateFromSlot<mas::WeightFunction>(*registry, mas::kWeightKind, slot, nullptr);
    w.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) w(k) = f->Value(d(k));
  } else if (PyCallable_Check(weight.ptr())) {
    py::array_t<double> z(m, d.data());
    w = FiniteVector(weight(z), "weight(squared distances)", m);
  } else {
    w = FiniteVector(weight, "weight", m);
  }
  for (Eigen::Index k = 0; k < m; ++k)
    if (!std::isfinite(w(k)) || w(k) < 0)
      BadValue("weight: link " + std::to_string(k) + " has weight " + std::to_string(w(k)) +
               "; weights must be finite and ≥ 0");
  return w;
}

Network ReadNetwork(py::handle positions, py::handle links, py::handle weight) {
  Network net;
  const Eigen::MatrixXd p = FiniteMatrix(positions, "positions", -1, {2, 3});
  net.positions = Eigen::MatrixXd::Zero(p.rows(), 3);
  net.positions.leftCols(p.cols()) = p;
  net.links = ReadLinks(links, static_cast<int>(p.rows()));
  net.weights = ReadWeights(net, weight);
  return net;
}

double Lambda2Of(int n, const std::vector<Link>& links, const Eigen::VectorXd& w) {
  long present = 0;
  for (Eigen::Index k = 0; k < w.size(); ++k) present += w(k) != 0.0;
  if (mas::UseLanczos(n, present)) return mas::LanczosFiedlerSpectrum(n, links, w).lambda2;
  return mas::AlgebraicConnectivity(mas::Laplacian(n, links, w));
}

double Lambda2(py::handle positions, py::handle links, py::handle weight) {
  const Network net = ReadNetwork(positions, links, weight);
  py::gil_scoped_release release;
  return Lambda2Of(static_cast<int>(net.positions.rows()), net.links, net.weights);
}

// ψ: an integer (not a bool) in [0, 2³¹).
int ReadBudget(py::handle value) {
  const std::optional<long long> budget = IntegerOf(value);
  if (!budget || *budget < 0)
    BadValue("budget: expected an integer ≥ 0, got " + ShortRepr(value));
  if (*budget > std::numeric_limits<int>::max())
    BadValue("budget: " + py::str(value).cast<std::string>() + " is out of range (at most " +
             std::to_string(std::numeric_limits<int>::max()) + ")");
  return static_cast<int>(*budget);
}

py::dict WorstAttack(py::handle positions, py::handle links, py::handle budget_value, py::handle targets,
                     const std::string& method, py::handle weight, py::handle protected_links) {
  const Network net = ReadNetwork(positions, links, weight);
  const auto m = static_cast<long>(net.links.size());
  const int budget = ReadBudget(budget_value);
  // Link indices or a mask (a state's `protected` as gig hands it over).
  std::vector<bool> is_protected(m, false);
  if (!protected_links.is_none())
    for (int k : LinkIndices(protected_links, "protected", m)) is_protected[k] = true;
  std::vector<int> candidates;
  if (targets.is_none()) {
    for (int k = 0; k < m; ++k) candidates.push_back(k);
  } else {
    candidates = LinkIndices(targets, "targets", m);
    std::sort(candidates.begin(), candidates.end());
    if (std::adjacent_find(candidates.begin(), candidates.end()) != candidates.end())
      BadValue("targets: a link is listed twice");
    for (int k : candidates)
      if (is_protected[k]) BadValue("targets: link " + std::to_string(k) + " is protected");
  }
  // As the jamming attackers: protected links and links of weight 0 are no candidates.
  std::vector<int> usable;
  for (int k : candidates)
    if (!is_protected[k] && net.weights(k) > 0.0) usable.push_back(k);

  mas::CutGraph g;
  g.num_robots = static_cast<int>(net.positions.rows());
  g.links = &net.links;
  g.weights = net.weights;
  g.candidates = usable;
  mas::CutResult cut;
  {
    py::gil_scoped_release release;
    if (method == "exact") cut = mas::ExactCut(g, budget, mas::CutSearch::kBranchAndBound);
    else if (method == "enumerate") cut = mas::ExactCut(g, budget, mas::CutSearch::kEnumerate);
    else if (method == "greedy") cut = mas::GreedyCut(g, budget);
    else if (method == "greedy-iterative") cut = mas::IterativeGreedyCut(g, budget);
    else {
      py::gil_scoped_acquire gil;
      BadValue("method: expected 'exact', 'enumerate', 'greedy' or 'greedy-iterative', got '" + method + "'");
    }
  }
  py::dict r;
  r["cut"] = cut.links;
  py::list pairs;
  for (int k : cut.links) pairs.append(py::make_tuple(net.links[k].i, net.links[k].j));
  r["pairs"] = pairs;
  r["value"] = cut.value;
  r["method"] = method;
  r["budget"] = cut.budget;
  r["cut_size"] = cut.cut_size;
  r["candidates"] = usable;
  r["eigen_solves"] = cut.eigen_solves;
  r["subsets"] = cut.subsets;
  r["subsets_evaluated"] = cut.subsets_evaluated;
  r["subsets_pruned"] = cut.subsets_pruned;
  return r;
}

// The player's node in the composition: by name or by index.
const PlayerNode& FindPlayer(const Composition& c, py::handle player) {
  if (IsBool(player)) BadValue("player: expected a name or an index, got " + ShortRepr(player));
  if (const std::optional<long long> index = IntegerOf(player)) {
    const long long i = *index;
    if (i < 0 || i >= static_cast<long>(c.players.size()))
      BadValue("player: expected an index in [0, " + std::to_string(c.players.size()) + ")");
    return c.players[i];
  }
  const std::string name = py::str(player).cast<std::string>();
  std::string names;
  for (const PlayerNode& node : c.players) {
    if (node.name == name) return node;
    names += (names.empty() ? "" : ", ") + node.name;
  }
  BadValue("player: no player named '" + name + "' (players: " + names + ")");
}

py::dict BestResponse(py::handle config, py::handle player, py::handle positions, py::handle overrides) {
  Document doc = LoadDocument(config, overrides);
  std::unique_ptr<Registry> registry;
  Composition c;
  {
    py::gil_scoped_release release;
    registry = DiscoveredRegistry();
    c = Compose(*registry, doc);
  }
  const PlayerNode& node = FindPlayer(c, player);
  std::unique_ptr<State> state = c.game->InitialState();
  auto* ms = dynamic_cast<mas::MasState*>(state.get());
  if (!positions.is_none()) {
    if (!ms) BadValue("positions: the game is not the MAS game; give no positions");
    const auto n = ms->positions().rows();
    const Eigen::MatrixXd p = FiniteMatrix(positions, "positions", n, {2, 3});
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.cols() == 3 && p(i, 2) != ms->positions()(i, 2))
        BadValue("positions[" + std::to_string(i) + "]: z must be the layer's altitude " +
                 std::to_string(ms->positions()(i, 2)) + " (or give (x, y) only)");
    ms->positions().leftCols(2) = p.leftCols(2);
  }
  Response response;
  std::unique_ptr<State> after = state->Clone();
  Json described, assessed;
  {
    py::gil_scoped_release release;
    try {
      response = node.subgame ? node.subgame->Respond(node, *state, *c.solver)
                              : node.player->BestResponse(*state, {}, *c.solver);
      if (response.move) response.move->ApplyTo(*after);
      described = c.game->Describe(*after);
      if (c.assessor) {
        const FollowerResponse reply = c.assessor->BestResponse(*after);
        assessed = Json{{"value", reply.value},
                        {"action", reply.action ? reply.action->ToJson() : Json()}};
      }
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(e.what());
    }
  }
  py::dict r;
  r["player"] = node.name;
  r["value"] = response.value;
  r["status"] = ToString(response.solve.status);
  r["solver_message"] = response.solve.solver_message;
  r["iterations"] = response.solve.iterations;
  r["seconds"] = response.solve.seconds;
  r["robust"] = response.robust;
  r["move"] = response.move ? ToPython(response.move->ToJson()) : py::dict();
  r["move_size"] = response.move ? response.move->Size() : 0.0;
  r["details"] = ToPython(response.details);
  r["value_after"] = c.game->Value(*after);
  if (ms) {
    const Eigen::MatrixXd& x = dynamic_cast<const mas::MasState&>(*after).positions();
    py::array_t<double> a({x.rows(), x.cols()});
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      for (Eigen::Index j = 0; j < x.cols(); ++j) a.mutable_at(i, j) = x(i, j);
    r["positions"] = a;
  }
  r["state"] = ToPython(described);
  if (!assessed.is_null()) r["follower"] = ToPython(assessed);
  return r;
}

}  // namespace

void BindMas(py::module_& m) {
  py::module_ mas = m.def_submodule("mas", "the MAS connectivity model's analysis functions");
  mas.def("lambda2", &Lambda2, py::arg("positions"), py::arg("links"), py::arg("weight") = py::none());
  mas.def("worst_attack", &WorstAttack, py::arg("positions"), py::arg("links"), py::arg("budget"),
          py::arg("targets") = py::none(), py::arg("method") = "exact", py::arg("weight") = py::none(),
          py::arg("protected") = py::none());
  mas.def("best_response", &BestResponse, py::arg("config"), py::arg("player"),
          py::arg("positions") = py::none(), py::arg("overrides") = py::none());
}

}  // namespace gig::python
