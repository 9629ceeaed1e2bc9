# Matching pennies between two logit players (the out-of-tree plugin
# logit_player/): each answers with its logit response, σ(a) ∝ exp(λ·u(a)).
# By the game's symmetry the only logit quantal response equilibrium is both
# players uniform, which is also the game's Nash equilibrium: the run comes to
# rest there from any start, with NashConv 0 (each logit step is a contraction
# at λ = 0.5: it shrinks the distance to uniform by about λ). (Pure best responses cycle instead:
# examples/finite/matching_pennies.yaml.)
model:
  game: finite
  textbook: matching-pennies
  start: {row: [0.9, 0.1], col: [0.2, 0.8]}  # far from the equilibrium
game:
  concept: nash
  schedule: {order: simultaneous, tolerance: 1.0e-10, max_steps: 200}
  players:
    - {name: row, plugin: logit, rationality: 0.5}
    - {name: col, plugin: logit, rationality: 0.5}
