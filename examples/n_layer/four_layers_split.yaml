# Four layers, four players, one layer split between two players, 23 robots:
# fixed high-altitude relays, high UAVs, low UAVs and UGVs, the UGV layer
# divided into two groups (the paper's remark that G₂ may be "divided into two
# groups", each with its own operator).
#
# What this case shows:
# - A layer no player controls: the relays (e.g. tethered balloons) stay
#   where they are; the run says so once at the start (stderr and run.json
#   `notes`). The four players are the two UAV operators and the two UGV
#   groups, West and East.
# - Two players sharing a layer: West and East each keep their robots at
#   least `min_distance` from every UGV of the layer, including the other
#   group's, which they treat as fixed when they update.
#
# Choices and why:
# - Formulation `linearized`: under `paper` every player here is frozen (the
#   robots it treats as fixed span 3-D: docs/model.md §3, §11).
# - `safeguard: true`: a step is kept only if λ₂ under the exact worst single
#   cut (exact weights) does not decrease; otherwise it is halved, up to 4
#   times, else the player stays.
# - Weights: c₁ = 4, c₂ = 16 (weight 1 at distance 2, 0.1 at distance 4); the
#   layers are 2 apart vertically.
# - Links are listed: a relay triangle over a ring of high UAVs, each relay
#   linked to two high UAVs; each high UAV to the two low UAVs below it; the
#   low UAVs in a ring of six, each linked to the two or three UGVs below it;
#   the UGVs on a 2 × 5 grid. 54 links, no bridge. Every link may be cut except
#   the grid's middle rung ugv.3–ugv.8, which joins West (ugv.3) and East
#   (ugv.8).
# - The split: West = ugv.1, ugv.2, ugv.3, ugv.6, ugv.7 (x ≤ 3 on the first
#   row, x ≤ 1.5 on the second); East = the other five.
# - Periods: UAVs 2, UGV groups 4 (the paper's 2c₁ = c₂); sequential order in
#   the order listed.
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 4.0, c2: 16.0}
  layers:
    - name: relay
      altitude: 6.0
      min_distance: 2.0
      links: [[1, 2], [2, 3], [1, 3]]
      robots: [[0, 1.5], [3, 1.5], [6, 1.5]]
    - name: high
      altitude: 4.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [3, 4], [4, 1]]
      robots: [[0, 0], [6, 0], [6, 3], [0, 3]]
    - name: low
      altitude: 2.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [4, 5], [5, 6], [1, 4], [3, 6]]
      robots: [[0, 0], [3, 0], [6, 0], [0, 3], [3, 3], [6, 3]]
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [3, 4], [4, 5], [6, 7], [7, 8], [8, 9], [9, 10],
              [1, 6], [2, 7], [3, 8], [4, 9], [5, 10]]
      robots: [[0, 0.5], [1.5, 0.5], [3, 0.5], [4.5, 0.5], [6, 0.5],
               [0, 2.5], [1.5, 2.5], [3, 2.5], [4.5, 2.5], [6, 2.5]]
  cross_layer:
    min_distance: 1.5
    links: [[relay.1, high.1], [relay.1, high.4], [relay.2, high.1], [relay.2, high.2],
            [relay.3, high.2], [relay.3, high.3],
            [high.1, low.1], [high.1, low.2], [high.2, low.2], [high.2, low.3],
            [high.3, low.6], [high.3, low.5], [high.4, low.4], [high.4, low.5],
            [low.1, ugv.1], [low.1, ugv.2], [low.2, ugv.2], [low.2, ugv.3], [low.2, ugv.4],
            [low.3, ugv.4], [low.3, ugv.5], [low.4, ugv.6], [low.4, ugv.7],
            [low.5, ugv.7], [low.5, ugv.8], [low.5, ugv.9], [low.6, ugv.9], [low.6, ugv.10]]
  protected_links: [[ugv.3, ugv.8]]

game:
  concept: nash
  schedule: {order: sequential, tolerance: 1.0e-6, max_steps: 24, safeguard: true,
             safeguard_halvings: 4}
  players:
    - name: High
      plugin: mas-operator
      controls: [high]
      period: 2
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: Low
      plugin: mas-operator
      controls: [low]
      period: 2
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: West
      plugin: mas-operator
      controls: [ugv.1, ugv.2, ugv.3, ugv.6, ugv.7]
      period: 4
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: East
      plugin: mas-operator
      controls: [ugv.4, ugv.5, ugv.8, ugv.9, ugv.10]
      period: 4
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}

solver: {plugin: csdp}
