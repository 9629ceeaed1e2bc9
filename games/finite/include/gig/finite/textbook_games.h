// The textbook two-player games, with the payoffs of the usual presentations
// (e.g. Osborne & Rubinstein, "A Course in Game Theory", ch. 2; Shoham &
// Leyton-Brown, "Multiagent Systems", §3.2). Row player first.
#pragma once

#include "gig/finite/normal_form.h"

namespace gig::finite {

// Heads/tails; the row player wins 1 on a match, loses 1 otherwise.
// Unique equilibrium: both uniform.
NormalFormGame MatchingPennies();

// Actions (opera, football); row prefers opera (2, 1), column football
// (1, 2), 0 when they miss each other. Equilibria: both pure coordinations
// and the mixed one, row (2/3, 1/3), column (1/3, 2/3).
NormalFormGame BattleOfTheSexes();

// Actions (cooperate, defect); payoffs R = 3, S = 0, T = 5, P = 1.
// Defect strictly dominates: unique equilibrium (defect, defect).
NormalFormGame PrisonersDilemma();

// Actions (rock, paper, scissors), zero-sum, win 1 / lose 1 / tie 0.
// Unique equilibrium: both uniform.
NormalFormGame RockPaperScissors();

}  // namespace gig::finite
