# A regulator over a leader over a game of Cournot followers: three levels.
# The regulator R sets a per-unit tax t on every firm (negative: a subsidy)
# for total welfare W = aQ − bQ²/2 − Σ cᵢqᵢ; after each tax it tries, the
# leader L chooses its quantity over its followers' Nash game
# (examples/games_in_games/cournot_leader.yaml), and R values the end by W.
# Both leaders search by parabolic steps (response: local).
# Closed form (docs/markets.md, "The regulator"), n followers, all costs c:
#   t* = −(a − c)/(2n + 1) = −17/3 (n = 1),  Q = (a − c)/b = 8.5,
#   q_L = (a − c − t*)/(2b) = 17/3,  q_F = (a − c − t*)/(2b(n + 1)) = 17/6,
#   W* = (a − c)²/(2b) = 72.25.
model:
  game: market
  a: 20
  b: 2
  firms:
    - {name: L, cost: 3}
    - {name: F1, cost: 3}
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1e-8, max_steps: 5}
  players:
    - name: R
      plugin: market-regulator
      tax: {min: -10, max: 10}
      anticipates:
        concept: stackelberg
        response: local
        follower:
          concept: nash
          schedule: {order: sequential, tolerance: 1e-10, max_steps: 20}
          players:
            - name: L
              plugin: market-firm
              anticipates:
                concept: stackelberg
                response: local
                follower:
                  concept: nash
                  schedule: {order: sequential, tolerance: 1e-10, max_steps: 300}
                  players:
                    - {name: F1, plugin: market-firm}
solver: {plugin: ipopt}
