# The paper's case study 4b (section "Case Studies", resilience to GPS
# spoofing, second figure): case 1 (examples/paper/case1.yaml, whose comments
# state how the network is read) with a GPS spoofing attack after the network
# has reached its equilibrium: from step 35 for 6 steps.
#
# Interpretation of what the paper leaves open (see docs/model.md, "Realised
# attacks"):
# - "launches at step 35 and it lasts for 6 steps": attacked steps 35–40
#   (start 35, duration 6); detected after step 40, controlled again from 41.
# - ε(k) is applied at the start of step k, before the players' updates.
# - The offsets and the robot as in case4.yaml: x offset U[0, 0.2], y and z 0,
#   seed 7; the max-degree robot (weighted degree) at step 35.
# - While spoofed the robot is pinned (its operator does not move it); on
#   detection recover: restore, as in case4.yaml (why: see there).
# - Everything else as case 1, including 70 steps (30 steps after detection
#   to recover).
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}
  layers:
    - name: uav
      altitude: 1.2
      min_distance: 1.0
      links: complete
      robots: [[3, 1], [3, 2]]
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
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}

solver: {plugin: csdp}

events:
  - name: spoofing
    plugin: gps-spoofing
    start: 35
    duration: 6
    robot: max-degree
    offset: {distribution: uniform, lower: [0, 0, 0], upper: [0.2, 0, 0], seed: 7}
    recover: restore
