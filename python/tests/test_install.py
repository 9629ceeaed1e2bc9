"""`cmake --install` installs the package: it imports from the prefix alone,
finds the prefix's plugins, and runs a python: plugin there."""

import os
import pathlib
import subprocess
import sys

from conftest import BINARY, CASE1

SCRIPT = """
import sys, gig
assert gig.__file__.startswith(sys.argv[1]), gig.__file__
case = sys.argv[2]
run = gig.run(case, {"game.schedule.max_steps": 2})
libraries = {p["library"] for p in run.result["plugins"]}
assert all(l.startswith(sys.argv[1]) for l in libraries), libraries
text = open(case).read().replace("plugin: jamming-exact", "plugin: python:python_plugins.ExactAttacker")
open(sys.argv[3], "w").write(text)
again = gig.run(sys.argv[3], {"game.schedule.max_steps": 2})
assert again.result["steps"][2]["positions"] == run.result["steps"][2]["positions"]
print("ok")
"""


def test_installed_package_runs(tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", str(BINARY), "--prefix", str(prefix)],
                          capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stderr
    packages = list(prefix.glob("lib*/python3*/*-packages/gig/__init__.py"))
    assert len(packages) == 1, packages
    site = packages[0].parent.parent
    assert list(prefix.glob("lib*/gig/plugins/gig-python-bridge.so"))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "GIG_PLUGIN_PATH")}
    env["PYTHONPATH"] = os.pathsep.join([str(site), str(pathlib.Path(__file__).parent)])
    done = subprocess.run([sys.executable, "-c", SCRIPT, str(prefix), str(CASE1), str(tmp_path / "py.yaml")],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=240)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"
    # The installed gig program runs a python: plugin that imports gig, with
    # only the plugin's folder on PYTHONPATH: it finds the prefix's package.
    env["PYTHONPATH"] = str(pathlib.Path(__file__).parent)
    probe = tmp_path / "probe.py"
    probe.write_text("import gig\nprint('gig from', gig.__file__, flush=True)\n"
                     "from python_plugins import ExactAttacker\n")
    (tmp_path / "probe.yaml").write_text(
        (tmp_path / "py.yaml").read_text().replace("python:python_plugins.ExactAttacker", "python:probe.ExactAttacker"))
    env["PYTHONPATH"] += os.pathsep + str(tmp_path)
    done = subprocess.run([str(prefix / "bin" / "gig"), "run", str(tmp_path / "probe.yaml"), "-o", str(tmp_path / "out"),
                           "-q", "--set", "game.schedule.max_steps=2"],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=240)
    assert done.returncode == 0, done.stderr
    assert f"gig from {site}/gig/__init__.py" in done.stdout
