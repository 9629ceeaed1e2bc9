"""The gig program beside this package, and running it: an argument list,
never a shell, so that no path or value is read as shell syntax."""

import os
import pathlib
import re
import shutil
import subprocess
import threading

from .errors import ConfigError, RunError

_PACKAGE = pathlib.Path(__file__).resolve().parent


def program_candidates(package=_PACKAGE):
    """Where gig is, in order: $GIG_PROGRAM; the build tree's bin/gig
    (build/python/gig -> build/bin/gig); the prefix's bin/gig of an
    installed package (P/lib/python3.X/dist-packages/gig -> P/bin/gig)."""
    found = []
    if os.environ.get("GIG_PROGRAM"):
        found.append(pathlib.Path(os.environ["GIG_PROGRAM"]))
    parents = package.parents
    if len(parents) > 1:
        found.append(parents[1] / "bin" / "gig")
    if len(parents) > 3 and parents[0].name.endswith("-packages"):
        found.append(parents[3] / "bin" / "gig")
    return found


def find_program(package=_PACKAGE):
    """The gig program to run: the first candidate that is an executable
    file, else `gig` on PATH; RunError naming the places tried."""
    candidates = program_candidates(package)
    for path in candidates:
        if path.is_file() and os.access(path, os.X_OK):
            return str(path)
    on_path = shutil.which("gig")
    if on_path:
        return on_path
    tried = ", ".join(str(p) for p in candidates) or "(none)"
    raise RunError(f"cannot find the gig program: tried {tried} and PATH; set GIG_PROGRAM to its path")


def mpirun_prefix(ranks, env):
    """["mpirun", "-np", K, ...] for K ranks (OpenMPI), and the environment it
    needs: as root, OpenMPI refuses to start without OMPI_ALLOW_RUN_AS_ROOT
    and its confirmation; more ranks than cores need --oversubscribe."""
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        raise RunError(f"ranks={ranks} needs mpirun on PATH (OpenMPI, Debian openmpi-bin)")
    command = [mpirun, "-np", str(ranks)]
    if ranks > (os.cpu_count() or 1):
        command.append("--oversubscribe")
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return command


def _drain(stream, sink):
    for line in stream:
        sink.append(line)


def run_program(command, env=None, progress=True):
    """Runs the command; its stdout lines are printed as they come when
    ``progress`` (print(), so that a notebook shows them too). Returns
    (exit status, stdout lines, stderr lines). On Ctrl-C, gig (in the same
    process group) stops after the point under way; this waits for it and
    raises KeyboardInterrupt."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               encoding="utf-8", errors="replace", env=env)
    out, err = [], []
    reader = threading.Thread(target=_drain, args=(process.stderr, err), daemon=True)
    reader.start()
    try:
        for line in process.stdout:
            out.append(line)
            if progress:
                print(line, end="", flush=True)
        status = process.wait()
    except KeyboardInterrupt:
        process.wait()
        reader.join()
        raise
    reader.join()
    return status, out, err


_LOCATED = re.compile(r"(?P<line>[0-9]+): (?P<rest>.*)\Z", re.S)
_PATH = re.compile(r"(?P<path>[^\s:]+): (?P<message>.*)\Z", re.S)


def located_error(text, file, shown_file=None):
    """gig's "FILE:LINE: PATH: MESSAGE" (LINE and PATH optional) as a
    ConfigError. ``file``: the file gig read; ``shown_file``: the name to
    report instead (None: a dict config, no file and no line)."""
    line, rest = None, text
    if file and text.startswith(file + ":"):
        rest = text[len(file) + 1:].lstrip(" ")
        located = _LOCATED.match(rest)
        if located:
            line, rest = int(located["line"]), located["rest"]
    path, message = "", rest
    named = _PATH.match(rest)
    if named:
        path, message = named["path"], named["message"]
    if shown_file is None or shown_file != file:
        line = None  # a line of a file written for the call means nothing to the caller
    prefix = f"{shown_file}:" if shown_file else ""
    prefix += f"{line}:" if line is not None else ""
    shown = (prefix + " " if prefix else "") + (f"{path}: {message}" if path else message)
    return ConfigError(shown, message, path, line, shown_file or "")


def error_from(status, stderr, command_name, file, shown_file):
    """The exception for a failed gig command: a ConfigError when gig names
    a location in the file it read, else a RunError with gig's message."""
    lines = [l.rstrip("\n") for l in stderr]
    marker = f"{command_name}: error: "
    errors = [l[len(marker):] for l in lines if l.startswith(marker)]
    if status == 2 and errors and file and errors[0].startswith(file + ":"):
        return located_error(errors[0], file, shown_file)
    # Its warnings were reported as such: the message is what went wrong.
    said = [l for l in lines if l.strip() and not l.startswith(f"{command_name}: warning: ")]
    message = "\n".join(said) or f"{command_name} stopped with exit status {status}"
    error = RunError(message)
    error.status = status
    return error
