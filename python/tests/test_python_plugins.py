"""Python classes as plugins (python:<module>.<Class>): composed like C++
plugins from gig.run and from the gig program, checked like them."""

import json
import os

import numpy as np
import pytest

import gig
from conftest import CASE1, run_cli, without_timings

EXACT = "python:python_plugins.ExactAttacker"


def case1_with(follower, **extra):
    text = CASE1.read_text()
    old = "follower: {plugin: jamming-exact, budget: 1, targets: all}"
    assert text.count(old) == 2
    return text.replace(old, "follower: {plugin: " + follower + ", budget: 1, targets: all"
                        + "".join(f", {k}: {v}" for k, v in extra.items()) + "}")


def same_game(a, b):
    """Positions, values, cuts and moves of every step equal (the follower's
    own details differ: its method and its work)."""
    assert len(a["steps"]) == len(b["steps"])
    for s, t in zip(a["steps"], b["steps"]):
        for key in ("positions", "lambda2", "follower_value", "follower_action"):
            assert s[key] == t[key], (s["step"], key)
        moves = lambda step: [{k: m[k] for k in ("player", "value", "move", "status")} for m in step["moves"]]
        assert moves(s) == moves(t), s["step"]


def test_python_attacker_reproduces_jamming_exact(cli_case1, tmp_path):
    config = tmp_path / "case1_python.yaml"
    config.write_text(case1_with(EXACT))
    run = gig.run(config)
    same_game(run.result, cli_case1)
    used = {p["name"]: p for p in run.result["plugins"]}
    assert used[EXACT]["kind"] == "follower" and used[EXACT]["version"] == "1.0.0"
    assert run.steps[1].record["follower_details"]["method"] == EXACT


# The gig program's PYTHONPATH: the tests' folder alone, as a user's would
# be; gig's own package (imported by python_plugins) it must find itself.
PLUGINS_ONLY = {"PYTHONPATH": os.path.dirname(os.path.abspath(__file__))}


def test_the_gig_program_runs_a_python_attacker(cli_case1, tmp_path):
    config = tmp_path / "case1_python.yaml"
    # Unquoted: a plain YAML scalar with a colon inside.
    config.write_text(case1_with(EXACT))
    done = run_cli(config, tmp_path / "out", PLUGINS_ONLY)
    assert done.returncode == 0, done.stderr
    same_game(json.loads((tmp_path / "out" / "run.json").read_text()), cli_case1)


def test_what_python_prints_in_the_gig_program_is_flushed(tmp_path):
    config = tmp_path / "chatty.yaml"
    config.write_text(case1_with("python:python_plugins.Chatty"))
    done = run_cli(config, tmp_path / "out", PLUGINS_ONLY, "--set", "game.schedule.max_steps=2")
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("chatty cut") >= 2


def test_cut_by_robot_ids_and_declared_parameters(tmp_path):
    config = tmp_path / "pairs.yaml"
    config.write_text(case1_with("python:python_plugins.PairAttacker", shift=2))
    run = gig.run(config, {"game.schedule.max_steps": 3})
    for step in run.steps:
        details = step.record["follower_details"]
        assert details["method"] == "python:python_plugins.PairAttacker"
        assert len(step.follower_action) == 1
    # The declared default is recorded in the config as run.
    follower = run.result["config"]["game"]["players"][0]["anticipates"]["follower"]
    assert follower["shift"] == 2
    # And its value is λ₂ after that cut, computed by gig.
    step = run.steps[0]
    links = [tuple(l["robots"]) for l in run.result["model"]["links"]]
    k = links.index(tuple(step.follower_action[0]))
    ends = np.array([[run.robots.index(a), run.robots.index(b)] for a, b in links])
    weights = np.array(step.record["weights"])
    cut = gig.mas.lambda2(step.positions, np.delete(ends, k, axis=0), weight=np.delete(weights, k))
    assert abs(cut - step.follower_value) < 1e-12


P2 = "plugin: mas-operator\n      controls: [ugv]\n      period: 4\n      max_move: 0.2\n      formulation: paper"


