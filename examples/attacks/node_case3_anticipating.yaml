# The node-attack analogue of the paper's case 3, secure against the robot
# attacker itself: as node_case3.yaml, but each operator anticipates
# `node-exact` (the loss of one robot, ugv.3 and ugv.4 protected) instead of
# the jammer. Its program then holds one LMI per robot it may lose, over the
# robots that remain (docs/model.md §2a, "Anticipating robot attacks").
# `assess` records the same attacker at every step.
#
#   gig run examples/attacks/node_case3_anticipating.yaml
#
# Measured (70 steps): λ₂ 0.1038 at the end; the worst robot loss (ugv.5)
# leaves 0.0994. Against the naive design (node_case3_naive.yaml: λ₂ 0.0988,
# its worst loss, ugv.6, leaves 0.0095) anticipating the loss keeps 10×
# more under it, and in this start costs nothing without one.
# tests/unit/attackers/node/examples_test.cpp checks this from run.json
# against its own brute force.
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
        follower: {plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        follower: {plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}

assess: {plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}

solver: {plugin: csdp}
