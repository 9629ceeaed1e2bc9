// What the jamming attackers share: a budget ψ, a target set 𝒜 (target_set.h),
// the action set a Stackelberg leader anticipates (every ψ-subset of the
// candidates, enumerated), and the recording of a best response.
//
// When fewer candidates than ψ have weight > 0 (links at weight 0 under
// `cutoff_beyond_c2`), every attacker cuts all of them; the response's details
// then say so ("budget_lowered": true, with "budget", "cut" and "candidates").
#pragma once

#include <memory>
#include <string>

#include "cut_search.h"
#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "gig/plugin.h"
#include "target_set.h"

namespace gig::mas {

class JammingAttacker : public Attacker, public ActionEvaluation, public MemoryEstimate {
 public:
  JammingAttacker(std::shared_ptr<const Model> model, int budget, TargetSpec targets);

  // Every ψ-subset of the candidates at `state`, in lexicographic order
  // (ψ lowered to the number of candidates when fewer).
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  // Both see the state's network (StateNetwork): realised cuts and lost
  // robots removed, the state's protected links (the model's and those a
  // designer hardened) never cut, and a leader's anticipated state judged
  // with the weights its program uses.
  AttackResponse BestResponse(const State& state) const override;
  double ValueAfter(const State& state, const Action& action) const override;
  // The best response when the links have these weights (one per model link).
  AttackResponse BestResponseGiven(const Eigen::VectorXd& link_weights) const;
  // The best response on a cut graph (GraphGiven / GraphOf): what each
  // jamming attacker implements.
  virtual AttackResponse BestResponseOn(const CutGraph& graph) const = 0;

  // The links this attacker may cut at `positions` (weight > 0, not
  // protected, in the target set), ascending. `is_protected`: per model link,
  // a state's protected set (NetworkOf::is_protected); empty: the model's.
  std::vector<int> Targets(const Eigen::MatrixXd& positions) const;
  std::vector<int> TargetsGiven(const Eigen::VectorXd& link_weights,
                                const std::vector<bool>& is_protected = {}) const;
  int budget() const { return budget_; }
  // The dense spectra of its search (memory_plan.h), SpectraHeldAtOnce at a time.
  MemoryPlan PlannedMemory() const override;
  virtual int SpectraHeldAtOnce() const { return 1; }
  const TargetSpec& targets() const { return targets_; }
  const Model& model() const { return *model_; }

 protected:
  CutGraph GraphGiven(const Eigen::VectorXd& link_weights,
                      const std::vector<bool>& is_protected = {}) const;
  // The network of `state` (its protected set honoured); with lost robots,
  // that of the others, renumbered.
  CutGraph GraphOf(const MasState& state) const;
  std::shared_ptr<const LinkCut> MakeCut(const std::vector<int>& links) const;
  // The model's link indices of a cut found on `graph`.
  static std::vector<int> ModelLinks(const CutGraph& graph, const std::vector<int>& links);
  // The response for `cut` on `graph`, its details holding the search figures.
  AttackResponse Respond(const CutGraph& graph, const CutResult& cut,
                         const std::string& method) const;

 private:
  std::shared_ptr<const Model> model_;
  int budget_;
  TargetSpec targets_;
};

// The shared keys (budget, targets) and their semantic checks at creation:
// targets parsed against the model, budget ≤ the candidates at the initial
// positions (error at `budget` otherwise).
void AddJammingParams(Schema& schema);
struct JammingParams {
  int budget = 1;
  TargetSpec targets;
};
JammingParams ParseJammingParams(const CreateContext& ctx, const MasGame& game);

}  // namespace gig::mas
