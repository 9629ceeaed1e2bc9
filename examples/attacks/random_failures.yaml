# Random failures as a follower: case 3's SECURE design under the distance
# reading of the weight (examples/paper/case3_distance.yaml: each operator
# anticipates a jammer cutting the two most critical cross-layer links)
# assessed under random failures instead: each of the six UAV–UGV links
# fails independently with probability 0.1.
#
# `assess` records at every step the expected λ₂ of the network that remains
# (all 2⁶ = 64 failure patterns enumerated, each weighted by its
# probability); `compare` records beside it the CVaR of the worst 10 % of
# patterns, the 10 % quantile (its action is the pattern at the quantile)
# and, for scale, the jammer's worst two cuts. None of them acts on the run.
#
# At the last step (step 70, measured with this file): λ₂ with no failure
# 0.0747; expected λ₂ under random failures 0.0674 (run.json
# summary.follower_value); CVaR₀.₁ 0.0429; 10 % quantile 0.0501 (the pattern:
# uav.1–ugv.4 failed); after the jammer's worst two cuts 0.0253.
#
# The follower is exact here (6 links ≤ exact_up_to), so `gig designs` can
# compare this secure design with the naive one under random failures:
#   gig designs examples/attacks/random_failures.yaml
# (measured: expected λ₂ at the end 0.0674 secure, 0.0890 naive, 0.0690 for
# the team: the design made robust to the jammer's worst two cuts keeps less
# connectivity on average when links fail at random; value of security
# −0.0216).
# Random failures are nature, not an adversary: no operator can anticipate
# them by the least value over their patterns (that would be the worst
# case, all six links failed), and composition refuses it.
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
        follower: {plugin: jamming-exact, budget: 2, targets: cross-layer}
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 2, targets: cross-layer}

assess: {plugin: random-failures, p: 0.1, targets: cross-layer}
compare:
  - {name: cvar, plugin: random-failures, p: 0.1, targets: cross-layer, measure: cvar, alpha: 0.1}
  - {name: quantile, plugin: random-failures, p: 0.1, targets: cross-layer, measure: quantile, alpha: 0.1}
  - {name: jammer, plugin: jamming-exact, budget: 2, targets: cross-layer}

solver: {plugin: csdp}
