#include "jamming_exact.h"

#include <cmath>
#include <limits>

#include "gig/error.h"
#include "gig/mas/network.h"

namespace gig::mas {

ExactJammer::ExactJammer(std::shared_ptr<const Model> model, int budget, TargetSet targets)
    : model_(std::move(model)), budget_(budget), targets_(targets) {}

std::vector<int> ExactJammer::Targets(const Eigen::MatrixXd& positions) const {
  return TargetsGiven(LinkWeights(*model_, positions));
}

std::vector<int> ExactJammer::TargetsGiven(const Eigen::VectorXd& w) const {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(model_->links().size()); ++k) {
    const Link& l = model_->links()[k];
    if (l.is_protected || !(w(k) > 0.0)) continue;
    if (targets_ == TargetSet::kCrossLayer && l.kind != LinkKind::kCrossLayer) continue;
    if (targets_ == TargetSet::kInLayer && l.kind != LinkKind::kInLayer) continue;
    out.push_back(k);
  }
  return out;
}

std::shared_ptr<const LinkCut> ExactJammer::MakeCut(const std::vector<int>& links) const {
  Json names = Json::array();
  for (int k : links) {
    const Link& l = model_->links()[k];
    names.push_back({model_->robot_ids()[l.i], model_->robot_ids()[l.j]});
  }
  return std::make_shared<LinkCut>(links, names);
}

std::vector<std::shared_ptr<const Action>> ExactJammer::Actions(const State& state) const {
  std::vector<std::shared_ptr<const Action>> out;
  const std::vector<int> targets = TargetsGiven(StateLinkWeights(*model_, AsMas(state)));
  ForEachSubset(targets, std::min<int>(budget_, targets.size()),
                [&](const std::vector<int>& s) { out.push_back(MakeCut(s)); });
  return out;
}

AttackResponse ExactJammer::BestResponse(const State& state) const {
  const Eigen::VectorXd w = StateLinkWeights(*model_, AsMas(state));
  const std::vector<int> targets = TargetsGiven(w);
  const int n = model_->num_robots();
  const Eigen::MatrixXd full = Laplacian(n, model_->links(), w);

  AttackResponse best;
  best.value = std::numeric_limits<double>::infinity();
  std::vector<int> best_set;
  ForEachSubset(targets, std::min<int>(budget_, targets.size()), [&](const std::vector<int>& s) {
    Eigen::MatrixXd l = full;
    for (int k : s) {
      const Link& link = model_->links()[k];
      l(link.i, link.i) -= w(k);
      l(link.j, link.j) -= w(k);
      l(link.i, link.j) += w(k);
      l(link.j, link.i) += w(k);
    }
    const double v = AlgebraicConnectivity(l);
    ++best.evaluations;
    if (v < best.value - 1e-12 * std::max(1.0, std::abs(v))) {
      best.value = v;
      best_set = s;
    }
  });
  if (best_set.empty() && best.evaluations == 0) best.value = AlgebraicConnectivity(full);
  best.action = MakeCut(best_set);
  return best;
}

double ExactJammer::ValueAfter(const State& state, const Action& action) const {
  auto* cut = dynamic_cast<const LinkCut*>(&action);
  if (!cut) throw Error("jamming-exact can evaluate only link cuts");
  const Eigen::VectorXd w = StateLinkWeights(*model_, AsMas(state));
  std::vector<bool> removed(model_->links().size(), false);
  for (int k : cut->links()) removed[k] = true;
  return AlgebraicConnectivity(Laplacian(model_->num_robots(), model_->links(), w, removed));
}

Schema ExactJammer::ParamSchema() {
  Schema s;
  s.Int("budget", "ψ: how many links the attacker cuts").Default(1).Min(1);
  s.Enum("targets", {"all", "cross-layer", "in-layer"},
         "which links it may cut (protected links never)")
      .Default("all");
  return s;
}

std::unique_ptr<PluginObject> ExactJammer::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "jamming-exact");
  const std::string t = ctx.params.GetString("targets");
  const TargetSet targets = t == "all"           ? TargetSet::kAll
                            : t == "cross-layer" ? TargetSet::kCrossLayer
                                                 : TargetSet::kInLayer;
  const int budget = ctx.params.GetInt("budget");
  auto jammer = std::make_unique<ExactJammer>(game.shared_model(), budget, targets);
  const int available = static_cast<int>(jammer->Targets(game.model().initial_positions()).size());
  if (budget > available)
    throw ctx.params.Error("budget", "expected an integer ≤ " + std::to_string(available) +
                                         " (the links of target set '" + t +
                                         "' that are not protected), got " + std::to_string(budget));
  return jammer;
}

}  // namespace gig::mas
