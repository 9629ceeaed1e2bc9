# Random failures ANTICIPATED: case 3 under the distance reading of the
# weight, as in examples/attacks/random_failures.yaml, but each operator now
# anticipates the random failures themselves instead of a jammer: each of the
# six UAV–UGV links fails independently with probability 0.1, and each
# operator maximises the EXPECTED λ₂ over all 2⁶ = 64 failure patterns, the
# sample-average program of docs/model.md §21 (one attack LMI and one α_s per
# pattern, the objective Σ_s P(s) α_s). `anticipation: reaction`: the
# follower's reaction to any move is its weighted set of patterns.
#
# Assessed by the same random failures (the expected λ₂, run.json
# summary.follower_value), compared with its CVaR₀.₁ and the jammer of
# ψ = 2 that random_failures.yaml's operators anticipate. The numbers are in
# docs/model.md §21 ("Anticipated as a scenario set"), measured with this
# file; `gig designs` on it compares this design with the naive one.
#
# With `measure: cvar, alpha: 0.1` under anticipates (a --set of
# game.players[i].anticipates.follower.measure and .alpha), the operators
# maximise CVaR₀.₁ instead, the same program with t and z_s added (§21).
# `measure: quantile` cannot be anticipated (not concave): an error at
# game.players[i].anticipates.follower.measure.
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 1.0, c2: 1.2, of: distance}
  layers:
    - name: uav
      altitude: 1.2
      min_distance: 1.0
      links: complete
      robots: [[3, 1]]
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: [[1, 2], [1, 3], [2, 3], [4, 5], [4, 6], [5, 6], [3, 4]]
      robots: [[0, 0], [0, 1.5], [1, 0], [2, 0], [3, -1.5], [3, 0]]
  cross_layer: {links: complete, min_distance: 1.2}
  protected_links: [[ugv.3, ugv.4]]

game:
  concept: nash
  schedule: {order: sequential, tolerance: 1.0e-6, max_steps: 70}
  players:
    - name: P1
      plugin: mas-operator
      controls: [uav]
      period: 2
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        anticipation: reaction
        follower: {plugin: random-failures, p: 0.1, targets: cross-layer}
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        anticipation: reaction
        follower: {plugin: random-failures, p: 0.1, targets: cross-layer}

assess: {plugin: random-failures, p: 0.1, targets: cross-layer}
compare:
  - {name: cvar, plugin: random-failures, p: 0.1, targets: cross-layer, measure: cvar, alpha: 0.1}
  - {name: jammer, plugin: jamming-exact, budget: 2, targets: cross-layer}

solver: {plugin: csdp}
