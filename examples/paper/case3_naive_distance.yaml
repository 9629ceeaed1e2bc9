# Case study 3, naive design (case3_naive.yaml), under a VARIANT reading of the
# weight: f of the 3-D DISTANCE, not of its square (`of: distance`), so that
# c₁ = 1 and c₂ = 1.2 are distances. A UAV 1.2 above a UGV then has weight
# δ = 0.1 instead of 0.0063, and λ₂ is a number a solver can resolve (under
# the default reading it stays below 1e-7 from the start for the secure
# design). Everything else is case3_naive.yaml; docs/model.md compares both readings
# with the paper.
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
      anticipates: none
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates: none

assess: {plugin: jamming-exact, budget: 2, targets: cross-layer}

solver: {plugin: csdp}
