"""gig from Python: run composed games, list plugins, analyse MAS networks.

    import gig
    run = gig.run("examples/paper/case1.yaml")
    run.summary["lambda2"], run.steps[-1].positions
    gig.plugins(), gig.describe("jamming-exact")
    gig.mas.lambda2(positions, links)
    study = gig.sweep("examples/sweep/paired.yaml", out="out/paired")
    study.points, study.paired          # pandas DataFrames (gig.load(dir) too)

See docs/python.md.
"""

from . import mas
from ._gig import describe as _describe
from ._gig import plugins as _plugins
from .errors import ConfigError, GigError, RunError
from .run import Run, Step, run
from .study import GigWarning, sweep
from .sweep_folder import Study, load


def plugins(kind=None):
    """Every plugin found (dicts: name, kind, version, summary, library), by
    kind then name; only those of ``kind`` when given (an unknown kind raises
    ConfigError, listing the kinds)."""
    return _plugins(kind or "")


def describe(name):
    """A plugin's description and parameters (a dict); raises ConfigError
    for an unknown name (with "did you mean"). "python:<module>.<Class>"
    describes a Python class as the follower or player its methods make it."""
    return _describe(name)


__all__ = ["run", "Run", "Step", "sweep", "load", "Study", "plugins", "describe", "mas",
           "ConfigError", "RunError", "GigError", "GigWarning"]
