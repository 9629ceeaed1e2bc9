"""gig.sweep runs `gig sweep` and gig.load reads its folder: sweep.csv
round-trips byte for byte, every number is the double gig wrote (sweep.json
as a second source), the frames equal sweep.json's statistics, errors
carry gig's message and location, and mpirun gives the serial sweep."""

import json
import math
import os
import shutil
import warnings

import pytest
import yaml

import gig
from gig import program
from conftest import CASE1
from sweep_helpers import DESIGN, csv_rows, paired_sweep

# paired.yaml's steps are all max_steps: gig warns of zero-width intervals (checked below).
pytestmark = pytest.mark.filterwarnings("ignore:.*zero width:gig.GigWarning")

POINT_COLUMNS = ["index", "id", DESIGN, "assess", "seed", "status", "value", "follower_value", "steps", "solves",
                 "solver_failures", "wall_seconds", "epsilon", "error"]


@pytest.fixture(scope="module")
def paired(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "paired"
    return gig.sweep(paired_sweep(seeds=4, steps=3), out=out)


def test_points_are_sweep_csv_with_its_types(paired):
    points = paired.points
    assert list(points.columns) == POINT_COLUMNS
    assert len(points) == 8 and list(points["index"]) == list(range(8))
    for column in ("index", "seed", "steps", "solves", "solver_failures"):
        assert points[column].dtype == "int64", column
    for column in ("value", "follower_value", "wall_seconds", "epsilon"):
        assert points[column].dtype == "float64", column
    assert points["epsilon"].isna().all() and points["error"].isna().all()
    assert set(points["status"]) <= {"converged", "step-limit"}
    assert set(points[DESIGN]) == set(paired.names[DESIGN]) and set(paired.names[DESIGN].values()) == {"naive", "secure"}


def test_load_round_trips_sweep_csv(paired):
    text = (paired.dir / "sweep.csv").read_text()
    assert paired.to_csv() == text  # byte for byte, as gig's writer formats every cell
    again = gig.load(paired.dir)
    assert again.points.equals(paired.points)
    # Each number cell, parsed by Python (correctly rounded), is the frame's
    # value, and equals the row sweep.json holds for the point.
    document = json.loads((paired.dir / "sweep.json").read_text())
    for cells, point in zip(csv_rows(paired.dir / "sweep.csv"), document["points"]):
        row = paired.points.loc[point["index"]]
        for column in ("value", "follower_value", "wall_seconds"):
            assert row[column] == float(cells[column]) == point[column], (column, cells[column])
        for column in ("index", "steps", "solves", "solver_failures"):
            assert row[column] == int(cells[column]) == point[column], column
        assert row["seed"] == int(cells["seed"]) == point["axes"]["seed"]
        assert row["id"] == cells["id"] == point["id"] and row["status"] == point["status"]


def test_summary_and_paired_frames_are_sweep_json_in_full(paired):
    document = json.loads((paired.dir / "sweep.json").read_text())
    stats = document["statistics"]
    assert len(paired.summary) == len(stats)
    for (_, row), s in zip(paired.summary.iterrows(), stats):
        assert row["metric"] == s["metric"] and row["n"] == s["n"]
        for key in ("mean", "median", "std", "ci95_low", "ci95_high"):
            assert (math.isnan(row[key]) and s[key] is None) or row[key] == s[key]
    assert paired.summary["n"].dtype == "int64" and paired.summary["interval"].dtype == object
    rows = document["paired_statistics"]
    assert len(paired.paired) == len(rows) == 4  # one comparison × 4 metrics
    for column in ("mean", "ci95_low", "median_ci95_high", "range_low", "wilcoxon_w", "wilcoxon_p"):
        assert paired.paired[column].dtype == "float64", column
    for column in ("n", "a_better", "b_better", "ties", "incomplete", "wilcoxon_n"):
        assert paired.paired[column].dtype == "int64", column
    steps = paired.paired[paired.paired["metric"] == "steps"].iloc[0]
    assert (steps["range_low"], steps["range_high"]) == (-3, 3)  # ± max_steps
    for (_, row), p in zip(paired.paired.iterrows(), rows):
        assert (row["side_a"], row["side_b"]) == ("secure", "naive")
        assert row["metric"] == p["metric"] and row["n"] == p["pairs"] == 4
        for key in ("mean", "median", "std", "ci95_low", "ci95_high", "median_ci95_low", "median_ci95_high"):
            assert (math.isnan(row[key]) and p[key] is None) or row[key] == p[key], key
        assert (row["a_better"], row["b_better"], row["ties"]) == (p["a_better"], p["b_better"], p["ties"])
        wilcoxon = p["wilcoxon"]
        assert row["wilcoxon_n"] == wilcoxon["n"] and row["wilcoxon"] == wilcoxon["method"]
        assert (math.isnan(row["wilcoxon_p"]) and wilcoxon["p"] is None) or row["wilcoxon_p"] == wilcoxon["p"]
    # summary.csv has the same numbers to 6 significant digits.
    written = [r for r in csv_rows(paired.dir / "summary.csv") if r["side_a"]]
    for (_, row), cells in zip(paired.paired.iterrows(), written):
        for key in ("mean", "ci95_low", "ci95_high", "wilcoxon_p"):
            assert cells[key] == ("" if math.isnan(row[key]) else format(row[key], ".6g")), key
        assert int(cells["a_better"]) == row["a_better"] and cells["metric"] == row["metric"]


def test_a_second_sweep_of_the_folder_runs_nothing(paired):
    zero = r"^secure − naive, steps: all 4 differences are 0, so the intervals have zero width"
    with pytest.warns(gig.GigWarning, match=zero):
        again = gig.sweep(paired_sweep(seeds=4, steps=3), out=paired.dir)
    assert again.points.equals(paired.points)  # wall_seconds too: read from the points' run.json


def test_a_file_with_shell_characters_and_an_added_axis(tmp_path, monkeypatch):
    folder = tmp_path / "a b;$(touch pwned)'"
    folder.mkdir()
    monkeypatch.chdir(folder)
    file = "-s w.yaml"  # relative, and starting with "-" as an option would
    (folder / file).write_text(yaml.safe_dump(paired_sweep(seeds=1, steps=2), sort_keys=False))
    study = gig.sweep(file, out="-out `x`", set={"game.schedule.max_steps": [1]})
    assert (folder / "-out `x`" / "sweep.csv").is_file()
    assert list(study.points["game.schedule.max_steps"]) == [1, 1]
    assert (study.points["steps"] <= 1).all()
    assert not list(tmp_path.rglob("pwned")) and not (tmp_path / "x").exists()


def test_a_bad_axis_in_a_file_names_its_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    file = "-s.yaml"  # given to gig as it is: relative, and starting with "-"
    (tmp_path / file).write_text(f"config: {os.fspath(CASE1)}\nset:\n  game.players[0].max_mvoe: [0.1]\n")
    with pytest.raises(gig.ConfigError) as caught:
        gig.sweep(file, out=tmp_path / "out")
    e = caught.value
    assert (e.file, e.line, e.path) == (file, 3, "set.game.players[0].max_mvoe[0]")
    assert "did you mean 'max_move'?" in e.message and str(e).startswith(f"{file}:3: set.game.players[0]")
    assert not (tmp_path / "out").exists()


def test_a_bad_axis_in_a_dict_or_in_set_names_its_path(tmp_path):
    sweep = {"config": str(CASE1), "set": {"game.schedule.max_steps": ["many"]}}
    with pytest.raises(gig.ConfigError) as caught:
        gig.sweep(sweep, out=tmp_path / "out")
    e = caught.value
    assert (e.file, e.line, e.path) == ("", None, "set.game.schedule.max_steps[0]")
    assert "expected an integer" in e.message and "gig-sweep-" not in str(e)
    with pytest.raises(gig.ConfigError) as caught:
        gig.sweep({"config": str(CASE1)}, out=tmp_path / "out", set={"game.players[9].max_move": [0.1]})
    assert caught.value.path == "set.game.players[9].max_move[0]"


def test_an_unusable_folder_is_a_run_error(tmp_path):
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(gig.RunError, match="gig sweep: error:"):
        gig.sweep(paired_sweep(seeds=1, steps=1), out=tmp_path / "file")


def test_the_program_beside_the_package(tmp_path, monkeypatch):
    monkeypatch.delenv("GIG_PROGRAM", raising=False)
    build = tmp_path / "build"
    (build / "python" / "gig").mkdir(parents=True)
    prefix = tmp_path / "prefix"
    (prefix / "lib" / "python3.11" / "dist-packages" / "gig").mkdir(parents=True)
    for folder in (build, prefix):
        (folder / "bin").mkdir()
        (folder / "bin" / "gig").write_text("#!/bin/sh\n")
        (folder / "bin" / "gig").chmod(0o755)
    assert program.find_program(build / "python" / "gig") == str(build / "bin" / "gig")
    assert program.find_program(prefix / "lib" / "python3.11" / "dist-packages" / "gig") == str(prefix / "bin" / "gig")
    monkeypatch.setenv("GIG_PROGRAM", str(prefix / "bin" / "gig"))
    assert program.find_program(build / "python" / "gig") == str(prefix / "bin" / "gig")
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    monkeypatch.delenv("GIG_PROGRAM")
    with pytest.raises(gig.RunError, match="cannot find the gig program"):
        program.find_program(tmp_path / "elsewhere" / "a" / "gig")


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun on PATH")
def test_two_ranks_give_the_serial_frames(paired, tmp_path):
    file = tmp_path / "paired.yaml"
    file.write_text(yaml.safe_dump(paired_sweep(seeds=4, steps=3), sort_keys=False))
    ranks = gig.sweep(file, out=tmp_path / "mpi", ranks=2)
    columns = [c for c in POINT_COLUMNS if c != "wall_seconds"]
    assert ranks.points[columns].equals(paired.points[columns])
    metrics = ranks.paired["metric"] != "wall_seconds"
    assert ranks.paired[metrics].equals(paired.paired[metrics])


def test_a_relative_config_is_found_from_a_dict_and_from_a_file_with_set(tmp_path, monkeypatch):
    # Both are written anew elsewhere: a dict's config is relative to the
    # working folder, a file's to its own folder. The bad axis value is then
    # the error, not a config that cannot be found.
    monkeypatch.chdir(CASE1.parent.parent)
    bad = {"game.schedule.max_steps": ["many"]}
    with pytest.raises(gig.ConfigError) as caught:
        gig.sweep({"config": "paper/case1.yaml"}, out=tmp_path / "a", set=bad)
    assert caught.value.path == "set.game.schedule.max_steps[0]"
    (tmp_path / "sub").mkdir()
    file = tmp_path / "sub" / "s.yaml"
    file.write_text(f"config: {os.path.relpath(CASE1, file.parent)}\n")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(gig.ConfigError) as caught:
        gig.sweep(file, out=tmp_path / "b", set=bad)
    assert (caught.value.path, caught.value.file, caught.value.line) == ("set.game.schedule.max_steps[0]", str(file), None)


def test_failed_points_raise_with_the_study_and_retry_failed_runs_them(tmp_path):
    sweep = paired_sweep(seeds=1, steps=1)
    first = gig.sweep(sweep, out=tmp_path / "s")
    blocked = tmp_path / "s" / "points" / first.points["id"][0]
    shutil.rmtree(blocked)
    blocked.write_text("a file where the point's folder goes")
    with warnings.catch_warnings(record=True) as said, pytest.raises(gig.RunError) as caught:
        warnings.simplefilter("always")
        gig.sweep(sweep, out=tmp_path / "s")
    left_out = "secure − naive, follower_value: 1 pair(s) left out (seed 1)"
    assert any(w.category is gig.GigWarning and str(w.message).startswith(left_out) for w in said)
    e = caught.value
    assert e.status == 4 and str(e).startswith("gig sweep: 1 of 2 points failed")
    assert f"first failed point {blocked.name}: output folder {blocked}: not a folder" in str(e)
    assert "warning" not in str(e)  # gig's warnings came as GigWarning, not in the message
    assert e.study.points["status"].tolist() == ["failed", first.points["status"][1]]
    blocked.unlink()
    again = gig.sweep(sweep, out=tmp_path / "s", retry_failed=True)
    columns = [c for c in POINT_COLUMNS if c != "wall_seconds"]
    assert again.points[columns].equals(first.points[columns])
