# Matching pennies under Nash best-response dynamics: no pure equilibrium, so
# pure best responses cycle (heads/tails round and round) and the run ends at
# the step limit, not converged. Its only equilibrium is both uniform; see
# matching_pennies_fictitious_play.yaml for dynamics that approach it.
model:
  game: finite
  textbook: matching-pennies
game:
  concept: nash
  schedule: {max_steps: 12}
  players:
    - {name: row, plugin: finite-player}
    - {name: col, plugin: finite-player}