def case1_with_p2(tmp_path, player, **extra):
    text = CASE1.read_text()
    assert text.count(P2) == 1
    config = tmp_path / "player.yaml"
    config.write_text(text.replace(P2, "plugin: " + player + "\n      controls: [ugv]\n      period: 4"
                                  + "".join(f"\n      {k}: {v}" for k, v in extra.items())))
    return config


def test_python_player(tmp_path):
    run = gig.run(case1_with_p2(tmp_path, "python:python_plugins.Drifts", step=0.05),
                  {"game.schedule.max_steps": 8})
    moves = [m for s in run.steps for m in s.moves if m["player"] == "P2"]
    assert moves
    for m in moves:
        steps = np.linalg.norm(np.array(list(m["move"].values())), axis=1)
        assert np.allclose(steps, 0.05, atol=1e-12)
        assert m["details"]["python"]["cuts"] >= 1
    # Its value: λ₂ after its move under the worst anticipated cut, never above λ₂.
    step = next(s for s in run.steps if any(m["player"] == "P2" for m in s.moves))
    value = next(m["value"] for m in step.moves if m["player"] == "P2")
    assert 0 < value <= step.value + 1e-12


def test_python_player_anticipating_a_robot_attacker(tmp_path):
    """P2 (Python) anticipates node-exact (ψ = 1) by enumeration: it sees every
    robot removal, no link cut, and its value is the least λ₂ over every
    removal of the network after its move, computed here with numpy."""
    config = case1_with_p2(tmp_path, "python:python_plugins.SeesRobotAttacks")
    text = config.read_text()
    jammer = "follower: {plugin: jamming-exact, budget: 1, targets: all}\n\nsolver"
    assert text.count(jammer) == 1
    config.write_text(text.replace(jammer, "anticipation: enumerate\n        follower: {plugin: node-exact, budget: 1}\n\nsolver"))
    run = gig.run(config, {"game.schedule.max_steps": 4})
    ids = run.robots
    links = [tuple(l["robots"]) for l in run.result["model"]["links"]]
    ends = np.array([[ids.index(a), ids.index(b)] for a, b in links])
    checked = 0
    for step in run.steps:
        moved = [m for m in step.moves if m["player"] == "P2"]
        if not moved:
            continue
        details = moved[0]["details"]["python"]
        assert details["attacks"] == len(ids) and details["cuts"] == 0
        assert details["robots"] == list(range(len(ids)))
        # P2 moves last in its step: the step's positions and weights are after its move.
        assert step.moves[-1]["player"] == "P2"
        weights = np.array(step.record["weights"])
        least = np.inf
        for lost in range(len(ids)):
            keep = [r for r in range(len(ids)) if r != lost]
            at = {r: k for k, r in enumerate(keep)}
            lap = np.zeros((len(keep), len(keep)))
            for (a, b), w in zip(ends, weights):
                if a == lost or b == lost:
                    continue
                i, j = at[a], at[b]
                lap[i, i] += w
                lap[j, j] += w
                lap[i, j] -= w
                lap[j, i] -= w
            least = min(least, np.linalg.eigvalsh(lap)[1])
        assert abs(moved[0]["value"] - least) < 1e-9, (step.record["step"], moved[0]["value"], least)
        checked += 1
    assert checked >= 1


def follower_error(tmp_path, follower, **extra):
    config = tmp_path / "bad.yaml"
    config.write_text(case1_with(follower, **extra))
    return config


@pytest.mark.parametrize("follower, words", [
    ("python:no_such_module_here.Attacker", "cannot import module 'no_such_module_here'"),
    ("python:python_plugins.Missing", "has no attribute 'Missing'"),
    ("python:python_plugins.not_a_class", "is not a class"),
    ("python:python_plugins.NotAClassHolder", "needs a method best_response"),
    ("'python:os;rm'", "expected the name of a follower plugin"),
    ("'python:os.system(1)'", "expected the name of a follower plugin"),
    ("python:_x", "expected python:<module>.<Class>"),
])
def test_bad_python_names_are_config_errors(tmp_path, follower, words):
    with pytest.raises(gig.ConfigError) as e:
        gig.run(follower_error(tmp_path, follower))
    assert e.value.path == "game.players[0].anticipates.follower.plugin"
    assert e.value.line is not None
    assert words in str(e.value)


