"""Python followers that remove robots: they declare their action items and
value rule (action_items, value_rule), and gig values their replies by the
rule they declared, never by another (docs/python.md)."""


import numpy as np
import pytest

import gig
from conftest import CASE1

STEPS = {"game.schedule.max_steps": 2}


def case1_assessed_by(tmp_path, follower, **extra):
    """case 1 with its operators as they are, assessed by `follower`."""
    config = tmp_path / "assessed.yaml"
    config.write_text(CASE1.read_text() + "\nassess: {plugin: " + follower + ", budget: 1"
                      + "".join(f", {k}: {v}" for k, v in extra.items()) + "}\n")
    return config


def remaining_lambda2(step, run, removed):
    """λ₂ of the network of the robots not in `removed`, the links between
    them only (the Laplacian built here, by NumPy): independent of gig's own
    computation."""
    n = len(run.robots)
    lap = np.zeros((n, n))
    for (a, b), w in zip([l["robots"] for l in run.result["model"]["links"]], step.record["weights"]):
        if a in removed or b in removed:
            continue
        i, j = run.robots.index(a), run.robots.index(b)
        lap[i, j] -= w
        lap[j, i] -= w
        lap[i, i] += w
        lap[j, j] += w
    keep = [r for r in range(n) if run.robots[r] not in removed]
    return np.sort(np.linalg.eigvalsh(lap[np.ix_(keep, keep)]))[1]


def test_a_python_robot_attacker_is_valued_by_the_remaining_network(tmp_path):
    run = gig.run(case1_assessed_by(tmp_path, "python:python_plugins.WorstRobot"), STEPS)
    for step in run.steps:
        assert step.follower_action == {"links": [], "robots": step.follower_robots}
        assert step.follower_links == [] and len(step.follower_robots) == 1
        # The worst single removal, by brute force over every robot.
        values = {r: remaining_lambda2(step, run, {r}) for r in run.robots}
        assert abs(step.follower_value - min(values.values())) < 1e-9
        assert abs(step.follower_value - values[step.follower_robots[0]]) < 1e-9
        # Not the 0 of an isolated vertex.
        assert step.follower_value > 1e-3
    assert run.summary["follower_action"]["robots"] == run.steps[-1].follower_robots


def test_a_value_the_declared_rule_contradicts_stops_the_run(tmp_path):
    with pytest.raises(gig.RunError, match=r"declared rule \(remaining-network\) gives .*isolated vertex"):
        gig.run(case1_assessed_by(tmp_path, "python:python_plugins.IsolatingRobot"), STEPS)


def test_its_own_value_is_never_recomputed(tmp_path):
    run = gig.run(case1_assessed_by(tmp_path, "python:python_plugins.OwnValueRobot"), STEPS)
    assert [s.follower_value for s in run.steps] == [0.125] * len(run.steps)
    assert all(len(s.follower_robots) == 1 for s in run.steps)


def test_robots_from_a_class_that_declares_none_are_refused(tmp_path):
    with pytest.raises(gig.RunError, match="returned robots, but its class declares no action_items"):
        gig.run(case1_assessed_by(tmp_path, "python:python_plugins.UndeclaredRobots"), STEPS)


def test_an_unknown_action_item_is_a_config_error(tmp_path):
    with pytest.raises(gig.ConfigError, match=r"BadItems.action_items: expected a list of \"links\" "
                                              r"and/or \"robots\", got 'nodes' in it"):
        gig.run(case1_assessed_by(tmp_path, "python:python_plugins.BadItems"), STEPS)


def test_protected_robots_are_never_removed(tmp_path):
    config = case1_assessed_by(tmp_path, "python:python_plugins.WorstRobot",
                               protected_robots="[uav, ugv.1, ugv.2, ugv.3, ugv.4, ugv.5]")
    run = gig.run(config, STEPS)
    assert {r for s in run.steps for r in s.follower_robots} == {"ugv.6"}


def test_the_run_reader_reads_a_link_cut_as_links():
    run = gig.run(str(CASE1), STEPS)
    for step in run.steps:
        assert step.follower_links == [tuple(l) for l in step.follower_action]
        assert step.follower_robots == []


def test_a_link_cut_that_isolates_a_robot_says_so(tmp_path):
    # Its value is λ₂ with the robot as an isolated vertex, by the links rule
    # it declares (by default); the record says which robots it isolated.
    budget = len([l for l in gig.run(str(CASE1), STEPS).result["model"]["links"]
                  if "uav.1" in l["robots"]])
    config = tmp_path / "isolating.yaml"
    config.write_text(CASE1.read_text() + f"\nassess: {{plugin: python:python_plugins.IsolatesARobot, "
                      f"budget: {budget}}}\n")
    run = gig.run(config, STEPS)
    for step in run.steps:
        assert step.follower_robots == []
        assert abs(step.follower_value) < 1e-9
        assert step.record["follower_details"]["isolated_robots"] == ["uav.1"]
        assert "declare action_items" in step.record["follower_details"]["note"]
