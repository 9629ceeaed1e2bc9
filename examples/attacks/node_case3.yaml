# The node-attack analogue of the paper's case 3 (examples/paper/case3.yaml):
# the SECURE design, assessed against an attacker that removes one robot.
# One UAV (operator P1) and six UGVs (operator P2). The operators anticipate
# the jammer of case 3 (two cross-layer links, ψ = 2); `assess` records at
# every step what the worst loss of ONE robot would leave (`node-exact`,
# ψ = 1): λ₂ of the other robots, without every link of the lost one. The
# robots at the ends of the protected link (ugv.3, ugv.4) are protected from
# it too. The naive design is node_case3_naive.yaml.
#
# Assessment only: the operators anticipate link cuts, not robot losses
# (their anticipation of robot attacks is not part of this example).
# Weights as case3_distance.yaml (f of the 3-D distance: under the paper's
# reading every cross-layer weight is below 0.0063 and λ₂ below 1e-7).
#
# Measured (70 steps): λ₂ 0.0747 at the end; the worst robot loss (ugv.5)
# leaves 0.0513. The naive design ends at λ₂ 0.0988, and its worst loss
# (ugv.6) leaves 0.0095: secure keeps 5× more under the attack and has 24 %
# less λ₂ without one. tests/unit/attackers/node/examples_test.cpp
# checks this from run.json against its own brute force.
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

assess: {plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}

solver: {plugin: csdp}
