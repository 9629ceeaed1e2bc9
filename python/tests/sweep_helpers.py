"""Small paired sweeps for the tests: examples/sweep/paired.yaml (naive
against secure, paired by seed) over a few seeds and steps."""

import csv
import json

import yaml

from conftest import SOURCE

PAIRED = SOURCE / "examples" / "sweep" / "paired.yaml"
DESIGN = "game.players[0].anticipates"
FINISHED = ("converged", "step-limit", "solver-failures")


def paired_sweep(seeds, steps):
    """paired.yaml as a dict, over seeds 1 … seeds with `steps` steps per run."""
    document = yaml.safe_load(PAIRED.read_text())
    document["seeds"] = {"from": 1, "to": seeds}
    document["generator"]["max_steps"] = steps
    return document


def csv_rows(path):
    """sweep.csv (or summary.csv) as dicts of cell texts, by Python's csv module."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def side_names(folder):
    """{point index: compare name} from sweep.json: each point's design value
    matched to the axis values, named in compare.names' order."""
    document = json.loads((folder / "sweep.json").read_text())
    values = next(a["values"] for a in document["axes"] if a["name"] == DESIGN)
    names = document["sweep"]["compare"]["names"]
    return {p["index"]: names[values.index(p["axes"][DESIGN])] for p in document["points"]}
