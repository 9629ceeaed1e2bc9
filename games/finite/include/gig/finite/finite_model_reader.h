// Reading the finite game's `model` section (plugin "finite") in one of
// three forms, exactly one of them given:
//
//   players: [{name: row, actions: [U, D]}, {name: col, actions: [L, R]}]
//   payoffs: {row: [[3, 0], [5, 1]], col: [[3, 5], [0, 1]]}
//       one table per player, nested one level per player (row's action
//       outermost): a matrix for two players, a list of matrices for three;
//   generate: {kind: random | zero-sum | coordination, actions: [m, n], seed: S,
//              low: 1, high: 9}
//       integer payoffs from [low, high] (gig/finite/game_generators.h);
//       players row, col (two) or p1, p2, ... (otherwise), actions a1, a2, ...;
//   textbook: matching-pennies | battle-of-the-sexes | prisoners-dilemma |
//             rock-paper-scissors   (gig/finite/textbook_games.h), players row, col.
//
// `start: {row: [1, 0], ...}` sets some players' initial mixed strategies
// (the others start uniform). Every problem is a ConfigError with the key
// path and line: shapes, non-finite payoffs, names, probabilities.
#pragma once

#include "gig/finite/finite_game.h"
#include "gig/params.h"

namespace gig::finite {

Schema FiniteModelSchema();
NamedGame ReadFiniteModel(const Params& params);

}  // namespace gig::finite
