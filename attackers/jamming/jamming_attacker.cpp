#include "jamming_attacker.h"

#include "gig/error.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"

namespace gig::mas {

JammingAttacker::JammingAttacker(std::shared_ptr<const Model> model, int budget, TargetSpec targets)
    : model_(std::move(model)), budget_(budget), targets_(std::move(targets)) {}

std::vector<int> JammingAttacker::Targets(const Eigen::MatrixXd& positions) const {
  return TargetsGiven(LinkWeights(*model_, positions));
}

std::vector<int> JammingAttacker::TargetsGiven(const Eigen::VectorXd& w) const {
  return targets_.Candidates(*model_, w);
}

CutGraph JammingAttacker::GraphGiven(const Eigen::VectorXd& w) const {
  CutGraph g;
  g.num_robots = model_->num_robots();
  g.links = &model_->links();
  g.weights = w;
  g.candidates = TargetsGiven(w);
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
  const std::vector<int> targets = TargetsGiven(StateLinkWeights(*model_, AsMas(state)));
  ForEachSubset(targets, std::min<int>(budget_, targets.size()),
                [&](const std::vector<int>& s) { out.push_back(MakeCut(s)); });
  return out;
}

AttackResponse JammingAttacker::BestResponse(const State& state) const {
  return BestResponseGiven(StateLinkWeights(*model_, AsMas(state)));
}

double JammingAttacker::ValueAfter(const State& state, const Action& action) const {
  auto* cut = dynamic_cast<const LinkCut*>(&action);
  if (!cut) throw Error("a jamming attacker can evaluate only link cuts");
  const Eigen::VectorXd w = StateLinkWeights(*model_, AsMas(state));
  std::vector<bool> removed(model_->links().size(), false);
  for (int k : cut->links()) removed[k] = true;
  return AlgebraicConnectivity(Laplacian(model_->num_robots(), model_->links(), w, removed));
}

AttackResponse JammingAttacker::Respond(const CutResult& cut, const std::string& method) const {
  AttackResponse r;
  r.action = MakeCut(cut.links);
  r.value = cut.value;
  r.evaluations = cut.eigen_solves;
  r.details = Json::object();
  r.details["method"] = method;
  r.details["budget"] = cut.budget;
  r.details["cut"] = cut.cut_size;
  r.details["candidates"] = cut.candidates;
  if (cut.cut_size < cut.budget) r.details["budget_lowered"] = true;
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
