#include "jamming_attacker.h"

#include <algorithm>

#include "disconnecting_cut.h"
#include "gig/error.h"
#include "gig/mas/memory_plan.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"

namespace gig::mas {

JammingAttacker::JammingAttacker(std::shared_ptr<const Model> model, int budget, TargetSpec targets)
    : model_(std::move(model)), budget_(budget), targets_(std::move(targets)) {}

MemoryPlan JammingAttacker::PlannedMemory() const {
  return JammingMemory(SizeOf(*model_), SpectraHeldAtOnce());
}

std::vector<int> JammingAttacker::Targets(const Eigen::MatrixXd& positions) const {
  return TargetsGiven(LinkWeights(*model_, positions));
}

std::vector<int> JammingAttacker::TargetsGiven(const Eigen::VectorXd& w,
                                               const std::vector<bool>& is_protected) const {
  return targets_.Candidates(*model_, w, is_protected);
}

CutGraph JammingAttacker::GraphGiven(const Eigen::VectorXd& w,
                                     const std::vector<bool>& is_protected) const {
  CutGraph g;
  g.num_robots = model_->num_robots();
  g.links = &model_->links();
  g.weights = w;
  g.candidates = TargetsGiven(w, is_protected);
  return g;
}

std::shared_ptr<const LinkCut> JammingAttacker::MakeCut(const std::vector<int>& links) const {
  Json names = Json::array();
  for (int k : links) {
    const Link& l = model_->links()[k];
    names.push_back({model_->robot_ids()[l.i], model_->robot_ids()[l.j]});
  }
  return std::make_shared<LinkCut>(links, names);
}

std::vector<std::shared_ptr<const Action>> JammingAttacker::Actions(const State& state) const {
  std::vector<std::shared_ptr<const Action>> out;
  const NetworkOf net = StateNetwork(*model_, AsMas(state));
  const std::vector<int> targets = TargetsGiven(net.weights, net.is_protected);
  ForEachSubset(targets, std::min<int>(budget_, targets.size()),
                [&](const std::vector<int>& s) { out.push_back(MakeCut(s)); });
  return out;
}

AttackResponse JammingAttacker::BestResponse(const State& state) const {
  return BestResponseOn(GraphOf(AsMas(state)));
}

AttackResponse JammingAttacker::BestResponseGiven(const Eigen::VectorXd& w) const {
  return BestResponseOn(GraphGiven(w));
}

CutGraph JammingAttacker::GraphOf(const MasState& state) const {
  const NetworkOf net = StateNetwork(*model_, state);
  CutGraph full = GraphGiven(net.weights, net.is_protected);
  if (static_cast<int>(net.alive.size()) == model_->num_robots()) return full;
  // Lost robots: the network of the others, so that λ₂ is theirs and not the
  // 0 of an isolated vertex.
  std::vector<int> index(model_->num_robots(), -1);
  for (size_t p = 0; p < net.alive.size(); ++p) index[net.alive[p]] = static_cast<int>(p);
  auto links = std::make_shared<std::vector<Link>>();
  CutGraph g;
  g.num_robots = static_cast<int>(net.alive.size());
  std::vector<int> reduced(model_->links().size(), -1);
  std::vector<double> w;
  for (size_t k = 0; k < model_->links().size(); ++k) {
    const Link& l = model_->links()[k];
    if (index[l.i] < 0 || index[l.j] < 0) continue;
    Link r = l;
    r.i = index[l.i];
    r.j = index[l.j];
    reduced[k] = static_cast<int>(links->size());
    links->push_back(r);
    g.model_link.push_back(static_cast<int>(k));
    w.push_back(net.weights(static_cast<Eigen::Index>(k)));
  }
  g.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  for (int k : full.candidates)
    if (reduced[k] >= 0) g.candidates.push_back(reduced[k]);
  g.own_links = links;
  g.links = links.get();
  return g;
}

std::vector<int> JammingAttacker::ModelLinks(const CutGraph& g, const std::vector<int>& links) {
  if (g.model_link.empty()) return links;
  std::vector<int> out;
  for (int k : links) out.push_back(g.model_link[k]);
  return out;
}

double JammingAttacker::ValueAfter(const State& state, const Action& action) const {
  auto* cut = dynamic_cast<const LinkCut*>(&action);
  if (!cut) throw Error("a jamming attacker can evaluate only link cuts");
  // Where the searches value cuts by other rules than one dense solve (a cut
  // that disconnects: 0; Lanczos at scale), the action is valued as they
  // value it, so that a response's value and its action's agree.
  if (model_->num_robots() >= kDisconnectMinRobots) {
    const CutGraph g = GraphOf(AsMas(state));
    std::vector<int> local;
    for (int k : cut->links()) {
      if (g.model_link.empty()) {
        local.push_back(k);
        continue;
      }
      const auto it = std::find(g.model_link.begin(), g.model_link.end(), k);
      if (it != g.model_link.end()) local.push_back(static_cast<int>(it - g.model_link.begin()));
    }
    if (g.num_robots >= kSparseLambda2MinRobots ||
        (g.num_robots >= kDisconnectMinRobots && IsGraphLaplacian(g) && Disconnects(g, local)))
      return Lambda2After(g, local);
  }
  const NetworkOf net = StateNetwork(*model_, AsMas(state));
  std::vector<bool> removed = net.removed;
  for (int k : cut->links()) removed[k] = true;
  return AlgebraicConnectivity(Laplacian(model_->num_robots(), model_->links(), net.weights, removed),
                               net.alive);
}

AttackResponse JammingAttacker::Respond(const CutGraph& graph, const CutResult& cut,
                                        const std::string& method) const {
  AttackResponse r;
  r.action = MakeCut(ModelLinks(graph, cut.links));
  r.value = cut.value;
  r.evaluations = cut.eigen_solves;
  r.details = Json::object();
  r.details["method"] = method;
  r.details["budget"] = cut.budget;
  r.details["cut"] = cut.cut_size;
  r.details["candidates"] = cut.candidates;
  if (cut.cut_size < cut.budget) r.details["budget_lowered"] = true;
  if (cut.disconnects) r.details["disconnects"] = true;
  r.details["eigen_solves"] = cut.eigen_solves;
  return r;
}

void AddJammingParams(Schema& schema) {
  schema.Int("budget", "ψ: how many links the attacker cuts").Default(1).Min(1);
  AddTargetsParam(schema);
}

JammingParams ParseJammingParams(const CreateContext& ctx, const MasGame& game) {
  JammingParams p;
  p.targets = ParseTargets(ctx.params, "targets", game.model());
  p.budget = ctx.params.GetInt("budget");
  const Eigen::VectorXd w = LinkWeights(game.model(), game.model().initial_positions());
  const int available = static_cast<int>(p.targets.Candidates(game.model(), w).size());
  if (p.budget > available) {
    const std::string which =
        p.targets.set == TargetSet::kList
            ? "the links listed in 'targets' that have weight > 0 at the start"
            : "the links of target set '" + p.targets.Describe() +
                  "' that are not protected and have weight > 0 at the start";
    throw ctx.params.Error("budget", "expected an integer ≤ " + std::to_string(available) + " (" +
                                         which + "), got " + std::to_string(p.budget));
  }
  return p;
}

}  // namespace gig::mas
