# A leader committing over a game of two followers (games in games, model.md
# §19): L commits to a mixed strategy x over its actions a0, a1; F1 and F2
# see x and play the bimatrix game it induces (their expected payoffs), at
# the pure Nash equilibrium best for L (pure-nash, select: optimistic;
# equal values: the lexicographically first profile). L's commitment is
# computed by its plugin (response: plugin): one LP per pure profile (j, k)
# of F1 and F2, maximising L's expected payoff subject to (j, k) being an
# equilibrium of the induced game, solved by csdp; the best feasible LP wins.
#
# With x = (t, 1 − t): (f0, g0) is an equilibrium for t ≤ 1/3 (L gets t),
# (f1, g0) only at t = 1/2 (L gets 1 + 2t = 2), (f1, g1) for t ≥ 1/2 (L gets
# 2 − t), (f0, g1) never; for 1/3 < t < 1/2 the followers have no pure
# equilibrium. At t = 1/2 both followers are indifferent and the optimistic
# rule takes (f1, g0) over (f1, g1) (2 against 1.5).
#
# Result (measured): L commits to (a0: 0.5, a1: 0.5), F1 plays f1, F2 plays
# g0, L's payoff 2 (the LP for (f1, g0); the LPs for (f0, g0) and (f1, g1)
# give 1/3 and 1.5, the one for (f0, g1) is infeasible). Committing to pure
# actions only (response: enumerate) L gets 1 (a0, followers (f1, g1));
# a1 gives 0. The same values as brute force in
# tests/integration/finite_commitment_test.cpp.
model:
  game: finite
  players:
    - {name: L, actions: [a0, a1]}
    - {name: F1, actions: [f0, f1]}
    - {name: F2, actions: [g0, g1]}
  # One table per player, L's action outermost, then F1's (rows), F2's (columns).
  payoffs:
    L: [[[1, 0], [3, 1]], [[0, 1], [1, 2]]]
    F1: [[[2, 2], [3, 3]], [[2, 1], [1, 2]]]
    F2: [[[0, 2], [1, 2]], [[1, 0], [3, 2]]]
game:
  concept: nash
  schedule: {max_steps: 3}
  players:
    - name: L
      plugin: finite-leader
      anticipates:
        concept: stackelberg
        response: plugin
        follower:
          concept: pure-nash
          favour: L
          select: optimistic
          players:
            - {name: F1, plugin: finite-player}
            - {name: F2, plugin: finite-player}
solver: {plugin: csdp}
