# Commitment beats Nash (Conitzer & Sandholm, EC 2006): the leader `row`
# (payoffs [[2, 4], [1, 3]]) strictly prefers U, so the only Nash
# equilibrium is (U, L) with the leader's payoff 2. Committing to (½, ½)
# leaves the follower `col` (payoffs [[1, 0], [0, 1]]) indifferent; it breaks
# the tie for the leader (R), who gets 4·½ + 3·½ = 3.5. The leader solves one
# LP per follower reply (csdp, the conic family's default); col is played
# too, breaking its ties in row's favour.
model:
  game: finite
  players:
    - {name: row, actions: [U, D]}
    - {name: col, actions: [L, R]}
  payoffs:
    row: [[2, 4], [1, 3]]
    col: [[1, 0], [0, 1]]
game:
  concept: nash
  schedule: {max_steps: 10}
  players:
    - name: row
      plugin: finite-player
      anticipates:
        concept: stackelberg
        follower: {plugin: finite-follower, player: col}
    - {name: col, plugin: finite-player, favour: row}
