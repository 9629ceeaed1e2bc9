// Pure Nash equilibria of the game some players of a finite game play among
// themselves, every other player keeping its mixed strategy (e.g. two
// followers after their leader committed to x), and which of them a rule
// selects. Everything is enumerated: no sampling, no solver.
//
// Equilibrium: no player of `among` gains more than the tie tolerance
// (kTieTolerance × its payoff range, gig/finite/best_reply.h) by changing
// its own action, the others of `among` keeping theirs.
// Selection for a `favour`ed player (Basilico, Coniglio & Gatti, "Methods for
// finding leader–follower equilibria with multiple followers", AAMAS 2016:
// optimistic and pessimistic) over the pure equilibria only:
//   optimistic — the best for `favour` (its expected payoff v), pessimistic —
//   the worst; every equilibrium within the tie tolerance of favour's payoff
//   range of the best (worst) v counts as equally good, and the first of
//   them in lexicographic order of the actions (among[0]'s action most
//   significant) is selected. Without a favoured player: the first.
// A game among them with no pure equilibrium selects nothing (it has mixed
// ones; see the callers for what that means).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "gig/finite/mixed_profile.h"
#include "gig/finite/normal_form.h"

namespace gig::finite {

enum class EquilibriumRule { kOptimistic, kPessimistic };
const char* ToString(EquilibriumRule rule);

// The most pure profiles of `among` enumerated; more is refused (gig::Error).
inline constexpr std::size_t kMaxPureProfilesAmong = std::size_t{1} << 20;

// `profile` with player among[i] playing actions[i] for sure.
MixedProfile WithPureActions(const MixedProfile& profile, const std::vector<int>& among,
                             const std::vector<int>& actions);

// Whether `actions` (one per player of `among`) is an equilibrium among them.
bool IsPureEquilibriumAmong(const NormalFormGame& game, const MixedProfile& profile,
                            const std::vector<int>& among, const std::vector<int>& actions);

// Every equilibrium among them, in lexicographic order. Throws gig::Error
// when `among` is empty, repeats or names no player, or has more than
// kMaxPureProfilesAmong profiles.
std::vector<std::vector<int>> PureEquilibriaAmong(const NormalFormGame& game,
                                                  const MixedProfile& profile,
                                                  const std::vector<int>& among);

struct SelectedEquilibrium {
  std::vector<int> actions;     // per player of `among`
  double favoured_value = 0.0;  // favour's expected payoff there (0 without favour)
  std::size_t equilibria = 0;   // how many pure equilibria there were
};

// The equilibrium `rule` selects for `favour` (−1: none, the first);
// nullopt when there is no pure equilibrium.
std::optional<SelectedEquilibrium> SelectPureEquilibrium(const NormalFormGame& game,
                                                         const MixedProfile& profile,
                                                         const std::vector<int>& among, int favour,
                                                         EquilibriumRule rule);

}  // namespace gig::finite
