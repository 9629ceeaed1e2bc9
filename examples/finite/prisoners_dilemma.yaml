# The prisoner's dilemma (R = 3, S = 0, T = 5, P = 1) under Nash best-response
# dynamics: each player in turn plays a pure best response to the other's
# current mixed strategy. Defect strictly dominates (5 > 3, 1 > 0), so from
# the uniform start both defect at step 1 and stay: NashConv 0, payoffs (1, 1).
model:
  game: finite
  players:
    - {name: row, actions: [cooperate, defect]}
    - {name: col, actions: [cooperate, defect]}
  payoffs:
    row: [[3, 0], [5, 1]]
    col: [[3, 5], [0, 1]]
game:
  concept: nash
  schedule: {max_steps: 20}
  players:
    - {name: row, plugin: finite-player}
    - {name: col, plugin: finite-player}
