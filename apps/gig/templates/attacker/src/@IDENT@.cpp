// @NAME@: an attacker of the MAS connectivity game (a follower that
// minimises its leader's λ₂ by cutting links), made by `gig new attacker`.
//
// Your logic goes in ChooseCut, the one marked section: which links to cut.
// The rest is what every attacker plugin needs (the class gig calls, its
// parameters and the manifest); change it when your attacker needs more.
//
// Parameters: budget (how many links it cuts, ≥ 1).
#include <algorithm>

#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "gig/plugin.h"

namespace {

// ===== YOUR LOGIC ===========================================================
// The links to cut, as indices into model.links(): `budget` of `candidates`
// (the links that are neither protected nor already gone), in any order.
// `network` is the network the state leaves: its weights are those the
// leader anticipates when it asks, links already jammed and those of lost
// robots removed (weight 0). As written: the `budget` lightest links, a
// heuristic (see Properties below if yours is a best response).
std::vector<int> ChooseCut(const gig::mas::Model& model, const gig::mas::NetworkOf& network,
                           std::vector<int> candidates, int budget) {
  (void)model;
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return network.weights(a) < network.weights(b); });
  candidates.resize(std::min<std::size_t>(budget, candidates.size()));
  return candidates;
}
// ===== END OF YOUR LOGIC ====================================================

class @CLASS@ : public gig::Attacker {
 public:
  @CLASS@(std::shared_ptr<const gig::mas::Model> model, int budget)
      : model_(std::move(model)), budget_(budget) {}

  // An attacker whose cut need not be the worst one. Set exact to true only
  // if ChooseCut always finds a cut no other cut of `budget` links beats.
  gig::FollowerProperties Properties() const override {
    gig::FollowerProperties p = gig::Attacker::Properties();
    p.exact = false;
    return p;
  }

  // What a leader that enumerates (anticipation: enumerate) is robust
  // against: here only the cut it makes. List more cuts to be feared more.
  std::vector<std::shared_ptr<const gig::Action>> Actions(const gig::State& state) const override {
    return {BestResponse(state).action};
  }

  // Its cut at `state` and the λ₂ the leader is left with.
  gig::AttackResponse BestResponse(const gig::State& state) const override {
    // The network the state leaves (never weights from positions alone: the
    // leader's anticipated weights, jammed links and lost robots count, and
    // the state's protected links, the model's and those a designer hardened).
    gig::mas::NetworkOf network = gig::mas::StateNetwork(*model_, gig::mas::AsMas(state));
    std::vector<int> candidates;
    for (int k = 0; k < static_cast<int>(model_->links().size()); ++k)
      if (!network.is_protected[k] && !network.removed[k]) candidates.push_back(k);
    std::vector<int> cut = ChooseCut(*model_, network, candidates, budget_);
    std::sort(cut.begin(), cut.end());

    gig::Json names = gig::Json::array();
    for (int k : cut) {
      const gig::mas::Link& link = model_->links()[k];
      names.push_back({model_->robot_ids()[link.i], model_->robot_ids()[link.j]});
    }
    gig::AttackResponse response;
    response.value = gig::mas::Lambda2Without(*model_, network, cut);  // of the robots still there
    response.evaluations = 1;
    response.action = std::make_shared<gig::mas::LinkCut>(cut, names);
    return response;
  }

 private:
  std::shared_ptr<const gig::mas::Model> model_;
  int budget_;
};

gig::Manifest BuildManifest() {
  gig::PluginSpec spec;
  spec.name = "@NAME@";
  spec.kind = gig::kind::kFollower;
  spec.version = "0.1.0";
  spec.summary = "cuts the budget lightest links it may cut";  // one line, for `gig plugins`
  spec.schema.Int("budget", "how many links it cuts").Default(1).Min(1);
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::mas::MasGame& game = gig::mas::AsMasGame(ctx.game, "@NAME@");
    const int budget = ctx.params.GetInt("budget");
    int cuttable = 0;
    for (const gig::mas::Link& link : game.model().links()) cuttable += !link.is_protected;
    // A check the schema cannot express: reported at the key, with its line.
    if (budget > cuttable)
      throw ctx.params.Error("budget", "expected at most " + std::to_string(cuttable) +
                                           " (the links that are not protected), got " +
                                           std::to_string(budget));
    return std::make_unique<@CLASS@>(game.shared_model(), budget);
  };
  gig::Manifest manifest;
  manifest.library = "gig-@NAME@";
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
