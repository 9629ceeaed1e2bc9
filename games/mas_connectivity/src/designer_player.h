// The network designer (plugin "mas-designer"): chooses which k links to
// protect (harden) beyond the model's protected_links, anticipating the game
// its leadership starts (config: anticipates: {concept: stackelberg,
// response: enumerate, follower: <a game of the operators>}).
//
// Its decisions (gig::FiniteDecisions) are every k-subset of its candidate
// links, each the move "the protected set is the model's ∪ this subset"
// (LinkProtection, absolute), in lexicographic order of the subsets' link
// indices (the model's link order: in-layer links layer by layer, then the
// cross-layer ones). Its value in a state (gig::CertifiableValue) is λ₂ under
// its `assess` attacker's best response there, which honours the state's
// protected set. It controls the part "protected-links", no robot.
//
// Parameters: protect (k), links (its candidates: all = every link the model
// does not protect, or [[id, id], ...]), assess (the attacker that values a
// state, e.g. {plugin: jamming-exact, budget: 1}).
#pragma once

#include <memory>
#include <set>
#include <vector>

#include "gig/follower.h"
#include "gig/leader_decisions.h"
#include "gig/mas/mas_game.h"
#include "gig/player.h"

namespace gig::mas {

class DesignerPlayer : public Player,
                       public FiniteDecisions,
                       public CertifiableValue,
                       public StateControl {
 public:
  DesignerPlayer(std::shared_ptr<const Game> game, std::vector<int> candidates, int protect,
                 std::shared_ptr<Follower> assess);

  // It solves no program and anticipates no follower's actions directly:
  // its follower is a game it leads through its decisions.
  PlayerProperties Properties() const override;
  // Without a subgame (no leadership): stay, valued by ValueAt.
  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  // Every `protect`-subset of the candidates, in lexicographic order; the
  // same list in every state.
  std::vector<std::shared_ptr<const Move>> Decisions(const State& state) const override;
  // λ₂ after the reply's cut, or (reply null) under assess's best response.
  double ValueAt(const State& state, const FollowerResponse* reply) const override;
  std::vector<std::string> Controls() const override { return {kProtectedLinksPart}; }

  const std::vector<int>& candidates() const { return candidates_; }
  int protect() const { return protect_; }
  // The move protecting `links` (model link indices) beyond the model's.
  std::shared_ptr<const LinkProtection> ProtectionMove(const std::set<int>& links) const;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Game> game_;
  const MasGame& mas_;
  std::vector<int> candidates_;  // ascending model link indices, none protected by the model
  int protect_;
  std::shared_ptr<Follower> assess_;
};

// The most decisions (C(candidates, protect)) a designer may list.
inline constexpr double kMaxDesignerDecisions = 1e6;

}  // namespace gig::mas
