"""examples/python/study.py answers naive against secure over 10 networks:
its printed paired numbers equal a recomputation from sweep.csv here, with
the t quantile from scipy and the Wilcoxon p by enumerating every sign
assignment."""

import itertools
import re
import subprocess
import sys

from scipy import stats

from conftest import SOURCE
from sweep_helpers import FINISHED, csv_rows, side_names

NUMBER = r"(-?[0-9.]+(?:e[-+][0-9]+)?|nan)"


def printed(text, pattern):
    found = re.search(pattern, text)
    assert found, (pattern, text)
    return found.groups()


def differences(folder, metric):
    """secure − naive of the metric per seed, from sweep.csv's cells."""
    names = side_names(folder)
    by_seed = {}
    for cells in csv_rows(folder / "sweep.csv"):
        if cells["status"] in FINISHED and cells[metric] != "":
            by_seed.setdefault(int(cells["seed"]), {})[names[int(cells["index"])]] = float(cells[metric])
    return [v["secure"] - v["naive"] for _, v in sorted(by_seed.items()) if len(v) == 2]


def paired_t(d):
    n = len(d)
    mean = sum(d) / n
    sd = (sum((x - mean) ** 2 for x in d) / (n - 1)) ** 0.5
    half = stats.t.ppf(0.975, n - 1) * sd / n ** 0.5
    return mean, mean - half, mean + half


def mid_ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return ranks


def wilcoxon_exact(d):
    """Two-sided p of the signed-rank statistic W+ over all 2^n signs."""
    nonzero = [x for x in d if x != 0]
    ranks = mid_ranks([abs(x) for x in nonzero])
    w = sum(r for r, x in zip(ranks, nonzero) if x > 0)
    sums = [sum(r for r, s in zip(ranks, signs) if s) for signs in itertools.product((0, 1), repeat=len(ranks))]
    eps = 1e-9  # mid-ranks are halves: compare sums with a margin far below ½
    low = sum(s <= w + eps for s in sums) / len(sums)
    high = sum(s >= w - eps for s in sums) / len(sums)
    return min(1.0, 2 * min(low, high))


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


def test_study_prints_what_sweep_csv_gives(tmp_path):
    script = SOURCE / "examples" / "python" / "study.py"
    done = subprocess.run([sys.executable, str(script), "-o", str(tmp_path), "--networks", "10", "--steps", "2"],
                          capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    d = differences(tmp_path / "sweep", "follower_value")
    assert len(d) == 10
    assert int(printed(out, r"networks: ([0-9]+)")[0]) == 10
    mean, low, high = paired_t(d)
    assert close(float(printed(out, r"mean difference secure - naive: " + NUMBER)[0]), mean)
    shown_low, shown_high = printed(out, r"95% interval \(paired t\): \[" + NUMBER + ", " + NUMBER + r"\]")
    assert close(float(shown_low), low) and close(float(shown_high), high)
    p = float(printed(out, r"Wilcoxon signed-rank p: " + NUMBER)[0])
    assert close(p, wilcoxon_exact(d))
    counts = tuple(map(int, printed(out, r"secure better: ([0-9]+), naive better: ([0-9]+), ties: ([0-9]+)")))
    assert counts == (sum(x > 0 for x in d), sum(x < 0 for x in d), sum(x == 0 for x in d))
    assert "answer: " in out
    png = (tmp_path / "study.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000
