# A games-in-games market: two leaders play a Nash game among themselves while
# each anticipates its own follower (each leader–follower pair a Stackelberg
# subgame); all four firms sell in one market P = a − bQ. Closed form
# (docs/markets.md): P = (a + 2Σc_L + Σc_F)/(1 + 3N), q_Lᵢ = 2(P − c_Lᵢ)/b,
# q_Fᵢ = (P − c_Fᵢ)/b; here P = 76/7.
model:
  game: market
  a: 50
  b: 1
  firms:
    - {name: L1, cost: 2}
    - {name: F1, cost: 6}
    - {name: L2, cost: 4}
    - {name: F2, cost: 8}
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1e-10, max_steps: 400}
  players:
    - name: L1
      plugin: market-firm
      anticipates:
        concept: stackelberg
        anticipation: reaction
        follower: {plugin: market-follower, firm: F1}
    - {name: F1, plugin: market-firm}
    - name: L2
      plugin: market-firm
      anticipates:
        concept: stackelberg
        anticipation: reaction
        follower: {plugin: market-follower, firm: F2}
    - {name: F2, plugin: market-firm}
solver: {plugin: ipopt}
