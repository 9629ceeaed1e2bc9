# A cost budget (`mixed-exact`) on the paper's case-1 network, assessed: the
# operators of case 1 maximise λ₂ and anticipate no attack; `assess` records
# at every step the attack that leaves the least λ₂ for a total cost ≤ 3,
# where a link costs 0.5 plus its length (cross-layer links, ≥ 1.2 long, cost
# more) and a robot costs 2.5. It never acts on the run.
#
# The cheapest attack is not the heaviest links: cutting the heaviest links
# that fit the budget (at the end, two UGV links) leaves more than removing
# one robot at an end of the protected link. Measured (70 steps): λ₂ 1.908 at
# the end; the attack removes ugv.4 (cost 2.5) and leaves 1.086; the two
# heaviest links would leave 1.413. tests/unit/attackers/node/examples_test.cpp checks it against
# its own brute force over every affordable set and against the heaviest
# links that fit.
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
      anticipates: none
    - name: P2
      plugin: mas-operator
      controls: [ugv]
      period: 4
      max_move: 0.2
      formulation: paper
      anticipates: none

assess:
  plugin: mixed-exact
  budget: 3
  costs: {per_link: 0.5, per_length: 1.0, per_robot: 2.5}

solver: {plugin: csdp}
