// Random normal-form games from a seed, the same on every machine (the draws
// are gig/finite/seeded_random.h on std::mt19937_64). Integer payoffs from a
// small range make ties, hence degenerate games, likely: what the equilibrium
// algorithms must survive.
#pragma once

#include <cstdint>
#include <vector>

#include "gig/finite/normal_form.h"

namespace gig::finite {

// Every payoff an integer drawn uniformly from [lo, hi], independently, in
// the order player 0's table, player 1's, ... (flat profile order).
NormalFormGame RandomIntegerGame(const std::vector<int>& action_counts, std::int64_t lo,
                                 std::int64_t hi, std::uint64_t seed);

// Every payoff a double drawn uniformly from [lo, hi): generic games.
NormalFormGame RandomRealGame(const std::vector<int>& action_counts, double lo, double hi,
                              std::uint64_t seed);

// A zero-sum game: players 0..N−2 draw integer payoffs from [lo, hi] as in
// RandomIntegerGame, the last player gets minus their sum at each profile.
NormalFormGame RandomZeroSumGame(const std::vector<int>& action_counts, std::int64_t lo,
                                 std::int64_t hi, std::uint64_t seed);

// A pure coordination game: all players have k actions; when they all play
// action a every player gets w_a, an integer drawn from [lo, hi] (lo ≥ 1 so
// that coordinating pays), and 0 otherwise.
NormalFormGame RandomCoordinationGame(int num_players, int num_actions, std::int64_t lo,
                                      std::int64_t hi, std::uint64_t seed);

}  // namespace gig::finite
