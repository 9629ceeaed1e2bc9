# A three-layer network for the figure tests: high UAVs, low UAVs and UGVs,
# one operator each, every operator anticipating the worst single-link cut.
# Small and short so that the tests stay fast; formulation `linearized`.
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}
  layers:
    - {name: high, altitude: 2.4, min_distance: 1.0, robots: [[4, -1], [4.5, 0.2]]}
    - {name: low, altitude: 1.2, min_distance: 1.0, robots: [[0, 2.5], [1.2, 3], [-0.5, 3.5]]}
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: [[1, 2], [2, 3], [3, 4]]
      robots: [[0, 0], [1.2, 0], [2.4, 0], [3.6, 0]]
  cross_layer: {links: complete, min_distance: 1.2}
  protected_links: [[ugv.2, ugv.3]]
game:
  concept: nash
  schedule: {order: sequential, tolerance: 1.0e-6, max_steps: 12}
  players:
    - {name: P1, plugin: mas-operator, controls: [high], period: 1, max_move: 0.2, formulation: linearized,
       anticipates: {concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}}
    - {name: P2, plugin: mas-operator, controls: [low], period: 2, max_move: 0.2, formulation: linearized,
       anticipates: {concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}}
    - {name: P3, plugin: mas-operator, controls: [ugv], period: 2, max_move: 0.2, formulation: linearized,
       anticipates: {concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}}
solver: {plugin: csdp}
