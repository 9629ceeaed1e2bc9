"""The MAS connectivity model's analysis functions.

Arrays are NumPy arrays (or anything numpy.asarray reads): ``positions`` is
n × 2 or n × 3 (z = 0 when absent), ``links`` is m × 2 robot indices (from
0; each pair once), ``weight`` is None (the paper's exponential decay with
its defaults: δ = 0.1, c₁ = 2, c₂ = 6 of the squared distance), a weight
plugin's section as a dict ({"plugin": "exponential-decay", "delta": 0.1}),
a function of the squared link lengths (array in, array out) or the m link
weights themselves. Bad input raises ValueError (TypeError for a wrong
type), naming the argument.

lambda2(positions, links, weight=None) -> float
    The algebraic connectivity λ₂ of the weighted network (dense LAPACK, or
    Lanczos for large sparse networks, as the game computes it).

worst_attack(positions, links, budget, targets=None, method="exact",
             weight=None, protected=None) -> dict
    The jamming attacker's best cut: at most ``budget`` links among
    ``targets`` (None: all) that are not ``protected`` and have weight > 0,
    minimising λ₂ of what remains. ``targets`` and ``protected`` are link
    indices (integers) or masks (one bool per link, as a state's
    ``protected``); a bool is never read as an index. ``method``: "exact" (branch
    and bound), "enumerate" (every subset; the same cut), "greedy" or
    "greedy-iterative" (the paper's heuristics). The dict: cut (link indices,
    ascending), pairs (robot index pairs), value (λ₂ after the cut),
    cut_size, candidates, eigen_solves, subsets, subsets_evaluated,
    subsets_pruned. Ties go to the lexicographically first cut.

best_response(config, player, positions=None, overrides=None) -> dict
    One player's robust best response at a state of a config (a dict or a
    path): the config is composed as gig.run composes it, the state is its
    initial one with ``positions`` (n × 2, or n × 3 at the layers' altitudes)
    when given, and the player (a name or an index) answers through its
    subgame (anticipating its follower). The dict: value (its robust value,
    the SDP's α), status, move ({robot id: [dx, dy, dz]}), move_size,
    robust, details, positions (after the move), value_after (λ₂ after the
    move), follower (the assessed follower's reply after the move), state.
"""

from ._gig import mas as _mas

lambda2 = _mas.lambda2
worst_attack = _mas.worst_attack
best_response = _mas.best_response

__all__ = ["lambda2", "worst_attack", "best_response"]
