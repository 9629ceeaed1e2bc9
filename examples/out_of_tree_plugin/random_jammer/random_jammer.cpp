// A seeded random jammer (plugin "random-jammer"), built out of gig's tree:
// an attacker of the MAS connectivity game that cuts `budget` links drawn at
// random from the links it may cut (weight > 0, not protected). The draw is
// made from `seed` afresh on every call, so the same state gets the same cut
// and a run is reproducible.
//
// Parameters: budget (ψ, ≥ 1), seed (≥ 0).
#include <algorithm>
#include <numeric>
#include <random>

#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "gig/plugin.h"

namespace {

using gig::mas::Model;

class RandomJammer : public gig::Attacker {
 public:
  RandomJammer(std::shared_ptr<const Model> model, int budget, unsigned seed)
      : model_(std::move(model)), budget_(budget), seed_(seed) {}

  // An attacker (finite actions, zero-sum) whose reply is no optimum.
  gig::FollowerProperties Properties() const override {
    gig::FollowerProperties p = gig::Attacker::Properties();
    p.exact = false;
    return p;
  }

  // The links it may cut in `network`, ascending: not protected (by the
  // model or a designer), not already removed (jammed, or of a lost robot),
  // of weight > 0.
  std::vector<int> Targets(const gig::mas::NetworkOf& network) const {
    std::vector<int> out;
    for (int k = 0; k < static_cast<int>(model_->links().size()); ++k)
      if (!network.is_protected[k] && !network.removed[k] && network.weights(k) > 0.0)
        out.push_back(k);
    return out;
  }

  // The network the state leaves: the leader's anticipated weights when it
  // has them, links already jammed and lost robots' links removed
  // (gig/mas/network.h), never one computed from the positions alone.
  gig::mas::NetworkOf Network(const gig::State& state) const {
    return gig::mas::StateNetwork(*model_, gig::mas::AsMas(state));
  }

  // Every cut of `budget` target links: what it may do.
  std::vector<std::shared_ptr<const gig::Action>> Actions(const gig::State& state) const override {
    const std::vector<int> targets = Targets(Network(state));
    const int k = std::min<int>(budget_, static_cast<int>(targets.size()));
    std::vector<bool> chosen(targets.size(), false);
    std::fill(chosen.begin(), chosen.begin() + k, true);
    std::vector<std::shared_ptr<const gig::Action>> out;
    do {
      std::vector<int> links;
      for (std::size_t i = 0; i < targets.size(); ++i)
        if (chosen[i]) links.push_back(targets[i]);
      out.push_back(Cut(links));
    } while (std::prev_permutation(chosen.begin(), chosen.end()));
    return out;
  }

  // Not a best response: a random cut, and the λ₂ it leaves.
  gig::AttackResponse BestResponse(const gig::State& state) const override {
    gig::mas::NetworkOf network = Network(state);
    std::vector<int> targets = Targets(network);
    std::mt19937 rng(seed_);
    std::shuffle(targets.begin(), targets.end(), rng);
    targets.resize(std::min<std::size_t>(budget_, targets.size()));
    std::sort(targets.begin(), targets.end());

    gig::AttackResponse response;
    response.value = gig::mas::Lambda2Without(*model_, network, targets);  // of the robots still there
    response.evaluations = 1;
    response.action = Cut(targets);
    return response;
  }

 private:
  std::shared_ptr<const gig::mas::LinkCut> Cut(const std::vector<int>& links) const {
    gig::Json names = gig::Json::array();
    for (int k : links) {
      const auto& link = model_->links()[k];
      names.push_back({model_->robot_ids()[link.i], model_->robot_ids()[link.j]});
    }
    return std::make_shared<gig::mas::LinkCut>(links, names);
  }

  std::shared_ptr<const Model> model_;
  int budget_;
  unsigned seed_;
};

gig::Manifest BuildManifest() {
  gig::PluginSpec spec;
  spec.name = "random-jammer";
  spec.kind = gig::kind::kFollower;
  spec.version = "1.0.0";
  spec.summary = "jams budget links drawn at random (seeded) from the unprotected ones";
  spec.schema.Int("budget", "ψ: how many links it cuts").Default(1).Min(1);
  spec.schema.Int("seed", "seed of the random draw (the same seed, the same cut)")
      .Default(0)
      .Min(0);
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::mas::MasGame& game = gig::mas::AsMasGame(ctx.game, "random-jammer");
    const int budget = ctx.params.GetInt("budget");
    auto jammer = std::make_unique<RandomJammer>(game.shared_model(), budget,
                                                 static_cast<unsigned>(ctx.params.GetInt("seed")));
    // At the start nothing is jammed, lost or hardened: the network of the initial positions.
    const gig::mas::NetworkOf initial =
        gig::mas::StateNetwork(game.model(), gig::mas::MasState(game.model().initial_positions()));
    const int available = static_cast<int>(jammer->Targets(initial).size());
    if (budget > available)
      throw ctx.params.Error("budget", "expected an integer ≤ " + std::to_string(available) +
                                           " (the links that are not protected), got " +
                                           std::to_string(budget));
    return jammer;
  };
  gig::Manifest manifest;
  manifest.library = "gig-random-jammer";
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
