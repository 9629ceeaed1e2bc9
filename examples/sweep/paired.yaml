# Does the jamming attacker hurt a naive design more than the secure one?
# The designs of anticipation.yaml (one operator moving every robot of 3
# layers × 5 robots: naive anticipates nothing, secure anticipates the exact
# jammer with ψ = 1, both assessed by that jammer) over 10 generated
# networks, seeds 1 … 10. Both designs run on every network, so the
# comparison is paired by seed: the differences secure − naive, one per
# network, rather than two groups whose intervals overlap.
#
#   gig sweep examples/sweep/paired.yaml -o out/paired
#
# summary.csv then has, after the rows per design, one row per metric of
# the comparison: the mean difference with its paired Student-t 95 %
# interval, the median difference with a bootstrap 95 % interval, the
# Wilcoxon signed-rank p-value (exact for up to 25 pairs) and how many
# networks each design does better on (docs/config.md, "Paired comparisons").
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
    - {concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}
  assess:
    - {plugin: jamming-exact, budget: 1}
group_by: ["game.players[0].anticipates"]
metrics: [value, follower_value, steps, wall_seconds]
pair_by: seed
compare:
  axis: game.players[0].anticipates
  names: [naive, secure]     # one per value of the axis, in its order
  pairs: [[secure, naive]]   # differences secure − naive
