# Hardening design: which one link of the paper's case 1 should be protected?
# Three levels: a network designer (mas-designer) chooses the link, leading
# the operators' Nash game of case 1 (examples/paper/case1.yaml), in which
# each operator anticipates the worst single-link jamming attack. For each of
# the 19 links the model does not protect, the operators' game is played from
# the start with that link protected as well (70 steps, as case 1), and the
# designer values where it ends by λ₂ under the worst attack (jamming-exact);
# it protects the best link, and that game is then played for real.
#
# Result (Release, 19 plays of the operators' game, about 1.2 s of CPU): the
# designer protects ugv.4–ugv.6; at the end λ₂ = 1.812846 and λ₂ under the
# worst attack (then ugv.1–ugv.3) = 1.558750, against 1.434814 for case 1
# as it is. Runner-up ugv.1–ugv.3 (1.557656); protecting ugv.4–ugv.5 ends
# lower (1.432621: the dynamics go elsewhere); every other link changes
# nothing (1.434814). The same link and value as the best of 19 runs of
# case 1, each with one more link in protected_links
# (tests/integration/hardening_test.cpp).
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
  schedule: {max_steps: 1}
  players:
    - name: designer
      plugin: mas-designer
      protect: 1
      assess: {plugin: jamming-exact, budget: 1, targets: all}
      anticipates:
        concept: stackelberg
        response: enumerate
        follower:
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
