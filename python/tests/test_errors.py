"""Errors carry where they come from: key paths (and lines for files) for
bad configs, gig.RunError for failed runs, ValueError for bad arrays."""

import numpy as np
import pytest

import gig
from conftest import CASE1


def test_override_error_names_the_key_path_and_file():
    with pytest.raises(gig.ConfigError) as e:
        gig.run(CASE1, {"game.players[1].max_move": -0.2})
    assert e.value.path == "game.players[1].max_move"
    assert e.value.file == str(CASE1)
    assert "expected a number" in e.value.message


def test_file_error_carries_the_line(tmp_path):
    lines = CASE1.read_text().splitlines()
    at = next(i for i, l in enumerate(lines) if "budget: 1" in l)
    lines[at] = lines[at].replace("budget: 1", "budgte: 1")
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(gig.ConfigError) as e:
        gig.run(bad)
    assert e.value.path == "game.players[0].anticipates.follower.budgte"
    assert e.value.line == at + 1
    assert "did you mean 'budget'" in str(e.value)


def test_dict_config_errors_carry_key_paths(cli_case1):
    config = cli_case1["config"]
    config["game"]["players"][1]["anticipates"]["follower"]["plugin"] = "jamming-exakt"
    with pytest.raises(gig.ConfigError) as e:
        gig.run(config)
    assert e.value.path == "game.players[1].anticipates.follower.plugin"
    assert e.value.line is None
    assert "did you mean 'jamming-exact'" in str(e.value)
    config["game"]["players"][1]["anticipates"]["follower"]["plugin"] = "jamming-exact"
    config["game"]["players"][0]["max_move"] = float("nan")
    with pytest.raises(gig.ConfigError) as e:
        gig.run(config)
    assert e.value.path == "game.players[0].max_move"
    config["game"]["players"][0]["max_move"] = object()
    with pytest.raises(gig.ConfigError) as e:
        gig.run(config)
    assert e.value.path == "game.players[0].max_move"


def test_bad_arguments():
    with pytest.raises(TypeError):
        gig.run(42)
    with pytest.raises(gig.ConfigError) as e:
        gig.run(CASE1.with_name("no-such-case.yaml"))
    assert "cannot read config file" in str(e.value)
    with pytest.raises(gig.ConfigError) as e:
        gig.describe("jamming-exac")
    assert "did you mean 'jamming-exact'" in str(e.value)


def test_an_output_folder_that_cannot_be_used_is_a_run_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(gig.RunError):
        gig.run(CASE1, {"game.schedule.max_steps": 1}, out=blocker)


TRIANGLE = [[0, 0], [1, 0], [0, 1]]
LINKS = [[0, 1], [1, 2], [0, 2]]


@pytest.mark.parametrize("positions, links, weight, words", [
    ([[0, 0], [1, 0]], [[0, 2]], None, "links[0]"),
    (TRIANGLE, [[0, 0]], None, "itself"),
    (TRIANGLE, [[0, 1], [1, 0]], None, "twice"),
    (TRIANGLE, [[0, 1.5]], None, "links[0]"),
    ([[0, np.nan], [1, 0], [0, 1]], LINKS, None, "finite"),
    ([0, 1, 2], LINKS, None, "shape"),
    (TRIANGLE, LINKS, [1.0, -1.0, 1.0], "≥ 0"),
    (TRIANGLE, LINKS, [1.0, 1.0], "3 numbers"),
    (TRIANGLE, LINKS, lambda z: z[:1], "3 numbers"),
    (TRIANGLE, LINKS, "heavy", "array of numbers"),
])
def test_bad_arrays_are_value_errors(positions, links, weight, words):
    with pytest.raises(ValueError) as e:
        gig.mas.lambda2(positions, links, weight=weight)
    assert words in str(e.value)


def test_bad_weight_section_is_a_config_error():
    with pytest.raises(gig.ConfigError) as e:
        gig.mas.lambda2(TRIANGLE, LINKS, weight={"plugin": "exponential-decay", "delta": -1})
    assert e.value.path == "weight.delta"


def test_bad_attack_arguments():
    with pytest.raises(ValueError, match="method"):
        gig.mas.worst_attack(TRIANGLE, LINKS, 1, method="clever")
    with pytest.raises(ValueError, match="budget"):
        gig.mas.worst_attack(TRIANGLE, LINKS, -1)
    with pytest.raises(ValueError, match="targets"):
        gig.mas.worst_attack(TRIANGLE, LINKS, 1, targets=[5])
    with pytest.raises(ValueError, match="protected"):
        gig.mas.worst_attack(TRIANGLE, LINKS, 1, targets=[0], protected=[0])


def test_an_unknown_plugin_kind_is_refused_with_the_kinds():
    with pytest.raises(gig.ConfigError) as e:
        gig.plugins("nonsense")
    assert e.value.path == "kind"
    assert "no plugin kind 'nonsense'" in str(e.value)
    for kind in ("follower", "player", "solver", "weight"):
        assert kind in str(e.value)
    # A kind with plugins lists them; a kind of the framework with none found lists none.
    assert gig.plugins("weight") and all(p["kind"] == "weight" for p in gig.plugins("weight"))


def test_a_bool_is_not_a_player_index():
    with pytest.raises(ValueError, match="player: expected a name or an index, got True"):
        gig.mas.best_response(CASE1, True)
