# The paper's case study 4 (section "Case Studies", resilience to GPS
# spoofing, first figure, agent 7): case 1 (examples/paper/case1.yaml, whose comments
# state how the network is read) with a GPS spoofing attack.
#
# Interpretation of what the paper leaves open (see docs/model.md, "Realised
# attacks"):
# - "lasts for 5 time steps from step 9 to 14" with offsets ε(k), k = 9, ..., 14:
#   read as six attacked steps 9–14 (start 9, duration 6), the six offsets the
#   paper lists; the operator detects the attack after step 14 and controls
#   the robot again from step 15.
# - ε(k) is applied at the start of step k, before the players' updates
#   (x(k) = x(k−1) + ε(k)), so the drop shows at step 9 as in the paper.
# - "the horizontal axis ... drawn uniformly from [0, 0.2]": the x offset is
#   U[0, 0.2], y and z offsets are 0; seed 7 (the paper gives no seed).
# - The robot: the one the paper's text names for its figure, agent 7, which
#   is uav.1 in case 1's numbering (UGVs 1–6, UAVs 7 and 8). case4.yaml
#   spoofs the max-degree robot instead (the paper's stated rule).
# - While spoofed the robot is pinned: its operator treats it as fixed and
#   optimises the others (P1's other UAV still moves); other operators see
#   it where it is.
# - "reboot the compromised agent for it returning to the normal state", and
#   "the final configuration is the same as" case 1's: recover: restore, the
#   robot is put back at its pre-attack position on detection, then its
#   operator controls it again. With recover: reboot (back under control
#   from where the attack left it) the run settles at another equilibrium,
#   15–36 % below case 1 under attack, because under the `paper` formulation
#   a layer can only move by affine maps of its shape (docs/model.md §10).
# - Everything else as case 1, including 70 steps.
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
    start: 9
    duration: 6
    robot: uav.1
    offset: {distribution: uniform, lower: [0, 0, 0], upper: [0.2, 0, 0], seed: 7}
    recover: restore
