// Optional capability of a Game: a seeded, feasible perturbation of some
// parts of a state (the ids players declare through gig::StateControl). A
// leader of a game uses it to find more than one equilibrium of its
// subgame (stackelberg's `selection: pessimistic | optimistic`): the
// subgame is played from the state and from perturbations of its players'
// parts, as `gig explore` starts runs from perturbed models.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"

namespace gig {

class GIG_API StatePerturbation {
 public:
  virtual ~StatePerturbation();
  // `state` with each of `parts` moved at random by at most `scale` (the
  // game's units), the same for the same seed; every constraint the state
  // met still holds. Parts it does not know are left as they are. Throws
  // gig::Error when no such state is found.
  virtual std::unique_ptr<State> PerturbedState(const State& state,
                                                const std::vector<std::string>& parts,
                                                std::uint64_t seed, double scale) const = 0;
};

}  // namespace gig
