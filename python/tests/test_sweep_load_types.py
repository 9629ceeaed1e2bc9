"""gig.load on folders written here cell by cell: the frames' types, empty
cells, quoting, string axes that look like numbers, and gig's number text
(nlohmann::json's layout) written back."""

import json
import math
import random
import subprocess
import sys

import pandas as pd
import pytest

import gig
from gig import json_number

HEADER = "index,id,seed,model.name,game.players[0].anticipates,status,value,follower_value,steps,epsilon,error\n"
ROWS = [
    '0,p0000-aaaaaaaa,1,1,none,converged,1.5,0.25,12,,\n',
    '1,p0001-bbbbbbbb,1,1,"{""concept"":""stackelberg"",""budget"":1}",step-limit,2.0,1e-05,15,3e-17,\n',
    '2,p0002-cccccccc,2,x y,none,failed,,,,,"bad, very bad ""thing"""\n',
]


def write_folder(folder, header=HEADER, rows=ROWS, axes=None):
    folder.mkdir()
    (folder / "sweep.csv").write_text(header + "".join(rows))
    axes = axes or [
        {"name": "seed", "kind": "seed", "path": "", "values": [1, 2]},
        {"name": "model.name", "kind": "set", "path": "model.name", "values": ["1", "x y"]},
        {"name": "game.players[0].anticipates", "kind": "set", "path": "game.players[0].anticipates",
         "values": ["none", {"concept": "stackelberg", "budget": 1}]},
    ]
    (folder / "sweep.json").write_text(json.dumps({"format": "gig-sweep", "axes": axes, "statistics": [],
                                                   "group_by": [], "points": [], "counts": {}}))
    return folder


def test_columns_keep_their_types(tmp_path):
    points = gig.load(write_folder(tmp_path / "s")).points
    assert list(points.columns) == HEADER.strip().split(",")
    assert points["index"].dtype == "int64" and list(points["index"]) == [0, 1, 2]
    assert points["seed"].dtype == "int64"
    # A string axis whose values look like numbers stays text.
    assert points["model.name"].tolist() == ["1", "1", "x y"]
    assert points["game.players[0].anticipates"].tolist()[1] == '{"concept":"stackelberg","budget":1}'
    assert points["value"].dtype == "float64" and math.isnan(points["value"][2])
    assert points["follower_value"].tolist()[:2] == [0.25, 1e-05]
    # An integer column with an empty cell: nullable Int64, the cell <NA>.
    assert str(points["steps"].dtype) == "Int64" and pd.isna(points["steps"][2])
    assert points["steps"][0] == 12
    assert points["epsilon"][1] == 3e-17 and points["epsilon"].isna().tolist() == [True, False, True]
    assert points["error"].tolist()[2] == 'bad, very bad "thing"'
    assert points["error"].isna().tolist() == [True, True, False]


def test_written_back_equals_the_file(tmp_path):
    folder = write_folder(tmp_path / "s")
    assert gig.load(folder).to_csv() == (folder / "sweep.csv").read_text()
    gig.load(folder).to_csv(tmp_path / "again.csv")
    assert (tmp_path / "again.csv").read_text() == (folder / "sweep.csv").read_text()


# nlohmann::json 3.11.2's dump() of these doubles (the library gig links):
# fixed notation for 1e-4 <= |x| < 1e15 with a ".0" for whole numbers, else
# d.ddde±XX; and, where Grisu2 does not find the shortest decimal, its
# 17-digit one (repr() would give 26.90692102056307, 1.600316696327582, ...).
NLOHMANN = [(26.90692102056307, "26.906921020563068"), (4127.526752649635, "4127.5267526496345"),
            (1.600316696327582, "1.6003166963275819"), (-1.6827199780939912e+90, "-1.6827199780939911e+90"),
            (6.429560891534334e+16, "6.4295608915343344e+16"),
            (0.0, "0.0"), (-0.0, "-0.0"), (1.0, "1.0"), (12.0, "12.0"), (0.5, "0.5"), (-2.25, "-2.25"),
            (0.0001, "0.0001"), (0.00012, "0.00012"), (1e-05, "1e-05"), (1.5e-07, "1.5e-07"),
            (123456789012345.0, "123456789012345.0"), (1e15, "1e+15"), (1.25e15, "1.25e+15"),
            (1e16, "1e+16"), (1.7976931348623157e308, "1.7976931348623157e+308"), (5e-324, "5e-324"),
            (0.1 + 0.2, "0.30000000000000004"), (math.inf, "null"), (math.nan, "null")]


@pytest.mark.parametrize("value,text", NLOHMANN)
def test_number_text_is_nlohmanns(value, text):
    assert json_number.json_number_text(value) == text


def test_number_text_round_trips():
    draw = random.Random(7)
    for _ in range(5000):
        x = draw.choice([draw.uniform(-10, 10), draw.lognormvariate(0, 40), -draw.expovariate(1e-3)])
        text = json_number.json_number_text(x)
        assert float(text) == x and ("." in text or "e" in text), text


def test_not_a_sweep_folder(tmp_path):
    with pytest.raises(FileNotFoundError, match="no sweep.csv"):
        gig.load(tmp_path)
    folder = write_folder(tmp_path / "s")
    (folder / "sweep.csv").write_text(HEADER + "0,p0000-aaaaaaaa\n")
    with pytest.raises(ValueError, match=r"sweep.csv:2: 2 cells, the header has 11"):
        gig.load(folder)


def test_import_gig_without_pandas(tmp_path):
    # pandas made unimportable: gig imports, and gig.load says what is missing.
    script = ("import sys; sys.modules['pandas'] = None\n"
              "import gig\n"
              "try:\n    gig.load(sys.argv[1])\nexcept ImportError as e:\n    print(e)\n")
    done = subprocess.run([sys.executable, "-c", script, str(write_folder(tmp_path / "s"))],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "gig.load needs pandas: install Debian's python3-pandas" in done.stdout


def test_an_axis_of_integers_and_decimals_is_float_and_booleans_are_text(tmp_path):
    header = "index,id,model.x,model.flag,status,error\n"
    rows = ["0,p0000-aaaaaaaa,1,true,pending,\n", "1,p0001-bbbbbbbb,2.5,false,pending,\n"]
    axes = [{"name": "model.x", "kind": "set", "path": "model.x", "values": [1, 2.5]},
            {"name": "model.flag", "kind": "set", "path": "model.flag", "values": [True, False]}]
    study = gig.load(write_folder(tmp_path / "s", header, rows, axes))
    assert study.points["model.x"].dtype == "float64" and study.points["model.x"].tolist() == [1.0, 2.5]
    assert study.points["model.flag"].tolist() == ["true", "false"]
    assert study.to_csv() == header + rows[0].replace(",1,", ",1.0,") + rows[1]
