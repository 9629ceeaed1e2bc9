# The paper's case study 2 (section "Case Studies", the non-uniqueness figure):
# case 1 with the other UAV start and complete UGV links; 2 UAVs (P1), 6 UGVs (P2),
# each anticipating the worst single-link jamming attack (ψ = 1).
#
# Interpretation of what the paper leaves open or misprints (see docs/model.md):
# - Weights: f(d) = δ^((c₁−d)/(c₁−c₂)) of SQUARED 3-D distance d, δ = 0.1,
#   c₁ = 2, c₂ = 6 (the paper's weight-function figure), neither capped at 1 below c₁ nor cut
#   off beyond c₂.
# - UAV layer at altitude 1.2, UGV layer at 0; ρ₁ = ρ₂ = 1; the cross-layer
#   minimum distance ρ₁₂ is 1.2 (the layers' separation); d₁ = d₂ = 0.2.
# - The printed UAV start positions of cases 1 and 2 are swapped: under the EDM
#   constraint the UAV pair can only translate, so the orientation of the pair
#   at the end (along y in case 1, along x in case 2) shows which start each
#   case used. Case 2 starts the UAVs at (1,3) and (2,3).
# - UGV links: complete (every UGV pair), link (3,4) protected; the UAV pair
#   is linked; every UAV–UGV pair is linked. All other links can be jammed.
# - UGVs are numbered 1–6 in the order of the paper's list (ugv.1 … ugv.6);
#   the paper numbers the UAVs 7 and 8 (here uav.1, uav.2).
# - P1 (both UAVs) updates every 2 steps, P2 (all UGVs) every 4 (2c₁ = c₂);
#   sequential order, P1 first when both are due; formulation `paper`
#   (problem Q̄ᵧᵏ with the EDM constraint).
# - 70 steps: robots keep creeping towards the cross-layer distance limit, so
#   the κ = 1e-6 stop does not fire before.
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}
  layers:
    - name: uav
      altitude: 1.2
      min_distance: 1.0
      links: complete
      robots: [[1, 3], [2, 3]]
    - name: ugv
      altitude: 0.0
      min_distance: 1.0
      links: complete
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
