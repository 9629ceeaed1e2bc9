# Does a node attacker hurt a naive design more than the secure one?
# One operator moves every robot of 3 layers × 5 robots on 10 generated
# networks (seeds 1 … 10). Naive anticipates nothing; secure anticipates
# `node-exact` with ψ = 1, the loss of the one robot whose loss lowers λ₂
# the most (its program holds one LMI per robot it may lose, over the
# robots that remain: docs/model.md §2a, "Anticipating robot attacks").
# Both are assessed by that attacker, so follower_value is λ₂ of what
# remains of each run's final network after the worst loss of one robot.
# Both designs run on every network, so the comparison is paired by seed:
# the differences secure − naive, one per network.
#
#   gig sweep examples/sweep/node_attack.yaml -o out/node_attack
#   gig plot out/node_attack/sweep.json -o out/node_attack/figures
#
# summary.csv then has, after the rows per design, one row per metric of
# the comparison secure − naive: the mean difference with its paired
# Student-t 95 % interval, the median with a bootstrap interval, the
# Wilcoxon signed-rank p (exact for up to 25 pairs) and on how many networks
# each design does better (docs/config.md, "Paired comparisons"; the
# numbers measured are in docs/model.md §14b).
# tests/sweep/sweep_node_attack_example_test.cpp recomputes them from
# sweep.csv with its own formulas.
generator:
  plugin: mas
  layers: 3
  robots: [5]
  box: [0, 0, 5, 5]
  links: "disk:3.5"
  players: team
  formulation: linearized
  max_steps: 15
seeds: {from: 1, to: 10}
set:
  game.players[0].anticipates:
    - none
    - {concept: stackelberg, follower: {plugin: node-exact, budget: 1}}
  assess:
    - {plugin: node-exact, budget: 1}
labels:
  game.players[0].anticipates: [naive, secure]
group_by: ["game.players[0].anticipates"]
metrics: [value, follower_value, steps, wall_seconds]
pair_by: seed
compare:
  axis: game.players[0].anticipates
  names: [naive, secure]     # one per value of the axis, in its order
  pairs: [[secure, naive]]   # differences secure − naive
