# The paper's case study 3 (section "Case Studies", the comparison with a
# design that ignores attacks): the SECURE design. One UAV (operator P1) and
# six UGVs (operator P2) against a jammer that cuts the two most critical
# cross-layer links (ψ = 2, 𝒜 = the UAV–UGV links). The design that does not
# anticipate attacks is case3_naive.yaml.
#
# Interpretation of what the paper leaves open or misprints (see docs/model.md):
# - Weights: the paper's f of SQUARED distance with δ = 0.1, c₁ = 1, c₂ = 1.2
#   ("a lower range of communication"), no cap, no cut-off, as in case 1.
#   With the UAV at altitude 1.2 every UAV–UGV squared distance is ≥ 1.44, so
#   a cross-layer weight is at most f(1.44) ≈ 0.0063 and λ₂ ≤ 0.044: the
#   paper's magnitudes (0.48 naive, 0.17 secure after two cuts) cannot come
#   from these parameters; docs/model.md says what does and does not hold.
# - "The number of agents in the upper layer is reduced to 1": the UAV kept is
#   the first of case 1, starting at (3, 1); the paper calls it agent 7.
# - "Other settings are the same": layers, UGV starts and links, the
#   protected link (3, 4), periods 2 and 4, d = 0.2, formulation `paper`.
# - 70 steps, as case 1.
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 1.0, c2: 1.2}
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

solver: {plugin: csdp}