def test_constructor_errors_and_unknown_keys_carry_paths(tmp_path):
    with pytest.raises(gig.ConfigError) as e:
        gig.run(follower_error(tmp_path, "python:python_plugins.FailingInit"))
    assert e.value.path == "game.players[0].anticipates.follower"
    assert "threshold must be positive" in str(e.value)
    with pytest.raises(gig.ConfigError) as e:
        gig.run(follower_error(tmp_path, "python:python_plugins.PairAttacker", shfit=1))
    assert e.value.path == "game.players[0].anticipates.follower.shfit"
    assert "did you mean 'shift'" in str(e.value)


def test_a_cut_gig_refuses_is_a_run_error(tmp_path):
    with pytest.raises(gig.RunError) as e:
        gig.run(follower_error(tmp_path, "python:python_plugins.ProtectedCutter"))
    assert "not one of its candidates" in str(e.value)


def test_a_mask_of_links_is_a_cut_and_gigs_own_masks_go_back_as_they_are(cli_case1, tmp_path):
    config = tmp_path / "mask.yaml"
    config.write_text(case1_with("python:python_plugins.MaskAttacker"))
    same_game(gig.run(config).result, cli_case1)


@pytest.mark.parametrize("cut, words", [
    ("[True]", "a mask of 1 bools, but there are"),
    ("[0, True]", "a bool is not a link index"),
    ("mask3", "a mask of 3 bools, but there are"),
    ("nan", "NaN is not a link index"),
    ("[1.0]", "a float is not a link index"),
    ("huge", "link index 1180591620717411303424 is out of range [0, "),
    ("[-1]", "link index -1 is out of range"),
    ("7", "expected a cut"),
])
def test_a_cut_that_is_not_link_indices_is_refused_clearly(tmp_path, cut, words):
    with pytest.raises(gig.RunError) as e:
        gig.run(follower_error(tmp_path, "python:python_plugins.ReturnsBadCut", cut=cut))
    assert "python:python_plugins.ReturnsBadCut.best_response returned" in str(e.value)
    assert words in str(e.value)


def test_details_that_are_not_json_name_their_key(tmp_path):
    with pytest.raises(gig.RunError) as e:
        gig.run(follower_error(tmp_path, "python:python_plugins.BadDetails"))
    assert "python:python_plugins.BadDetails.best_response returned details that are not JSON data" in str(e.value)
    assert "details.gap" in str(e.value) and "finite" in str(e.value)


def test_describe_a_python_class():
    d = gig.describe("python:python_plugins.PairAttacker")
    assert d["kind"] == "follower" and d["name"] == "python:python_plugins.PairAttacker"
    assert d["summary"] == "cuts the first candidate, named by its robot ids"
    keys = {p["key"]: p for p in d["parameters"]}
    assert keys["shift"]["default"] == 0 and "budget" in keys
    d = gig.describe("python:python_plugins.TowardsCentre")
    assert d["kind"] == "player"
    assert {"controls", "step"} <= {p["key"] for p in d["parameters"]}
    with pytest.raises(gig.ConfigError, match="has both best_response .* and update"):
        gig.describe("python:python_plugins.Both")
    with pytest.raises(gig.ConfigError, match="is neither a follower"):
        gig.describe("python:python_plugins.NotAClassHolder")


def test_a_python_players_move_that_breaks_a_minimum_distance_is_refused(tmp_path):
    """The game checks every move, whoever computed it: TowardsCentre brings
    ugv.1 and ugv.3, which start at their minimum distance 1, closer."""
    run = gig.run(case1_with_p2(tmp_path, "python:python_plugins.TowardsCentre", step=0.05),
                  {"game.schedule.max_steps": 8})
    moves = [m for s in run.steps for m in s.moves if m["player"] == "P2"]
    assert moves
    for m in moves:
        assert m["status"] == "failed" and not m["move"]
        assert "minimum distance" in m["solver_message"]
    # So the UGVs, which P2 alone moves, never leave their start.
    ugvs = [k for k, r in enumerate(run.robots) if r.startswith("ugv.")]
    for step in run.steps:
        assert np.array_equal(step.positions[ugvs], run.steps[0].positions[ugvs])
