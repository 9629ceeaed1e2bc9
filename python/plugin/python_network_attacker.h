// A Python attacker that removes robots or values its actions by its own
// rule (follower "python:<module>.<Class>" whose class declares
// action_items with "robots", or value_rule None: declared_action.h).
//
// gig keeps what the declaration says: the candidates (links: its targets,
// not protected, in the network; robots: alive, none of its
// `protected_robots`), the action set (every subset of min(ψ, candidates)
// of them, links and robots together), and the value: under
// "remaining-network" gig computes λ₂ of the network that remains, removed
// robots gone (gig::mas::Lambda2AfterAttack), and a "value" the class
// returns must agree with it; under its own rule the class returns "value"
// and gig never recomputes it.
#pragma once

#include <memory>
#include <set>
#include <string>

#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "interpreter.h"
#include "target_set.h"

namespace gig::python {

class PythonNetworkAttacker : public Attacker {
 public:
  PythonNetworkAttacker(std::shared_ptr<const mas::Model> model, int budget, mas::TargetSpec targets,
                        std::set<int> protected_robots, ActionDeclaration declaration,
                        std::shared_ptr<PyRef> instance, std::string name, bool exact);

  FollowerProperties Properties() const override;
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  AttackResponse BestResponse(const State& state) const override;

 protected:
  // λ₂ of the state's network after `attack` (the remaining-network rule).
  double RuleValue(const State& state, const mas::NetworkAttack& attack) const;
  const mas::Model& model() const { return *model_; }

 private:
  struct Candidates {
    std::vector<int> links, robots;
  };
  Candidates CandidatesAt(const mas::MasState& state) const;
  std::shared_ptr<const mas::NetworkAttack> MakeAttack(std::vector<int> links,
                                                       std::vector<int> robots) const;

  std::shared_ptr<const mas::Model> model_;
  int budget_;
  mas::TargetSpec targets_;
  std::set<int> protected_robots_;
  ActionDeclaration declaration_;
  std::shared_ptr<PyRef> instance_;
  std::string name_;
  bool exact_;
};

// Under "remaining-network", the value of any action too (warm starts, the
// certificate's enumeration).
class PythonRuledNetworkAttacker : public PythonNetworkAttacker, public ActionEvaluation {
 public:
  using PythonNetworkAttacker::PythonNetworkAttacker;
  double ValueAfter(const State& state, const Action& action) const override;
};

}  // namespace gig::python
