# The two out-of-tree plugins in a game: the UGV operator "huddle" (this
# folder) and the UAV operator "mas-operator" (built in) play Nash; both
# anticipate the seeded "random-jammer" (this folder), which cuts 2 links.
# A random jammer's BestResponse is not its worst cut, so the players are
# robust against every cut it may make (anticipation: enumerate) rather than
# against the cuts its best responses generate (scenarios).
# Run with GIG_PLUGIN_PATH pointing at this folder's build (see README.md).
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}
  layers:
    - {name: uav, altitude: 1.2, min_distance: 1.0, robots: [[3, 1], [3, 2]]}
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: [[1, 2], [1, 3], [2, 3], [3, 4], [4, 5]]
      robots: [[0, 0], [0, 1.5], [1, 0], [2, 0], [3, -1]]
  cross_layer: {links: complete, min_distance: 1.2}
  protected_links: [[ugv.3, ugv.4], [uav.1, ugv.4]]

game:
  concept: nash
  schedule: {max_steps: 6}
  players:
    - name: ground
      plugin: huddle
      controls: [ugv]
      max_move: 0.2
      anticipates:
        concept: stackelberg
        anticipation: enumerate
        follower: {plugin: random-jammer, budget: 2, seed: 7}
    - name: air
      plugin: mas-operator
      controls: [uav]
      max_move: 0.2
      formulation: linearized
      anticipates:
        concept: stackelberg
        anticipation: enumerate
        follower: {plugin: random-jammer, budget: 2, seed: 7}

solver: {plugin: csdp}
