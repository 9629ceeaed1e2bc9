# A coalition of two jammers as the follower of the paper's case 1
# (examples/paper/case1.yaml, everything else unchanged): case 1's jammer,
# which cuts any one link the model does not protect (ψ = 1), and a second
# jammer that cuts one UAV–UGV link (ψ = 1, targets: cross-layer), cutting
# together. Under rule: team they act as one attacker: their response is the
# union of one cut each that leaves the least λ₂ (the joint worst case over
# the 19 × 12 pairs of their actions), and each operator is robust against
# it (model.md §18).
#
# Result (Release): 70 steps (the step limit, as case 1); final λ₂ 1.9055,
# and 0.9045 under the coalition's joint worst cut (ugv.1–ugv.3 and
# uav.1–ugv.1; case 1 against its one jammer ends at 1.4348). The Nash outcome
# of the two jammers leaves more than the joint worst case at 59 of the 71
# recorded states (at the end 0.9048).
# Every recorded step's team_value is the brute force over all pairs of cuts,
# and its nash_value a point where neither jammer gains alone
# (tests/integration/coalition_test.cpp).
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
        follower:
          plugin: attack-coalition
          rule: team
          attackers:
            - {plugin: jamming-exact, budget: 1, targets: all}
            - {plugin: jamming-exact, budget: 1, targets: cross-layer}
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates:
        concept: stackelberg
        follower:
          plugin: attack-coalition
          rule: team
          attackers:
            - {plugin: jamming-exact, budget: 1, targets: all}
            - {plugin: jamming-exact, budget: 1, targets: cross-layer}

solver: {plugin: csdp}
