# The paper's case study 3 (section "Case Studies"): the NAIVE design. The
# operators of case3.yaml maximise λ₂ of the intact network and anticipate no
# attack (`anticipates: none`). `assess` records at every step what the
# worst two cross-layer cuts (the attacker of case3.yaml) would leave; it
# never acts on the run.
#
# Interpretation: as case3.yaml (see the comments there and docs/model.md).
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
