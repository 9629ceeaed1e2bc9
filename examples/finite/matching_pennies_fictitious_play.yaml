# Matching pennies under fictitious play: every round both players
# best-respond to the other's empirical frequencies, which approach the
# uniform equilibrium slowly (NashConv about t^(−1/2), docs/finite.md).
# Started from (heads, heads) as the first play.
model:
  game: finite
  textbook: matching-pennies
  start: {row: [1, 0], col: [1, 0]}
game:
  concept: fictitious-play
  schedule: {tolerance: 0.05, max_steps: 2000}
  players:
    - {name: row, plugin: finite-player}
    - {name: col, plugin: finite-player}
