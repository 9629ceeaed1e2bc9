# The coalition of examples/games_in_games/coalition_team.yaml under
# rule: nash: the two jammers of case 1 (any one unprotected link, ψ = 1; one
# UAV–UGV link, ψ = 1) cut links on their own, each best-responding to the
# other's cut (best-response dynamics from no cuts, in order, until neither
# changes). The operators anticipate where those dynamics end (scenario
# generation asks the coalition's best response); that outcome never leaves
# less than the joint worst case of rule: team (model.md §18).
#
# Result (Release): 70 steps; final λ₂ 1.9052, and 0.9047 under the Nash
# outcome (ugv.1–ugv.3 and uav.1–ugv.1), while the joint worst case at that
# state leaves 0.9044: operators who anticipate jammers acting on their own
# are less robust against the two acting as a team. The two values differ at
# 61 of the 71 recorded states.
# At every recorded step neither jammer can lower λ₂ by changing its own cut
# alone, and team_value is the brute force over all pairs of cuts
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
          rule: nash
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
          rule: nash
          attackers:
            - {plugin: jamming-exact, budget: 1, targets: all}
            - {plugin: jamming-exact, budget: 1, targets: cross-layer}

solver: {plugin: csdp}
