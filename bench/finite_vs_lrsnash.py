#!/usr/bin/env python3
"""gig's all-equilibria against lrsnash on random bimatrix games (docs/performance.md,
"Finite games: all equilibria against lrsnash").

For each game: `gig run` on a config with `generate: {kind: random, ...}` and
`concept: all-equilibria`, lrsnash (Debian lrslib) on the payoffs its run.json
records. CPU is user + system of the whole child process (wait4), the median of
--repeat runs of each program, the two interleaved. The equilibrium sets must be
the same: as many, and each of gig's within 1e-9 of one of lrsnash's.

Usage: bench/finite_vs_lrsnash.py --gig build/bin/gig [--repeat 15] [--games 10:1:9:3 ...]
A game is n:low:high:seed (an n×n game with integer payoffs in [low, high]).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from fractions import Fraction

DEFAULT_GAMES = ["10:1:9:3", "10:1:9:4", "10:-1000:1000:3", "10:-1000:1000:4", "10:0:1:5", "10:0:4:6",
                 "12:1:9:3", "12:1:9:4", "12:-1000:1000:3", "12:-1000:1000:4", "12:0:4:6"]


def cpu_ms(cmd):
    """CPU (user + system) of one run of `cmd`, output discarded."""
    with open(os.devnull, "wb") as null:
        child = subprocess.Popen(cmd, stdout=null, stderr=null)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit("failed: " + " ".join(cmd))
    return (usage.ru_utime + usage.ru_stime) * 1000.0


def config_text(n, low, high, seed):
    return (f"model:\n  game: finite\n  generate: {{kind: random, actions: [{n}, {n}], seed: {seed}, "
            f"low: {low}, high: {high}}}\n"
            "game:\n  concept: all-equilibria\n  players:\n"
            "    - {name: row, plugin: finite-player}\n    - {name: col, plugin: finite-player}\n")


def lrs_input(run):
    players = run["model"]["players"]
    m, n = len(players[0]["actions"]), len(players[1]["actions"])
    payoffs = run["model"]["payoffs"]
    rows = lambda v: "\n".join(" ".join(str(int(x)) for x in v[i * n:(i + 1) * n]) for i in range(m))
    return f"{m} {n}\n\n{rows(payoffs[players[0]['name']])}\n\n{rows(payoffs[players[1]['name']])}\n"


def gig_equilibria(run):
    players = [p["name"] for p in run["model"]["players"]]
    found = run["steps"][1]["moves"][0]["details"]["equilibria"]
    return [tuple(list(e["profile"][players[0]].values()) + list(e["profile"][players[1]].values()))
            for e in found]


def lrs_equilibria(text, m):
    """Each "2 ..." line (the column player's strategy) pairs with the next "1 ..." line."""
    pairs, columns = [], []
    for line in text.splitlines():
        fields = line.split()
        if not fields or fields[0] not in ("1", "2"):
            continue
        strategy = [float(Fraction(f)) for f in fields[1:-1]]
        if fields[0] == "2":
            columns.append(strategy)
        else:
            pairs += [tuple(strategy + y) for y in columns]
            columns = []
    return pairs


def same_sets(a, b, tolerance=1e-9):
    near = lambda x, y: all(abs(p - q) <= tolerance for p, q in zip(x, y))
    return len(a) == len(b) and all(any(near(x, y) for y in b) for x in a)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--gig", required=True)
    parser.add_argument("--lrsnash", default="lrsnash")
    parser.add_argument("--repeat", type=int, default=15)
    parser.add_argument("--games", nargs="*", default=DEFAULT_GAMES)
    parser.add_argument("--set", action="append", default=[], help="passed to gig run (e.g. solver=csdp)")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="gig-finite-bench-")
    print(f"load average at the start: {os.getloadavg()[0]:.2f}")
    print("| game | gig run | lrsnash | ratio | equilibria |\n|---|---|---|---|---|")
    for game in args.games:
        n, low, high, seed = (int(x) for x in game.split(":"))
        config = os.path.join(work, f"g{n}_{seed}.yaml")
        with open(config, "w") as f:
            f.write(config_text(n, low, high, seed))
        out = os.path.join(work, "out")
        gig = [args.gig, "run", config, "-o", out, "-q"] + [a for s in args.set for a in ("--set", s)]
        subprocess.run(gig, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "run.json")) as f:
            run = json.load(f)
        lrs_file = os.path.join(work, f"g{n}_{seed}.lrs")
        with open(lrs_file, "w") as f:
            f.write(lrs_input(run))
        lrs_text = subprocess.run([args.lrsnash, lrs_file], check=True, capture_output=True, text=True).stdout
        ours, theirs = gig_equilibria(run), lrs_equilibria(lrs_text, n)
        if not same_sets(ours, theirs):
            sys.exit(f"{game}: gig found {len(ours)} equilibria, lrsnash {len(theirs)}, not the same set")
        g, l = [], []
        for _ in range(args.repeat):
            g.append(cpu_ms(gig))
            l.append(cpu_ms([args.lrsnash, lrs_file]))
        gm, lm = statistics.median(g), statistics.median(l)
        print(f"| {n}×{n} [{low}, {high}] seed {seed} | {gm:.1f} ms | {lm:.1f} ms | {gm / lm:.2f} | {len(ours)} |",
              flush=True)
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
