"""Ctrl-C while a python: plugin's method runs stops the run as any stop
request does: status "interrupted" with the steps so far; KeyboardInterrupt
from gig.run, exit 130 from the gig program (whose Python sees no signal
itself)."""

import json
import os
import signal
import subprocess

import pytest

import gig
from conftest import CASE1, GIG

P2 = "plugin: mas-operator\n      controls: [ugv]\n      period: 4\n      max_move: 0.2\n      formulation: paper"


def with_player(tmp_path, plugin):
    text = CASE1.read_text()
    assert text.count(P2) == 1
    config = tmp_path / "player.yaml"
    config.write_text(text.replace(P2, "plugin: " + plugin + "\n      controls: [ugv]\n      period: 4"))
    return config


def test_ctrl_c_in_a_python_method_interrupts_gig_run(tmp_path):
    config = with_player(tmp_path, "python:python_plugins.Interrupts")
    with pytest.raises(KeyboardInterrupt):
        gig.run(config, out=tmp_path / "out")
    run = json.loads((tmp_path / "out" / "run.json").read_text())
    assert run["status"] == "interrupted"


def test_sigint_stops_a_python_method_that_never_returns_in_the_gig_program(tmp_path):
    config = with_player(tmp_path, "python:python_plugins.Sleeps")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.abspath(__file__)))
    out = tmp_path / "out"
    with subprocess.Popen([str(GIG), "run", str(config), "-o", str(out), "-q"], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as gig_run:
        try:
            assert gig_run.stdout.readline().strip() == "sleeping"
            gig_run.send_signal(signal.SIGINT)
            # Sleeps gives up after 30 s: a stop not passed on would wait for that.
            assert gig_run.wait(timeout=10) == 130, gig_run.stderr.read()
        finally:
            gig_run.kill()
    run = json.loads((out / "run.json").read_text())
    assert run["status"] == "interrupted"
