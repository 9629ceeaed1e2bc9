# The node-attack analogue of the paper's case 3: the NAIVE design
# (examples/paper/case3_naive_distance.yaml: the operators maximise λ₂ of the
# intact network and anticipate no attack), assessed like node_case3.yaml by
# `node-exact` (ψ = 1 robot, ugv.3 and ugv.4 protected): it records what the
# worst loss of one robot would leave and never acts on the run.
#
# Measured (70 steps): λ₂ 0.0988 at the end; the worst robot loss (ugv.6)
# leaves 0.0095 (the secure design: 0.0747 and 0.0513).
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

assess: {plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}

solver: {plugin: csdp}
