# Lemke–Howson from every label (40 runs) on a random 20×20 game: too large
# for all-equilibria (its memory plan, a worst case of 4·10⁷ equilibria, asks
# for about 255 GiB and is refused), a few milliseconds for the pivoting. Each run's label, pivots and the
# equilibrium it reached are in step 1 (moves[0].details.runs), the distinct
# equilibria in moves[0].details.equilibria; the players end at the first
# run's. Lemke–Howson finds some equilibria, not necessarily all.
model:
  game: finite
  generate: {kind: random, actions: [20, 20], seed: 7}
game:
  concept: lemke-howson
  players:
    - {name: row, plugin: finite-player}
    - {name: col, plugin: finite-player}
