"""The result of gig.run: run.json as a dict, and its steps as arrays."""

import os

import numpy as np

from . import _gig


def _attack_items(action):
    """The links (id pairs) and robots (ids) of a recorded MAS attack: a list
    of links, or {"links": [...], "robots": [...]}; ([], []) for anything
    else (no follower, another game's action)."""
    if isinstance(action, dict):
        if "robots" not in action and "links" not in action:
            return [], []
        return ([tuple(link) for link in action.get("links", [])],
                list(action.get("robots", [])))
    if isinstance(action, list) and all(isinstance(l, list) and len(l) == 2 for l in action):
        return [tuple(link) for link in action], []
    return [], []


class Step:
    """One recorded step: ``positions`` (n × 3 array, rows in ``Run.robots``
    order; None for games without robots), ``value`` (the game's value, e.g.
    λ₂), ``follower_value`` and ``follower_action`` (the assessed follower's
    best response as run.json records it; None when there is none),
    ``follower_links`` and ``follower_robots`` (the MAS game: the links that
    action cuts, as id pairs, and the robots it removes, as ids; run.json
    version 7 records an attack on robots as {"links": ..., "robots": ...},
    a link cut as the list of its links), ``moves`` (the players' updates,
    as run.json has them) and ``record`` (the step's whole dict)."""

    def __init__(self, record, value_name):
        self.record = record
        self.step = record.get("step")
        self.value = record.get(value_name)
        self.follower_value = record.get("follower_value")
        self.follower_action = record.get("follower_action")
        self.follower_links, self.follower_robots = _attack_items(self.follower_action)
        self.moves = record.get("moves", [])
        positions = record.get("positions")
        self.positions = None if positions is None else np.asarray(positions, dtype=float)

    def __repr__(self):
        return f"Step({self.step}, value={self.value!r})"


class Run:
    """What gig.run returns.

    ``result`` is the run.json document (a dict), ``summary`` its summary,
    ``status`` its status ("converged", "step-limit", "solver-failures"),
    ``steps`` a list of Step, ``robots`` the robot ids (MAS game),
    ``notes`` the composition's notes and ``problems`` what the plugin
    registry reported (files it could not use).
    """

    def __init__(self, raw):
        self.result = raw["result"]
        self.notes = list(raw["notes"])
        self.problems = list(raw["problems"])
        self.summary = self.result["summary"]
        self.status = self.result["status"]
        self.value_name = self.result.get("value_name", "value")
        self.robots = list(self.result.get("model", {}).get("robots", []))
        self.steps = [Step(s, self.value_name) for s in self.result["steps"]]

    @property
    def values(self):
        """The game's value per step, as an array."""
        return np.array([s.value for s in self.steps], dtype=float)

    @property
    def follower_values(self):
        """The assessed follower's value per step (NaN where none)."""
        return np.array([np.nan if s.follower_value is None else s.follower_value
                         for s in self.steps], dtype=float)

    @property
    def positions(self):
        """Positions per step: an array steps × robots × 3."""
        return np.stack([s.positions for s in self.steps])

    def __repr__(self):
        return f"Run(status={self.status!r}, steps={len(self.steps)})"


def run(config, overrides=None, out=None):
    """Runs a config as `gig run` does and returns a Run.

    ``config``: a dict (the YAML document as Python data) or a path to a YAML
    file. ``overrides``: a dict {"game.players[0].max_move": 0.1, ...} (or a
    list of "key=value" strings), applied as ``--set``. ``out``: a folder for
    run.json and steps.csv (None: nothing is written).

    Raises gig.ConfigError (with ``path``, ``line``, ``file``) on bad input
    and gig.RunError when the run fails. Ctrl-C stops the run after the step
    under way and raises KeyboardInterrupt.
    """
    if out is not None:
        out = os.fspath(out)
    return Run(_gig.run(config, overrides, out))
