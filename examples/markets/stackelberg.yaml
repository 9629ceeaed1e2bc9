# Stackelberg duopoly: the leader L chooses its quantity anticipating the
# follower F's best response (its reaction, embedded in L's NLP); F plays its
# best response to L. Closed form (docs/markets.md):
#   q_L = (a − 2c_L + c_F)/(2b) = 10,  q_F = (a + 2c_L − 3c_F)/(4b) = 3,  P = 7.
model:
  game: market
  a: 20
  b: 1
  firms:
    - {name: L, cost: 2}
    - {name: F, cost: 4}
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1e-10, max_steps: 100}
  players:
    - name: L
      plugin: market-firm
      anticipates:
        concept: stackelberg
        anticipation: reaction
        follower: {plugin: market-follower, firm: F}
    - {name: F, plugin: market-firm}
solver: {plugin: ipopt}
