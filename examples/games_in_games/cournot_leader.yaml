# A leader over a game of Cournot followers (games in games): the leader L
# chooses its quantity (its decision, a point of [0, (a − c)/b]); after each
# quantity it tries, its three followers play their own Nash game (each
# firm's best response by Ipopt, in turn, to a fixed point) and L values the
# end by its profit. L searches its quantity by parabolic steps (response:
# local) and commits to the best; the followers' game is then played for real.
# Closed form (docs/markets.md, "Leading a game of firms"), all costs c:
#   q_L = (a − c)/(2b) = 4.25,  q_F = (a − c)/(2b(n + 1)) = 1.0625 (n = 3),
#   P = (a + nc − b q_L)/(n + 1) = 5.125.
model:
  game: market
  a: 20
  b: 2
  firms:
    - {name: L, cost: 3}
    - {name: F1, cost: 3}
    - {name: F2, cost: 3}
    - {name: F3, cost: 3}
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1e-8, max_steps: 5}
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
            - {name: F2, plugin: market-firm}
            - {name: F3, plugin: market-firm}
solver: {plugin: ipopt}
