"""gig.sweep: runs a sweep (a file or a dict) as `gig sweep` does, and
returns its folder as a gig.Study (gig.load)."""

import os
import pathlib
import tempfile
import warnings

from . import program
from .errors import RunError
from .sweep_folder import load


class GigWarning(UserWarning):
    """What gig warns about on stderr (zero-width intervals, pairs left out,
    solver failures), as a Python warning: filter it by this class."""


def _yaml():
    try:
        import yaml
    except ImportError as e:
        raise ImportError("gig.sweep of a dict needs PyYAML: install Debian's python3-yaml "
                          "(or `pip install pyyaml`)") from e
    return yaml


def _plain(value):
    """Python data safe_dump can write: NumPy values as Python's, tuples as
    lists, paths as strings."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if hasattr(value, "tolist"):  # NumPy scalars and arrays
        return _plain(value.tolist())
    return value


def _document(source, axes):
    """The sweep document to write, and the file gig's messages name (None
    for a dict). A file's `config` is relative to its folder and a dict's
    to the working folder: both are made absolute, since the document is
    written elsewhere."""
    if isinstance(source, dict):
        document, base, shown = _plain(source), pathlib.Path.cwd(), None
    else:
        path = pathlib.Path(source)
        with open(path, encoding="utf-8") as f:
            document = _yaml().safe_load(f)
        if not isinstance(document, dict):
            raise RunError(f"{path}: a sweep file is a map (config or generator, set, seeds, ...)")
        base, shown = path.resolve().parent, os.fspath(source)
    if isinstance(document.get("config"), str) and not os.path.isabs(document["config"]):
        document["config"] = str(base / document["config"])
    if axes:
        merged = dict(document.get("set") or {})
        merged.update(_plain(axes))
        document["set"] = merged
    return document, shown


def _command(file, out, ranks, retry_failed, progress, env):
    # One token per option, so that a path starting with "-" is not read as an option.
    command = [program.find_program(), "sweep", f"--sweep={file}", f"--output={out}"]
    if retry_failed:
        command.append("--retry-failed")
    if not progress:
        command.append("-q")
    if ranks is not None and ranks > 1:
        command = program.mpirun_prefix(ranks, env) + command
    return command


def _finish(status, stderr, file, shown, out):
    gig_warnings = [l.rstrip("\n") for l in stderr if l.startswith("gig sweep: warning: ")]
    for w in gig_warnings:
        warnings.warn(w[len("gig sweep: warning: "):], GigWarning, stacklevel=3)
    if status in (0, 3):
        if status == 3:
            warnings.warn("some points had solver failures (status solver-failures in sweep.csv)", GigWarning,
                          stacklevel=3)
        return load(out)
    error = program.error_from(status, stderr, "gig sweep", file, shown)
    if status == 4 and (pathlib.Path(out) / "sweep.json").is_file():
        error.study = load(out)  # the points that ran, and the failed ones' errors
        failed = error.study.points.dropna(subset=["error"])
        if len(failed):
            first = failed.iloc[0]
            error.args = (f"{error}\nfirst failed point {first['id']}: {first['error']}",)
    raise error


def sweep(source, out, ranks=None, set=None, retry_failed=False, progress=False):
    """Runs a sweep as `gig sweep SOURCE -o OUT` and returns gig.load(out).

    ``source``: a sweep file's path, or a dict (the sweep file as Python
    data; a relative ``config`` is relative to the working folder).
    ``out``: the sweep's folder (a finished point in it is not run again,
    so the same call resumes an interrupted sweep). ``ranks``: K > 1 runs
    ``mpirun -np K gig sweep`` (OpenMPI). ``set``: more axes, {config path:
    [values]}, added to the sweep's ``set`` (an axis of the same path is
    replaced). ``retry_failed``: run failed points again. ``progress``:
    print gig's line per point.

    Raises gig.ConfigError for a bad sweep (``path``, and ``line`` and
    ``file`` for a file given without ``set``), gig.RunError when gig fails
    otherwise; when some points failed (gig's exit status 4) the RunError
    has ``study``, the folder as loaded. gig's warnings (zero-width
    intervals, pairs left out) become gig.GigWarning warnings.
    """
    out = os.fspath(out)
    env = dict(os.environ)
    if not isinstance(source, dict) and not set:
        # The user's file itself: gig's messages then name its lines.
        file = os.fspath(source)
        status, _, err = program.run_program(_command(file, out, ranks, retry_failed, progress, env), env, progress)
        return _finish(status, err, file, file, out)
    document, shown = _document(source, set)
    with tempfile.TemporaryDirectory(prefix="gig-sweep-") as folder:
        file = os.path.join(folder, "sweep.yaml")
        with open(file, "w", encoding="utf-8") as f:
            _yaml().safe_dump(document, f, sort_keys=False, allow_unicode=True)  # the axes' order is the points'
        status, _, err = program.run_program(_command(file, out, ranks, retry_failed, progress, env), env, progress)
        return _finish(status, err, file, shown, out)
