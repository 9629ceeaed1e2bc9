# Three layers, three players: high-altitude relays, UAVs and UGVs, 22 robots.
#
# What this case shows: the games-in-games model beyond the paper's two
# layers. Each layer has its own operator; every operator anticipates the
# worst single-link jamming attack (ψ = 1) and they play the Nash game at
# their own periods.
#
# Choices and why:
# - Formulation `linearized`: under `paper` the EDM constraint freezes every
#   operator here, since the robots each one sees as fixed lie on two layers
#   at different altitudes and so span 3-D (docs/model.md §3, §11). Without it
#   each robot moves freely within its disc of radius `max_move`.
# - `safeguard: true`: a step is kept only if λ₂ under the exact worst attack
#   (exact weights at the new positions) does not decrease; a step that would
#   lower it is halved, up to 4 times, else the operator stays this time.
# - Weights: f of squared distance with c₁ = 4, c₂ = 16 (weight 1 at distance
#   2, 0.1 at distance 4): the layers are 2 apart, so cross-layer links are
#   as strong as links within a layer.
# - Links are listed, not complete: each UGV is linked to its grid neighbours,
#   the UAVs form a ring over the UGV grid, each UAV is linked to the two UGVs
#   below it and each relay to the two UAVs below it. 49 links, none is a
#   bridge, so no single cut disconnects the network; the attacker may cut any
#   of them but the protected one (ugv.3–ugv.8, the middle rung of the grid).
# - Periods: UAVs 2, relays 3, UGVs 4 (the UAVs are the fastest, the UGVs
#   the slowest); sequential order, in the order listed below when several are due.
# - Minimum distances: 1 within the UAV and UGV layers, 2 between relays, 1.5
#   across layers (the layers are at least 2 apart vertically, so it never
#   binds).
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 4.0, c2: 16.0}
  layers:
    - name: relay
      altitude: 4.0
      min_distance: 2.0
      links: [[1, 2], [2, 3], [3, 4], [4, 1]]
      robots: [[0.5, 0], [5.5, 0], [5.5, 3], [0.5, 3]]
    - name: uav
      altitude: 2.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [3, 4], [5, 6], [6, 7], [7, 8], [1, 5], [4, 8]]
      robots: [[0, 0], [2, 0], [4, 0], [6, 0], [0, 3], [2, 3], [4, 3], [6, 3]]
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [3, 4], [4, 5], [6, 7], [7, 8], [8, 9], [9, 10],
              [1, 6], [2, 7], [3, 8], [4, 9], [5, 10]]
      robots: [[0, 0.5], [1.5, 0.5], [3, 0.5], [4.5, 0.5], [6, 0.5],
               [0, 2.5], [1.5, 2.5], [3, 2.5], [4.5, 2.5], [6, 2.5]]
  cross_layer:
    min_distance: 1.5
    links: [[relay.1, uav.1], [relay.1, uav.2], [relay.2, uav.3], [relay.2, uav.4],
            [relay.3, uav.7], [relay.3, uav.8], [relay.4, uav.5], [relay.4, uav.6],
            [uav.1, ugv.1], [uav.1, ugv.2], [uav.2, ugv.2], [uav.2, ugv.3],
            [uav.3, ugv.3], [uav.3, ugv.4], [uav.4, ugv.4], [uav.4, ugv.5],
            [uav.5, ugv.6], [uav.5, ugv.7], [uav.6, ugv.7], [uav.6, ugv.8],
            [uav.7, ugv.8], [uav.7, ugv.9], [uav.8, ugv.9], [uav.8, ugv.10]]
  protected_links: [[ugv.3, ugv.8]]

game:
  concept: nash
  schedule: {order: sequential, tolerance: 1.0e-6, max_steps: 24, safeguard: true,
             safeguard_halvings: 4}
  players:
    - name: Relays
      plugin: mas-operator
      controls: [relay]
      period: 3
      max_move: 0.3
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: UAVs
      plugin: mas-operator
      controls: [uav]
      period: 2
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}
    - name: UGVs
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        follower: {plugin: jamming-exact, budget: 1, targets: all}

solver: {plugin: csdp}
