"""Shared fixtures: where the build tree and the sources are (set by ctest)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("GIG_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("GIG_BINARY_DIR", SOURCE / "build"))
CASE1 = SOURCE / "examples" / "paper" / "case1.yaml"
GIG = BINARY / "bin" / "gig"

# Timing fields differ between two runs of the same config.
VOLATILE = {"seconds", "solve_seconds", "wall_seconds", "steps_csv"}


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in VOLATILE}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def run_cli(config, out, env_extra=None, *extra):
    env = dict(os.environ)
    env.update(env_extra or {})
    return subprocess.run([str(GIG), "run", str(config), "-o", str(out), "-q", *extra],
                          capture_output=True, text=True, env=env, timeout=240)


@pytest.fixture(scope="session")
def cli_case1_text(tmp_path_factory):
    """run.json of `gig run case1.yaml` as the CLI writes it (the text: run once a session)."""
    out = tmp_path_factory.mktemp("cli") / "case1"
    done = run_cli(CASE1, out)
    assert done.returncode == 0, done.stderr
    return (out / "run.json").read_text()


@pytest.fixture
def cli_case1(cli_case1_text):
    """run.json of `gig run case1.yaml`, a fresh dict for each test (a test may change it)."""
    return json.loads(cli_case1_text)
