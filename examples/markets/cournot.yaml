# Three-firm Cournot competition: inverse demand P = a − bQ, constant marginal
# costs. Every firm best-responds (an Ipopt NLP) to the others' quantities,
# in turn, until no quantity changes (Nash best-response dynamics).
# Closed form (docs/markets.md): P = (a + Σc)/(N + 1), qᵢ = (P − cᵢ)/b;
# here P = 40 and q = (15, 10, 5).
model:
  game: market
  a: 100
  b: 2
  firms:
    - {name: F1, cost: 10}
    - {name: F2, cost: 20}
    - {name: F3, cost: 30}
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1e-10, max_steps: 300}
  players:
    - {name: F1, plugin: market-firm}
    - {name: F2, plugin: market-firm}
    - {name: F3, plugin: market-firm}
solver: {plugin: ipopt}
