// Stackelberg subgame (plugin "stackelberg"): the leader's robust best
// response against the follower it anticipates, i.e. the leader maximises its
// worst case over the follower's actions (paper Theorem 1).
//
//   anticipation: enumerate  — the leader is handed every follower action;
//   anticipation: scenarios  — cutting-set scenario generation (Mutapcic &
//     Boyd 2009): solve with a working set of actions; at the candidate, ask
//     the follower for its best response in the state the leader's program
//     anticipates (gig::AnticipationModel: for the MAS operator the same
//     linearised weights its SDP uses); add that action and solve again while
//     it is worse than the leader's value by more than `tolerance`.
//   anticipation: reaction   — for a follower with a continuous action set
//     (gig::ReactionFunction): the leader is handed the follower's reaction.
// The working set starts from the follower's best response now and the
// actions that bound the leader's previous optimum (one object per player,
// so this warm start is the player's own).
//
// A follower that is a game (gig/game_node.h) is led instead: `response:
// enumerate | local` and `selection: dynamics` (lead_game.h).
#pragma once

#include <memory>
#include <vector>

#include "gig/concept.h"
#include "gig/plugin.h"
#include "stackelberg/lead_game.h"

namespace gig::concepts {

class Stackelberg : public SubgameConcept {
 public:
  enum class Anticipation { kEnumerate, kScenarios, kReaction };
  // How a leader whose follower is a game responds (lead_game.h): by its
  // decisions' kind (kByDecisions: enumerate when it lists them, else local;
  // kPlugin: the leader's own decision, gig/subgame_decision.h).
  enum class GameResponse { kByDecisions, kEnumerate, kLocal, kPlugin };
  Stackelberg(Anticipation anticipation, double tolerance, int max_rounds,
              GameResponse response = GameResponse::kByDecisions, LeadOptions lead = {})
      : anticipation_(anticipation),
        tolerance_(tolerance),
        max_rounds_(max_rounds),
        response_(response),
        lead_(lead) {}

  Response Respond(const PlayerNode& leader, const State& state, Solver& solver) override;
  bool LeadsGames() const override { return true; }
  std::optional<gig::Anticipation> Uses() const override {
    return anticipation_ == Anticipation::kReaction ? gig::Anticipation::kReaction
                                                    : gig::Anticipation::kActionSet;
  }
  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  Response Enumerate(const PlayerNode& leader, const State& state, Solver& solver);
  Response GenerateScenarios(const PlayerNode& leader, const State& state, Solver& solver);

  Anticipation anticipation_;
  double tolerance_;
  int max_rounds_;
  GameResponse response_;
  LeadOptions lead_;  // selection and its starts (lead_game.h)
  std::vector<std::shared_ptr<const Action>> binding_;  // warm start for the next call
};

}  // namespace gig::concepts
