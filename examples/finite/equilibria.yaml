# Every extreme Nash equilibrium of the battle of the sexes: (opera, opera),
# (football, football) and the mixed one, row (2/3, 1/3), col (1/3, 2/3),
# recorded in step 1 (moves[0].details.equilibria); the state is set to the
# first one found.
model:
  game: finite
  textbook: battle-of-the-sexes
game:
  concept: all-equilibria
  players:
    - {name: row, plugin: finite-player}
    - {name: col, plugin: finite-player}
